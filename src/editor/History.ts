/**
 * Undo history of immutable documents, one step per gesture: a drag or a
 * slider grab is many live updates but one undo. Documents are kept by
 * reference (ops share everything they do not change, so 500 steps cost
 * little). Nothing else lives here: selection, camera and tool state are the
 * app's, so only a new step ever clears redo.
 */

export interface Step<T> {
  /** The document on the other side of the step: before it on the undo stack, after it on the redo stack. */
  readonly document: T;
  readonly label: string | undefined;
}

/** The committed history, for saving: undo steps oldest first, the current document, redo steps with the next redo last. */
export interface HistorySnapshot<T> {
  readonly undo: readonly Step<T>[];
  readonly current: T;
  readonly redo: readonly Step<T>[];
}

interface Gesture<T> {
  readonly start: T;
  readonly label: string | undefined;
}

export class History<T> {
  #current: T;
  #undo: Step<T>[] = [];
  #redo: Step<T>[] = [];
  #gesture: Gesture<T> | null = null;
  readonly #limit: number;
  readonly #listeners = new Set<(current: T) => void>();

  /** `limit`: steps kept for undo; the oldest are dropped beyond it. */
  constructor(initial: T, limit = 500) {
    if (!Number.isInteger(limit) || limit < 0) throw new RangeError(`History limit must be a whole number ≥ 0 (got ${limit})`);
    this.#current = initial;
    this.#limit = limit;
  }

  get current(): T {
    return this.#current;
  }

  /** A whole change outside any gesture (a button, a key): one step. Same object as current → no step. Ends a gesture in progress first. */
  push(next: T, label?: string): void {
    this.commit();
    if (next === this.#current) return;
    this.#addStep(this.#current, label);
    this.#set(next);
  }

  /** Pointer down / slider grab: remember where the gesture started. A gesture already under way is committed first (a lost pointer up). */
  begin(label?: string): void {
    this.commit();
    this.#gesture = { start: this.#current, label };
  }

  /**
   * During a gesture: the live document (no step yet). Throws outside one:
   * the change would otherwise become current with no way to undo it.
   */
  update(next: T): void {
    if (!this.#gesture) throw new Error('History.update called outside a gesture (call begin first, or push for a whole change)');
    this.#set(next);
  }

  /** Pointer up: the whole gesture becomes one step (none if it ended where it began). Nothing outside a gesture. */
  commit(): void {
    const gesture = this.#gesture;
    if (!gesture) return;
    this.#gesture = null;
    if (this.#current === gesture.start) return;
    this.#addStep(gesture.start, gesture.label);
    this.#notify();
  }

  /** Escape: back to where the gesture began, no step. Nothing outside a gesture. */
  cancel(): void {
    const gesture = this.#gesture;
    if (!gesture) return;
    this.#gesture = null;
    this.#set(gesture.start);
  }

  get inGesture(): boolean {
    return this.#gesture !== null;
  }

  /** Steps back one step (committing a gesture in progress first); the document now current, or null when there is nothing to undo. */
  undo(): T | null {
    this.commit();
    const step = this.#undo.pop();
    if (!step) return null;
    this.#redo.push({ document: this.#current, label: step.label });
    this.#set(step.document);
    return this.#current;
  }

  /** Steps forward one undone step (committing a gesture in progress first, which, if it changed anything, leaves nothing to redo). */
  redo(): T | null {
    this.commit();
    const step = this.#redo.pop();
    if (!step) return null;
    this.#undo.push({ document: this.#current, label: step.label });
    this.#set(step.document);
    return this.#current;
  }

  // The getters answer as undo()/redo() would act now, so a menu built mid-gesture is right.

  get canUndo(): boolean {
    return (this.#pending && this.#limit > 0) || this.#undo.length > 0;
  }

  get canRedo(): boolean {
    return !this.#pending && this.#redo.length > 0;
  }

  get undoLabel(): string | undefined {
    if (this.#limit === 0) return undefined;
    return this.#pending ? this.#gesture!.label : this.#undo.at(-1)?.label;
  }

  get redoLabel(): string | undefined {
    return this.#pending ? undefined : this.#redo.at(-1)?.label;
  }

  /** Replace everything (opening another style): no undo across it, and any gesture is dropped. */
  reset(initial: T): void {
    this.#undo = [];
    this.#redo = [];
    this.#gesture = null;
    this.#current = initial;
    this.#notify();
  }

  /** What has been committed: a gesture under way counts as not begun (its start is current). */
  snapshot(): HistorySnapshot<T> {
    return { undo: [...this.#undo], current: this.#gesture ? this.#gesture.start : this.#current, redo: [...this.#redo] };
  }

  /** Replaces everything with a saved snapshot (a session coming back after a reload); the oldest steps beyond the limit are dropped. */
  restore(snapshot: HistorySnapshot<T>): void {
    this.#undo = snapshot.undo.slice(Math.max(0, snapshot.undo.length - this.#limit));
    this.#redo = [...snapshot.redo];
    this.#gesture = null;
    this.#current = snapshot.current;
    this.#notify();
  }

  /**
   * Called with the current document after anything changes: the document
   * (live updates included) or what undo and redo would do (a commit), so
   * undo buttons can follow. Returns the unsubscribe function.
   */
  subscribe(listener: (current: T) => void): () => void {
    this.#listeners.add(listener);
    return () => {
      this.#listeners.delete(listener);
    };
  }

  /** A gesture that has changed the document: committing it (as undo and redo do first) makes a step and clears redo. */
  get #pending(): boolean {
    return this.#gesture !== null && this.#gesture.start !== this.#current;
  }

  #addStep(before: T, label: string | undefined): void {
    this.#undo.push({ document: before, label });
    if (this.#undo.length > this.#limit) this.#undo.splice(0, this.#undo.length - this.#limit);
    this.#redo = [];
  }

  #set(next: T): void {
    if (next === this.#current) return;
    this.#current = next;
    this.#notify();
  }

  #notify(): void {
    // A copy, so a listener may unsubscribe (itself or another) while being called.
    for (const listener of [...this.#listeners]) listener(this.#current);
  }
}
