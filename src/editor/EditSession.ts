import type { HeadMesh } from '../geometry/head/HeadMesh';
import type { HairStyle, Wisp, WispId } from '../model/HairStyle';
import { onSymmetryPlane, OpError, reflectOntoTwin } from '../model/ops';
import { snapChangedWisps } from '../model/precision';
import type { EditorState } from './EditorState';
import { History, type HistorySnapshot } from './History';

/** Where the current document is held (the app's style store): edits replace it whole. */
export interface DocumentStore {
  readonly current: HairStyle;
  set(next: HairStyle): void;
  /** Told after every new document. */
  subscribe(listener: () => void): () => void;
}

/** An edit: an op (or several) applied to the current document. */
export type Edit = (style: HairStyle) => HairStyle;

/** The wisps an edit shapes, for symmetry mode to mirror: named, or 'changed' — every wisp the edit replaced (a brush finds its own). */
export type Shaped = readonly WispId[] | 'changed';

/**
 * Where edits meet the document: each goes through the undo history (one
 * step per gesture) into the style store, mirrored onto the wisp's twin in
 * symmetry mode. An op that refuses (OpError) changes nothing and its
 * message is shown.
 */
export class EditSession {
  readonly history: History<HairStyle>;

  constructor(
    private readonly store: DocumentStore,
    private readonly head: HeadMesh,
    private readonly state: EditorState,
    private readonly report: (message: string) => void,
  ) {
    this.history = new History(store.current, 500);
  }

  get current(): HairStyle {
    return this.store.current;
  }

  /** Told after every new document (an edit, undo, another style opened). */
  subscribe(listener: () => void): () => void {
    return this.store.subscribe(listener);
  }

  /** A whole edit outside a gesture: one undo step. `wisps` are the wisps it shapes (mirrored in symmetry mode). */
  apply(label: string, edit: Edit, wisps: Shaped = []): boolean {
    const next = this.run(edit, wisps);
    if (!next) return false;
    this.history.push(next, label);
    this.store.set(next);
    return true;
  }

  /** Pointer down or a slider grabbed: what follows until `commit` is one step. */
  begin(label: string): void {
    this.history.begin(label);
    this.base = this.store.current;
  }

  /** During a gesture: `edit` applied to the document as it was when the gesture began (start + delta, never accumulated). */
  update(edit: Edit, wisps: Shaped = []): boolean {
    const next = this.run(edit, wisps, this.base ?? this.store.current);
    if (!next) return false;
    if (this.base) this.history.update(next);
    else this.history.push(next);
    this.store.set(next);
    return true;
  }

  /** During a gesture that builds up (a comb stroke): `edit` applied to the document as the gesture has left it so far. */
  accumulate(edit: Edit, wisps: Shaped = []): boolean {
    if (!this.base) return this.update(edit, wisps);
    const next = this.run(edit, wisps, this.store.current);
    if (!next) return false;
    this.history.update(next);
    this.store.set(next);
    return true;
  }

  commit(): void {
    this.history.commit();
    this.base = null;
  }

  cancel(): void {
    this.history.cancel();
    this.base = null;
    this.store.set(this.history.current);
  }

  undo(): boolean {
    return this.step(() => this.history.undo());
  }

  redo(): boolean {
    return this.step(() => this.history.redo());
  }

  /** Undo or redo: a gesture under way is committed first; the selection forgets wisps that are gone. */
  private step(move: () => HairStyle | null): boolean {
    if (this.base) this.commit();
    const doc = move();
    if (!doc) return false;
    this.store.set(doc);
    this.dropStaleSelection(doc);
    return true;
  }

  /** Another style opened: it replaces the document, and history starts again from it. */
  open(style: HairStyle): void {
    this.store.set(style);
    this.reset(style);
  }

  /** History starts again from `style`. */
  private reset(style: HairStyle): void {
    this.base = null;
    this.history.reset(style);
    this.dropStaleSelection(style);
  }

  /** The work kept from last time comes back, undo and redo steps included. */
  restore(snapshot: HistorySnapshot<HairStyle>): void {
    this.base = null;
    this.history.restore(snapshot);
    this.store.set(snapshot.current);
    this.dropStaleSelection(snapshot.current);
  }

  private base: HairStyle | null = null;

  private run(edit: Edit, wisps: Shaped, from = this.store.current): HairStyle | null {
    try {
      let next = edit(from);
      if (this.state.symmetry) {
        for (const wispId of wisps === 'changed' ? replacedWisps(from, next).map((w) => w.id) : wisps) {
          // A wisp on the parting is its own mirror: it has no twin to follow it.
          if (next.wisps.some((w) => w.id === wispId) && !onSymmetryPlane(next, this.head, wispId)) next = reflectOntoTwin(next, { head: this.head, wispId });
        }
      }
      // Control points the edit placed go onto the document's 10 µm grid (small, exact links).
      return snapChangedWisps(from, next);
    } catch (error) {
      if (error instanceof OpError) {
        this.report(error.says);
        return null;
      }
      throw error;
    }
  }

  private dropStaleSelection(doc: HairStyle): void {
    const ids = new Set(doc.wisps.map((w) => w.id));
    const kept = this.state.wisps.filter((w) => ids.has(w));
    if (kept.length !== this.state.wisps.length) this.state.selectWisps(kept);
    const first = kept[0] ? doc.wisps.find((w) => w.id === kept[0]) : undefined;
    if (this.state.point !== null && (!first || this.state.point >= first.keyStrand.length)) this.state.selectPoint(null);
    this.state.changed();
  }
}

/** Wisps of `next` that are new or replaced since `from` (ops share every wisp they leave alone). */
export function replacedWisps(from: HairStyle, next: HairStyle): Wisp[] {
  if (from === next) return [];
  const before = new Set(from.wisps);
  return next.wisps.filter((w) => !before.has(w));
}
