import { describe, expect, it } from 'vitest';
import { StrandSlots } from '../../src/render/hair/StrandSlots';

describe('strand slots', () => {
  it('gives each wisp its own run, with room to grow in place', () => {
    const slots = new StrandSlots<string>();
    const a = slots.place('a', 100);
    const b = slots.place('b', 50);
    expect(a.range.start).toBe(0);
    expect(b.range.start).toBe(a.range.capacity);
    expect(a.range.capacity).toBeGreaterThanOrEqual(100);
    // Growing within the slack keeps the run (and the other wisp's) where it is.
    const grown = slots.place('a', a.range.capacity);
    expect(grown.moved).toBe(false);
    expect(grown.range.start).toBe(0);
    expect(slots.get('b')!.start).toBe(b.range.start);
  });

  it('moves a wisp that outgrows its run and reuses freed runs', () => {
    const slots = new StrandSlots<string>();
    const a = slots.place('a', 100).range;
    slots.place('b', 10);
    const moved = slots.place('a', a.capacity + 1);
    expect(moved.moved).toBe(true);
    expect(moved.range.start).toBeGreaterThanOrEqual(a.capacity);
    // The freed run at the start is reused by a wisp that fits.
    const c = slots.place('c', 80).range;
    expect(c.start).toBe(0);
    // Runs never overlap.
    const runs = [...slots.entries()].map(([, r]) => [r.start, r.start + r.capacity]).sort((x, y) => x[0]! - y[0]!);
    for (let i = 1; i < runs.length; i++) expect(runs[i]![0]).toBeGreaterThanOrEqual(runs[i - 1]![1]!);
  });

  it('shrinks the used size when the last runs are released', () => {
    const slots = new StrandSlots<string>();
    slots.place('a', 10);
    slots.place('b', 10);
    const size = slots.size;
    slots.release('b');
    expect(slots.size).toBeLessThan(size);
    slots.release('a');
    expect(slots.size).toBe(0);
  });
});
