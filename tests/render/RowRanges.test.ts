import { describe, expect, it } from 'vitest';
import { RowRanges } from '../../src/render/hair/RowRanges';

describe('RowRanges', () => {
  it('keeps rows written far apart as separate ranges, in row order', () => {
    const r = new RowRanges();
    r.add(600, 604);
    r.add(10, 12);
    r.add(300, 301);
    expect(r.take()).toEqual([
      { from: 10, to: 12 },
      { from: 300, to: 301 },
      { from: 600, to: 604 },
    ]);
    expect(r.take()).toEqual([]);
  });

  it('merges ranges that overlap or touch, however many a write bridges', () => {
    const r = new RowRanges();
    r.add(0, 2);
    r.add(5, 7);
    r.add(9, 10);
    r.add(2, 9);
    r.add(20, 20);
    expect(r.take()).toEqual([{ from: 0, to: 10 }]);
  });
});
