import { describe, expect, it } from 'vitest';
import { nextBrushRadius } from '../../src/app/editCommands';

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
});
