/** A toolbar command: a button, an optional shortcut, and for toggles a pressed state. */
export interface ToolbarCommand {
  readonly id: string;
  readonly label: string;
  /** Shown as a tooltip: what the command does. */
  readonly title: string;
  /** KeyboardEvent.key that runs the command (no modifiers). */
  readonly key?: string;
  readonly run: () => void;
  /** For toggles: whether it is on now. */
  readonly pressed?: () => boolean;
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

export type ToolbarItem = ToolbarCommand | ToolbarChoice | 'separator';

/**
 * Buttons along the top of the studio and their keyboard shortcuts. Holds no
 * logic of its own: each command calls back into the app.
 */
export class Toolbar {
  private readonly buttons = new Map<string, { button: HTMLButtonElement; command: ToolbarCommand }>();
  private readonly choices = new Map<string, { select: HTMLSelectElement; choice: ToolbarChoice }>();

  constructor(
    private readonly root: HTMLElement,
    title: string,
    items: readonly ToolbarItem[],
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
      if ('kind' in item) {
        this.addChoice(item);
        continue;
      }
      const button = document.createElement('button');
      button.type = 'button';
      button.dataset.command = item.id;
      button.title = item.key ? `${item.title} (${item.key.toUpperCase()})` : item.title;
      button.textContent = item.label;
      if (item.key) {
        const kbd = document.createElement('kbd');
        kbd.textContent = item.key.toUpperCase();
        button.appendChild(kbd);
      }
      button.addEventListener('click', () => {
        item.run();
        this.refresh();
      });
      root.appendChild(button);
      this.buttons.set(item.id, { button, command: item });
    }
    window.addEventListener('keydown', this.onKey);
    this.refresh();
  }

  /** Brings toggle states and choices up to date with the app. */
  refresh(): void {
    for (const { button, command } of this.buttons.values()) {
      if (command.pressed) button.setAttribute('aria-pressed', String(command.pressed()));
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
      select.value = choice.value();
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
    window.removeEventListener('keydown', this.onKey);
    this.root.replaceChildren();
  }

  private readonly onKey = (event: KeyboardEvent): void => {
    if (event.ctrlKey || event.metaKey || event.altKey || event.repeat) return;
    const target = event.target as HTMLElement | null;
    if (target && (target.isContentEditable || target.tagName === 'INPUT' || target.tagName === 'TEXTAREA' || target.tagName === 'SELECT')) return;
    for (const { command } of this.buttons.values()) {
      if (command.key && command.key.toLowerCase() === event.key.toLowerCase()) {
        event.preventDefault();
        command.run();
        this.refresh();
        return;
      }
    }
  };
}
