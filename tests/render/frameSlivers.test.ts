import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { frameSlivers } from '../../src/render/hair/frameSlivers';
import { runs } from '../fuzzSettings';
import type { RowRange } from '../../src/render/hair/RowRanges';

/** How many of the triangles cover each pixel's centre, as a rasteriser samples them (width × rows pixels over clip space). */
function coverage(corners: Float32Array, count: number, width: number, rows: number): number[] {
  const hits = new Array<number>(width * rows).fill(0);
  for (let t = 0; t < count; t += 3) {
    const p = [0, 1, 2].map((k) => [corners[(t + k) * 3]!, corners[(t + k) * 3 + 1]!] as const);
    const edge = (a: readonly [number, number], b: readonly [number, number], x: number, y: number) => (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]);
    for (let r = 0; r < rows; r++) {
      for (let c = 0; c < width; c++) {
        const x = ((c + 0.5) / width) * 2 - 1;
        const y = ((r + 0.5) / rows) * 2 - 1;
        const e = [edge(p[0]!, p[1]!, x, y), edge(p[1]!, p[2]!, x, y), edge(p[2]!, p[0]!, x, y)];
        if (e.every((v) => v > 0) || e.every((v) => v < 0)) hits[r * width + c]!++;
      }
    }
  }
  return hits;
}

function expected(ranges: readonly RowRange[], width: number, rows: number): number[] {
  const out = new Array<number>(width * rows).fill(0);
  for (const { from, to } of ranges) for (let i = Math.max(0, from); i < Math.min(width * rows, to); i++) out[i] = 1;
  return out;
}

describe('frameSlivers', () => {
  it('covers every texel of the ranges once and nothing else: runs within a row, across rows, whole rows', () => {
    const width = 16;
    const rows = 6;
    const ranges = [
      { from: 3, to: 9 },
      { from: 13, to: 40 },
      { from: 48, to: 64 },
      { from: 70, to: 71 },
      { from: 80, to: 200 },
    ];
    const out = new Float32Array(ranges.length * 27);
    const corners = frameSlivers(ranges, width, rows, out);
    expect(coverage(out, corners, width, rows)).toEqual(expected(ranges, width, rows));
    // A run inside one row is one triangle, one across rows three at most; the last is cut at the texture's end, one whole row.
    expect(corners).toBe(3 * (1 + 3 + 1 + 1 + 1));
  });

  it('covers exactly the texels of any disjoint ranges', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 9 }),
        fc.array(fc.tuple(fc.integer({ min: 0, max: 120 }), fc.integer({ min: 1, max: 40 })), { maxLength: 6 }),
        (rows, picks) => {
          const width = 16;
          // Disjoint, as RowRanges hands them: sorted, a gap of at least one between.
          const ranges: RowRange[] = [];
          let at = 0;
          for (const [gap, length] of picks) {
            const from = at + gap + (ranges.length > 0 ? 1 : 0);
            ranges.push({ from, to: from + length });
            at = from + length;
          }
          const out = new Float32Array(ranges.length * 27);
          const corners = frameSlivers(ranges, width, rows, out);
          expect(coverage(out, corners, width, rows)).toEqual(expected(ranges, width, rows));
        },
      ),
      { numRuns: runs(200) },
    );
  });
});
