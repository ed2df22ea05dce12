import { setAttribute, setDisabled } from './domWrites';

/** A toolbar command: a button, an optional shortcut, and for toggles a pressed state. */
export interface ToolbarCommand {
  readonly id: string;
  readonly label: string;
  /** Shown as a tooltip: what the command does. */
  readonly title: string;
  /**
   * The shortcut: a KeyboardEvent.key, optionally after "mod+" (Ctrl, or Cmd
   * on a Mac) and "shift+", e.g. "g", "Delete", "mod+shift+z".
   */
  readonly key?: string;
  /** More shortcuts for the same command (e.g. Ctrl+Y besides Ctrl+Shift+Z). */
  readonly keys?: readonly string[];
  /** Whether the command can run now (a disabled button otherwise). */
  readonly enabled?: () => boolean;
  readonly run: () => void;
  /** For toggles: whether it is on now. */
  readonly pressed?: () => boolean;
  /** When it cannot run, its key keeps the browser's meaning (Ctrl+V then pastes text, e.g. a style). */
  readonly passKeyWhenDisabled?: boolean;
  /** What its key does while it cannot run: say why, rather than nothing (a disabled button at least looks it). */
  readonly whenDisabled?: () => void;
}

/** A drop-down choice, e.g. which built-in style to open. */
export interface ToolbarChoice {
  readonly kind: 'choice';
  readonly id: string;
  readonly label: string;
  readonly title: string;
  readonly options: () => ReadonlyArray<{ readonly value: string; readonly label: string }>;
  readonly value: () => string;
  readonly choose: (value: string) => void;
}

/** Commands shown together under a heading (the brushes that shape hair, those that cut it…), laid out compactly. */
export interface ToolbarGroup {
  readonly kind: 'group';
  readonly label: string;
  readonly items: readonly ToolbarCommand[];
}

/** A command's keys as the help lists them, under its group's heading where it has one. */
export interface Shortcut {
  readonly keys: string[];
  readonly label: string;
  readonly title: string;
  readonly group?: string;
}

export type ToolbarItem = ToolbarCommand | ToolbarChoice | ToolbarGroup | 'separator';

/**
 * Buttons along the top of the studio and their keyboard shortcuts. Holds no
 * logic of its own: each command calls back into the app.
 */
export class Toolbar {
  private readonly buttons = new Map<string, { button: HTMLButtonElement; command: ToolbarCommand; group?: string }>();
  private readonly choices = new Map<string, { select: HTMLSelectElement; choice: ToolbarChoice }>();

  /** `changes`: told of every change that may press, free or grey out a command (the style, the selection); the bar refreshes itself. */
  constructor(
    private readonly root: HTMLElement,
    title: string,
    items: readonly ToolbarItem[],
    changes?: (listener: () => void) => void,
    signal?: AbortSignal,
  ) {
    const heading = document.createElement('span');
    heading.className = 'title';
    heading.textContent = title;
    root.appendChild(heading);
    for (const item of items) {
      if (item === 'separator') {
        const separator = document.createElement('span');
        separator.className = 'separator';
        root.appendChild(separator);
        continue;
      }
      if ('kind' in item && item.kind === 'group') {
        const group = document.createElement('div');
        group.className = 'group';
        group.setAttribute('role', 'group');
        group.setAttribute('aria-label', item.label);
        const label = document.createElement('span');
        label.className = 'group-label';
        label.textContent = item.label;
        group.appendChild(label);
        for (const command of item.items) this.addButton(command, group, item.label);
        root.appendChild(group);
        continue;
      }
      if ('kind' in item) {
        this.addChoice(item);
        continue;
      }
      this.addButton(item, root);
    }
    // Capture: the panels (lil-gui) stop keys from bubbling out of them, and a shortcut must work wherever the focus was left.
    window.addEventListener('keydown', this.onKey, { capture: true, signal });
    changes?.(() => this.refresh());
    this.refresh();
  }

  private addButton(item: ToolbarCommand, parent: HTMLElement, group?: string): void {
    const button = document.createElement('button');
    button.type = 'button';
    button.dataset.command = item.id;
    button.title = item.key ? `${item.title} (${shortcutLabel(item.key)})` : item.title;
    button.textContent = item.label;
    if (item.key) {
      const kbd = document.createElement('kbd');
      kbd.textContent = shortcutLabel(item.key);
      button.appendChild(kbd);
    }
    button.addEventListener('click', () => {
      item.run();
      this.refresh();
    });
    parent.appendChild(button);
    this.buttons.set(item.id, { button, command: item, ...(group ? { group } : {}) });
  }

  /** Brings toggle states and choices up to date with the app. */
  refresh(): void {
    for (const { button, command } of this.buttons.values()) {
      if (command.pressed) setAttribute(button, 'aria-pressed', String(command.pressed()));
      if (command.enabled) setDisabled(button, !command.enabled());
    }
    for (const { select, choice } of this.choices.values()) {
      const options = choice.options();
      const same =
        select.options.length === options.length &&
        options.every((o, i) => select.options[i]!.value === o.value && select.options[i]!.text === o.label);
      if (!same) {
        select.replaceChildren(
          ...options.map((o) => {
            const option = document.createElement('option');
            option.value = o.value;
            option.textContent = o.label;
            return option;
          }),
        );
      }
      const value = choice.value();
      if (select.value !== value) select.value = value;
    }
  }

  private addChoice(choice: ToolbarChoice): void {
    const label = document.createElement('label');
    label.className = 'choice';
    label.title = choice.title;
    const text = document.createElement('span');
    text.textContent = choice.label;
    const select = document.createElement('select');
    select.dataset.choice = choice.id;
    select.setAttribute('aria-label', choice.label);
    select.addEventListener('change', () => {
      choice.choose(select.value);
      this.refresh();
    });
    label.append(text, select);
    this.root.appendChild(label);
    this.choices.set(choice.id, { select, choice });
  }

  dispose(): void {
    window.removeEventListener('keydown', this.onKey, { capture: true });
    this.root.replaceChildren();
  }

  /** Every command with a shortcut: what the help overlay lists. */
  shortcuts(): Shortcut[] {
    return [...this.buttons.values()]
      .filter(({ command }) => command.key)
      .map(({ command, group }) => ({ keys: [command.key!, ...(command.keys ?? [])].map(shortcutLabel), label: command.label, title: command.title, ...(group ? { group } : {}) }));
  }

  private readonly onKey = (event: KeyboardEvent): void => {
    if (event.altKey) return;
    if (takesTyping(event.target)) return;
    // A modal dialog (gallery, confirmation) has the keyboard: no command runs behind it.
    if (document.querySelector('dialog[open]')) return;
    for (const { command } of this.buttons.values()) {
      const specs = command.key ? [command.key, ...(command.keys ?? [])] : [];
      if (!specs.some((spec) => matches(spec, event))) continue;
      if (command.passKeyWhenDisabled && command.enabled && !command.enabled()) return;
      event.preventDefault();
      // Held keys repeat: fine for undo, not for toggles and new wisps.
      if (event.repeat && !specs.some((spec) => spec.startsWith('mod+'))) return;
      if (command.enabled && !command.enabled()) {
        command.whenDisabled?.();
        return;
      }
      command.run();
      this.refresh();
      return;
    }
  };
}

/**
 * Inputs that take no typing: a key pressed while one has the focus (it
 * keeps it after a click) is still a shortcut. A menu's letters would only
 * jump between its options (M picking "MSAA 4×"), so they are shortcuts too;
 * its arrow keys stay its own.
 */
const TYPELESS_INPUTS = new Set(['checkbox', 'radio', 'button', 'submit', 'reset', 'range', 'color', 'file']);

/** Whether keys pressed in `target` are its own: text fields and editable text. */
function takesTyping(target: EventTarget | null): boolean {
  if (!(target instanceof HTMLElement)) return false;
  if (target.isContentEditable || target instanceof HTMLTextAreaElement) return true;
  return target instanceof HTMLInputElement && !TYPELESS_INPUTS.has(target.type);
}

const isMac = typeof navigator !== 'undefined' && /Mac|iPhone|iPad/.test(navigator.platform);

/** Whether a key event is the shortcut `spec` ("mod+shift+z", "g", "?"). */
function matches(spec: string, event: KeyboardEvent): boolean {
  const parts = spec.split('+');
  // A lone "+" is the plus key.
  const key = spec.endsWith('++') || spec === '+' ? '+' : parts[parts.length - 1]!;
  const mod = parts.includes('mod');
  const shift = parts.slice(0, -1).includes('shift');
  if (mod !== (event.ctrlKey || event.metaKey)) return false;
  if (key.length === 1 && /[a-z]/i.test(key)) {
    if (shift !== event.shiftKey) return false;
    return event.key.toLowerCase() === key.toLowerCase();
  }
  return event.key === key;
}

/** How a shortcut is written on a button: "Ctrl+Shift+Z", "⌘Z" on a Mac. */
export function shortcutLabel(spec: string): string {
  if (spec === '+') return '+';
  return spec
    .split('+')
    .map((part) => (part === 'mod' ? (isMac ? '⌘' : 'Ctrl') : part === 'shift' ? 'Shift' : part.length === 1 ? part.toUpperCase() : part === 'Delete' ? 'Del' : part))
    .join('+');
}
