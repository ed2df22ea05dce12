import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { frameSlivers, frameTexel } from '../../src/render/hair/frameSlivers';
import { runs } from '../fuzzSettings';
import type { RowRange } from '../../src/render/hair/RowRanges';

/**
 * How many of the triangles cover each pixel's centre, as a rasteriser
 * samples them (width × rows pixels over clip space), after the near and
 * far planes cut them (|z| ≤ 1, z interpolated over the triangle); front
 * faces only, as the pass draws them. Row by row, `width` a row.
 */
function coverage(corners: Float32Array, count: number, width: number, rows: number): number[] {
  const hits = new Array<number>(width * rows).fill(0);
  for (let t = 0; t < count; t += 3) {
    const p = [0, 1, 2].map((k) => [corners[(t + k) * 3]!, corners[(t + k) * 3 + 1]!, corners[(t + k) * 3 + 2]!] as const);
    const edge = (a: readonly number[], b: readonly number[], x: number, y: number) => (b[0]! - a[0]!) * (y - a[1]!) - (b[1]! - a[1]!) * (x - a[0]!);
    const area = edge(p[0]!, p[1]!, p[2]![0]!, p[2]![1]!);
    expect(area, 'counter-clockwise: a front face').toBeGreaterThan(0);
    for (let r = 0; r < rows; r++) {
      for (let c = 0; c < width; c++) {
        const x = ((c + 0.5) / width) * 2 - 1;
        const y = ((r + 0.5) / rows) * 2 - 1;
        const e = [edge(p[1]!, p[2]!, x, y), edge(p[2]!, p[0]!, x, y), edge(p[0]!, p[1]!, x, y)];
        if (!e.every((v) => v > 0)) continue;
        const z = (e[0]! * p[0]![2]! + e[1]! * p[1]![2]! + e[2]! * p[2]![2]!) / area;
        if (Math.abs(z) <= 1) hits[r * width + c]!++;
      }
    }
  }
  return hits;
}

/** Each texel of the ranges' points, and of the points paired with them, once. */
function expected(ranges: readonly RowRange[], width: number, rows: number): number[] {
  const out = new Array<number>(width * rows).fill(0);
  for (const { from, to } of ranges) {
    for (let i = Math.max(0, from - (from & 1)); i < Math.min(width * rows, to + (to & 1)); i++) out[frameTexel(i, width)] = 1;
  }
  return out;
}

describe('frameSlivers', () => {
  it('covers every texel of the ranges once and nothing else: runs within a band, across bands, whole bands', () => {
    const width = 8;
    const rows = 14;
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
    // A run inside one band is one triangle, one across bands three at most; the last is cut at the texture's end, one whole band.
    expect(corners).toBe(3 * (1 + 3 + 1 + 1 + 1));
  });

  it('keeps a point and the point after it one above the other, so a run two points long is one 2x2 quad', () => {
    const out = new Float32Array(27);
    const corners = frameSlivers([{ from: 4, to: 6 }], 8, 2, out);
    const hits = coverage(out, corners, 8, 2);
    expect(hits.map((h, i) => (h > 0 ? i : -1)).filter((i) => i >= 0)).toEqual([2, 10]);
  });

  it('covers exactly the texels of any disjoint ranges', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 5 }).map((bands) => 2 * bands),
        fc.array(fc.tuple(fc.integer({ min: 0, max: 120 }), fc.integer({ min: 1, max: 40 })), { maxLength: 6 }),
        (rows, picks) => {
          const width = 8;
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
