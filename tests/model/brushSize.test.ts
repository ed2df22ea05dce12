import { describe, expect, it } from 'vitest';
import { nextBrushPixels, nextBrushRadius } from '../../src/model/ops/brushes/brushSize';

describe('[ and ] on the brush radius', () => {
  it('step on 0.5 mm, so the panel reads a short number, and always move', () => {
    let r = 0.008;
    const seen: number[] = [];
    for (let i = 0; i < 12; i++) seen.push((r = nextBrushRadius(r, 1.25)) * 1000);
    for (const mm of seen) expect(Number.isInteger(mm * 2)).toBe(true);
    expect(seen.at(-1)).toBe(50);
    for (let i = 0; i < 30; i++) {
      const smaller = nextBrushRadius(r, 1 / 1.25);
      expect(smaller < r || r === 0.0005).toBe(true);
      r = smaller;
    }
    expect(r).toBe(0.0005);
  });

  it('step in whole screen pixels between 2 and 400 in screen units, and always move', () => {
    let px = 20;
    for (let i = 0; i < 40; i++) {
      const larger = nextBrushPixels(px, 1.25);
      expect(Number.isInteger(larger)).toBe(true);
      expect(larger > px || px === 400).toBe(true);
      px = larger;
    }
    expect(px).toBe(400);
    for (let i = 0; i < 40; i++) px = nextBrushPixels(px, 1 / 1.25);
    expect(px).toBe(2);
    expect(nextBrushPixels(2, 1.25)).toBe(3);
  });
});
