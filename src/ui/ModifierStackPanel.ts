import type GUI from 'lil-gui';
import type { Controller } from 'lil-gui';
import { setFolderTitle, setText, setTitle, showValue } from './domWrites';
import { MAX_MODIFIERS, MODIFIER_FIELDS, MODIFIER_TYPES, PROFILE_MEANING, type CutModifier, type Modifier, type ModifierField, type ModifierType, type Profile } from '../model/modifiers';

/** What the stack panel shows: the first selected wisp's stack (null: no wisp selected). */
export interface ModifierStackValues {
  readonly stack: readonly Modifier[] | null;
  /** Selected wisps whose stack is not the first one's (an edit skips those whose stack differs at its place). */
  readonly differing: number;
  /** Whether new wisps start with this stack already. */
  readonly isDefault: boolean;
  /** Points a turn of the stack's tightest curl on the first wisp (null: no curl): too few and the curl reads as noise. */
  readonly pointsPerTurn: number | null;
}

/** Below this many points a turn a curl is a zigzag: the panel says how to fix it. */
export const ROUND_CURL_POINTS = 6;

export interface ModifierStackSource {
  values(): ModifierStackValues;
  subscribe(listener: () => void): () => void;
}

/** What the panel asks of the app: `begin`/`end` bracket a slider drag (one undo step); the rest are one step each. A modifier is named by its place and type. */
export interface ModifierStackActions {
  begin(label: string): void;
  end(): void;
  add(type: ModifierType): void;
  remove(index: number, type: ModifierType): void;
  move(from: number, to: number, type: ModifierType): void;
  /** During a drag: sets these fields (m, as the document holds them) of the modifier at `index`. */
  edit(index: number, type: ModifierType, changes: Readonly<Record<string, unknown>>): void;
  /** A cut's mode chosen in its menu: one step (to a plane: the default plane, its gizmo shown). */
  cutMode(index: number, mode: CutMode): void;
  /** During a drag: sets the value (0..1) of knot `knot` of the modifier's profile, in the wisps whose profile has `knots` knots. */
  editKnot(index: number, type: ModifierType, knot: number, knots: number, value: number): void;
  useForNewWisps(): void;
}

/** How a cut trims its strands. */
export type CutMode = CutModifier['mode'];

/** A control showing one value of one modifier: read again from the stack when the document changes. */
interface Shown {
  readonly controller: Controller;
  readonly model: { value: number | string };
  readonly read: (m: Modifier) => number | string;
}

const NONE = '';
const title = (type: ModifierType): string => type[0]!.toUpperCase() + type.slice(1);
const knotName = (at: number): string => (at === 0 ? 'root' : at === 1 ? 'tip' : `${Math.round(at * 100)}% along`);
/** What decides which controls a stack needs: rebuilt when it changes, only refreshed otherwise. */
const layoutOf = (stack: readonly Modifier[] | null): string =>
  stack === null ? 'none' : stack.map((m) => `${m.type}${m.type === 'cut' ? `:${m.mode}` : ''}${'profile' in m ? `:${m.profile.length}` : ''}`).join(',');

/**
 * The Modifiers folder of the Wisp panel: the first selected wisp's stack,
 * one sub-folder per modifier ("1 · curl") with its numbers as sliders in
 * the units of MODIFIER_FIELDS, its profile's knots, and ↑ ↓ ✕; an Add menu;
 * and "Use for new wisps". Every edit goes to all the selected wisps.
 */
export class ModifierStackPanel {
  private readonly add: Controller;
  private readonly useForNew: Controller;
  private readonly note: HTMLElement;
  private readonly picked = { add: NONE as ModifierType | typeof NONE };
  private modifierFolders: GUI[] = [];
  private shown: Array<{ index: number; rows: Shown[] }> = [];
  private layout = '';
  private dragging = false;
  /** Sub-folders the person closed, by place and type, kept closed across rebuilds. */
  private readonly closed = new Set<string>();

  constructor(
    private readonly folder: GUI,
    private readonly source: ModifierStackSource,
    private readonly actions: ModifierStackActions,
  ) {
    folder.domElement.classList.add('modifier-stack');
    const options: Record<string, string> = { 'Add…': NONE };
    for (const type of MODIFIER_TYPES) options[type] = type;
    this.add = folder
      .add(this.picked, 'add', options)
      .name('Add')
      .onChange((type: ModifierType | typeof NONE) => {
        this.picked.add = NONE;
        this.add.updateDisplay();
        if (type !== NONE) actions.add(type);
      });
    this.useForNew = folder.add({ use: () => actions.useForNewWisps() }, 'use').name('Use for new wisps');
    this.useForNew.domElement.title = 'New wisps (New wisp, Fill) start with this stack';
    this.note = document.createElement('div');
    this.note.className = 'modifier-note';
    folder.$children.appendChild(this.note);
    source.subscribe(() => this.refresh());
    this.refresh();
  }

  /** Shows the stack now: rebuilt when its layout changed, else the values refreshed in place. */
  private refresh(): void {
    if (this.dragging) return;
    const values = this.source.values();
    const stack = values.stack;
    this.add.enable(stack !== null && stack.length < MAX_MODIFIERS);
    setTitle(this.add.domElement, stack === null ? 'Select a wisp first' : stack.length >= MAX_MODIFIERS ? `A stack holds at most ${MAX_MODIFIERS} modifiers` : '');
    this.useForNew.enable(stack !== null && !values.isDefault);
    setFolderTitle(this.folder, stack === null ? 'Modifiers (no wisp)' : `Modifiers (${stack.length})`);
    const note =
      stack === null
        ? 'Select a wisp to see its modifiers.'
        : values.differing > 0
          ? `${values.differing} other selected wisp${values.differing > 1 ? 's have' : ' has'} another stack: this is the first one's. An edit changes each wisp with the same modifier at that place.`
          : values.pointsPerTurn !== null && values.pointsPerTurn < ROUND_CURL_POINTS
            ? `The curl has about ${Math.max(1, Math.round(values.pointsPerTurn))} points a turn: raise Points per strand (Hair) for round curls.`
            : '';
    setText(this.note, note);
    if (this.note.hidden !== (note === '')) this.note.hidden = note === '';
    const layout = layoutOf(stack);
    if (layout !== this.layout) this.rebuild(stack ?? []);
    this.layout = layout;
    for (const { index, rows } of this.shown) {
      for (const row of rows) {
        row.model.value = row.read(stack![index]!);
        showValue(row.controller);
      }
    }
  }

  private rebuild(stack: readonly Modifier[]): void {
    for (const f of this.modifierFolders) f.destroy();
    this.modifierFolders = [];
    this.shown = stack.map((m, index) => ({ index, rows: this.modifierFolder(m, index, stack.length) }));
  }

  /** One modifier's sub-folder: the move and remove buttons, its cut mode, its numbers, its profile's knots. */
  private modifierFolder(m: Modifier, index: number, count: number): Shown[] {
    const key = `${index}:${m.type}`;
    const folder = this.folder.addFolder(`${index + 1} · ${m.type}`);
    this.modifierFolders.push(folder);
    if (this.closed.has(key)) folder.close();
    folder.onOpenClose((f) => (f._closed ? this.closed.add(key) : this.closed.delete(key)));
    folder.domElement.dataset['modifier'] = String(index);
    folder.$children.appendChild(this.buttons(m.type, index, count));
    const rows: Shown[] = [];
    const name = title(m.type);
    const fields: Readonly<Record<string, ModifierField>> = MODIFIER_FIELDS[m.type];
    if (m.type === 'cut') {
      const model = { value: m.mode as string };
      const controller = folder
        .add(model, 'value', { 'to a length': 'length', 'across a plane': 'plane' })
        .name('cut')
        .onChange((mode: CutMode) => this.actions.cutMode(index, mode));
      rows.push({ controller, model, read: (x) => (x as typeof m).mode });
    }
    for (const [field, f] of Object.entries(fields)) {
      if (m.type === 'cut' && field === 'length' && m.mode !== 'length') continue;
      // 12 digits: what the document holds, without the float noise of × scale (0.0183 m shows 18.3 mm, not 18.299999999999997).
      const read = (x: Modifier): number => Number(((x as unknown as Record<string, number>)[field]! * f.scale).toPrecision(12));
      const model = { value: read(m) };
      const controller = folder.add(model, 'value', f.min * f.scale, f.max * f.scale, f.step).name(f.unit ? `${f.label} (${f.unit})` : f.label);
      // Back to the document's units, inside its limits whatever the float rounding of × and ÷ did.
      this.slider(controller, `${name} ${f.label}`, (v) => this.actions.edit(index, m.type, { [field]: Math.min(f.max, Math.max(f.min, v / f.scale)) }));
      rows.push({ controller, model, read });
    }
    const meaning = PROFILE_MEANING[m.type];
    if ('profile' in m && meaning) {
      const knots = m.profile.length;
      // The knots' sliders are named by place alone under one heading: "amplitude at root (%)" would not fit the name column.
      const heading = document.createElement('div');
      heading.className = 'modifier-profile';
      heading.textContent = `${meaning} along the strand (%)`;
      folder.$children.appendChild(heading);
      m.profile.forEach(([at], k) => {
        const read = (x: Modifier): number => Math.round(((x as { profile: Profile }).profile[k]?.[1] ?? 0) * 100);
        const model = { value: read(m) };
        const controller = folder.add(model, 'value', 0, 100, 1).name(`at ${knotName(at)}`);
        this.slider(controller, `${name} profile`, (v) => this.actions.editKnot(index, m.type, k, knots, v / 100));
        rows.push({ controller, model, read });
      });
    }
    return rows;
  }

  /** ↑ ↓ ✕ in one row at the top of a modifier's folder. */
  private buttons(type: ModifierType, index: number, count: number): HTMLElement {
    const row = document.createElement('div');
    row.className = 'modifier-buttons';
    const button = (text: string, label: string, enabled: boolean, run: () => void): void => {
      const b = document.createElement('button');
      b.type = 'button';
      b.textContent = text;
      b.title = label;
      b.setAttribute('aria-label', label);
      b.disabled = !enabled;
      b.addEventListener('click', run);
      row.appendChild(b);
    };
    button('↑', `Move ${type} up (it runs earlier)`, index > 0, () => this.actions.move(index, index - 1, type));
    button('↓', `Move ${type} down (it runs later)`, index < count - 1, () => this.actions.move(index, index + 1, type));
    button('✕', `Remove ${type}`, true, () => this.actions.remove(index, type));
    return row;
  }

  /** A slider whose whole drag is one undo step; the display is not refreshed under the pointer meanwhile. */
  private slider(controller: Controller, label: string, apply: (value: number) => void): void {
    controller
      .onChange((v: number) => {
        if (!this.dragging) {
          this.dragging = true;
          this.actions.begin(label);
        }
        apply(v);
      })
      .onFinishChange(() => {
        if (!this.dragging) return;
        this.dragging = false;
        this.actions.end();
        this.refresh();
      });
  }
}
