import { describe, expect, it, vi } from 'vitest';
import { History } from '../../src/editor/History';

/** Documents are compared by identity, so tests use fresh objects. */
const doc = (n: number): { readonly n: number } => Object.freeze({ n });

describe('History', () => {
  it('starts with the initial document and nothing to undo or redo', () => {
    const first = doc(0);
    const history = new History(first);
    expect(history.current).toBe(first);
    expect(history.canUndo).toBe(false);
    expect(history.canRedo).toBe(false);
    expect(history.undo()).toBeNull();
    expect(history.redo()).toBeNull();
    expect(history.current).toBe(first);
  });

  it('makes one step per push; pushing the current document is no step', () => {
    const [a, b] = [doc(0), doc(1)];
    const history = new History(a);
    history.push(a);
    expect(history.canUndo).toBe(false);
    history.push(b, 'Delete wisp');
    expect(history.current).toBe(b);
    expect(history.undoLabel).toBe('Delete wisp');
    expect(history.undo()).toBe(a);
    expect(history.redoLabel).toBe('Delete wisp');
    expect(history.redo()).toBe(b);
  });

  it('squashes a gesture\'s many updates into one step', () => {
    const start = doc(0);
    const history = new History(start);
    history.begin('Move control point');
    expect(history.inGesture).toBe(true);
    const live = Array.from({ length: 50 }, (_, i) => doc(i + 1));
    for (const d of live) history.update(d);
    expect(history.current).toBe(live[49]);
    history.commit();
    expect(history.inGesture).toBe(false);
    expect(history.undoLabel).toBe('Move control point');
    expect(history.undo()).toBe(start);
    expect(history.canUndo).toBe(false);
    expect(history.redo()).toBe(live[49]);
  });

  it('makes no step for a gesture that ends where it began', () => {
    const start = doc(0);
    const history = new History(start);
    history.begin('Drag');
    history.update(doc(1));
    history.update(start);
    history.commit();
    expect(history.canUndo).toBe(false);
    history.begin();
    history.commit();
    expect(history.canUndo).toBe(false);
  });

  it('cancels a gesture back to where it began, with no step and redo kept', () => {
    const [a, b] = [doc(0), doc(1)];
    const history = new History(a);
    history.push(b, 'Grow');
    history.undo();
    history.begin('Drag');
    history.update(doc(2));
    history.update(doc(3));
    history.cancel();
    expect(history.current).toBe(a);
    expect(history.inGesture).toBe(false);
    expect(history.canUndo).toBe(false);
    expect(history.redo()).toBe(b);
  });

  it('undoes 250 steps back to the first document, by identity, and redoes them forward', () => {
    const docs = Array.from({ length: 251 }, (_, i) => doc(i));
    const history = new History(docs[0]!);
    docs.slice(1).forEach((d, i) => (i % 2 === 0 ? history.push(d, `step ${i + 1}`) : (history.begin(`step ${i + 1}`), history.update(d), history.commit())));
    for (let i = 249; i >= 0; i--) {
      expect(history.undoLabel).toBe(`step ${i + 1}`);
      expect(history.undo()).toBe(docs[i]);
    }
    expect(history.undo()).toBeNull();
    expect(history.current).toBe(docs[0]);
    for (let i = 1; i <= 250; i++) expect(history.redo()).toBe(docs[i]);
    expect(history.redo()).toBeNull();
  });

  it('keeps redo while nothing new is pushed, and a new step clears it', () => {
    const [a, b, c] = [doc(0), doc(1), doc(2)];
    const history = new History(a);
    history.push(b, 'one');
    history.undo();
    // Looking around (no push) and no-op gestures leave redo alone.
    history.push(a);
    history.begin();
    history.commit();
    expect(history.canRedo).toBe(true);
    history.push(c, 'two');
    expect(history.canRedo).toBe(false);
    expect(history.redo()).toBeNull();
    expect(history.undo()).toBe(a);
  });

  it('keeps at most `limit` steps, dropping the oldest', () => {
    const docs = Array.from({ length: 11 }, (_, i) => doc(i));
    const history = new History(docs[0]!, 4);
    for (const d of docs.slice(1)) history.push(d);
    const back: unknown[] = [];
    while (history.canUndo) back.push(history.undo());
    expect(back).toEqual([docs[9], docs[8], docs[7], docs[6]]);
    expect(back[3]).toBe(docs[6]);
    expect(history.current).toBe(docs[6]);
    const none = new History(docs[0]!, 0);
    none.push(docs[1]!);
    expect(none.canUndo).toBe(false);
    expect(none.current).toBe(docs[1]);
    expect(() => new History(docs[0]!, -1)).toThrow(RangeError);
  });

  it('commits a gesture in progress before undo or redo', () => {
    const [a, b, c] = [doc(0), doc(1), doc(2)];
    const history = new History(a);
    history.push(b, 'Grow');
    history.begin('Drag');
    history.update(c);
    // The getters already answer as undo would act.
    expect(history.canUndo).toBe(true);
    expect(history.undoLabel).toBe('Drag');
    expect(history.undo()).toBe(b);
    expect(history.inGesture).toBe(false);
    expect(history.redo()).toBe(c);
    history.undo();
    // Redo during a gesture that changed something: the commit clears redo first.
    history.begin('Drag again');
    history.update(doc(3));
    expect(history.canRedo).toBe(false);
    expect(history.redoLabel).toBeUndefined();
    expect(history.redo()).toBeNull();
    expect(history.undoLabel).toBe('Drag again');
  });

  it('commits a gesture left open when another begins or a push comes', () => {
    const [a, b, c] = [doc(0), doc(1), doc(2)];
    const history = new History(a);
    history.begin('first');
    history.update(b);
    history.begin('second');
    history.update(c);
    history.commit();
    expect(history.undo()).toBe(b);
    expect(history.undo()).toBe(a);
    history.begin('drag');
    history.update(b);
    history.push(c, 'button');
    expect(history.undoLabel).toBe('button');
    expect(history.undo()).toBe(b);
    expect(history.undoLabel).toBe('drag');
  });

  it('refuses an update outside a gesture; commit and cancel there do nothing', () => {
    const a = doc(0);
    const history = new History(a);
    expect(() => history.update(doc(1))).toThrow(/outside a gesture/);
    history.commit();
    history.cancel();
    expect(history.current).toBe(a);
    expect(history.canUndo).toBe(false);
  });

  it('labels may be absent', () => {
    const history = new History(doc(0));
    history.push(doc(1));
    expect(history.canUndo).toBe(true);
    expect(history.undoLabel).toBeUndefined();
  });

  it('reset replaces everything: no undo or redo across it, any gesture dropped', () => {
    const [a, b, c] = [doc(0), doc(1), doc(2)];
    const history = new History(a);
    history.push(b);
    history.push(c);
    history.undo();
    history.begin('Drag');
    history.update(doc(9));
    const other = doc(100);
    history.reset(other);
    expect(history.current).toBe(other);
    expect(history.inGesture).toBe(false);
    expect(history.canUndo).toBe(false);
    expect(history.canRedo).toBe(false);
  });

  it('tells subscribers about every change, live updates included, until they unsubscribe', () => {
    const [a, b, c, d] = [doc(0), doc(1), doc(2), doc(3)];
    const history = new History(a);
    const listener = vi.fn();
    const unsubscribe = history.subscribe(listener);
    history.push(b);
    history.begin();
    history.update(c);
    history.update(c); // the same document: nothing to tell
    history.commit(); // the document is the same, but undo now has a step
    history.undo();
    history.push(b); // no step
    expect(listener.mock.calls.map(([x]) => x)).toEqual([b, c, c, b]);
    expect(listener.mock.calls[3]![0]).toBe(b);
    unsubscribe();
    history.push(d);
    expect(listener).toHaveBeenCalledTimes(4);
  });

  it('lets a listener unsubscribe while being called', () => {
    const history = new History(doc(0));
    const calls: string[] = [];
    const off1 = history.subscribe(() => {
      calls.push('one');
      off1();
    });
    history.subscribe(() => calls.push('two'));
    history.push(doc(1));
    history.push(doc(2));
    expect(calls).toEqual(['one', 'two', 'two']);
  });
});
