import { beforeAll, describe, expect, it } from 'vitest';
import { distanceAt, distanceWithGradient, pushOutOfHead } from '../../../src/geometry/head/DistanceGrid';
import type { HeadMesh } from '../../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../../src/geometry/head/mannequin';
import { Random } from '../../../src/geometry/random';

let head: HeadMesh;
beforeAll(() => {
  head = buildMannequinHead();
});

describe('the distance grid\'s trilinear gradient', () => {
  it('gives distanceAt\'s value and the slope of the interpolant inside its cell', () => {
    const grid = head.distance;
    const random = new Random(5);
    const g = new Float64Array(3);
    for (let n = 0; n < 200; n++) {
      // Points near the skin: a scalp vertex moved up to 1 cm in any direction.
      const v = Math.floor(random.next() * (head.positions.length / 3));
      const p = [0, 1, 2].map((c) => head.positions[v * 3 + c]! + (random.next() - 0.5) * 0.02) as [number, number, number];
      const d = distanceWithGradient(grid, p[0], p[1], p[2], g);
      expect(d).toBeCloseTo(distanceAt(grid, p[0], p[1], p[2]), 9);
      // A step far smaller than a cell, within the cell: the difference quotient is the interpolant's slope.
      const e = grid.cell * 1e-4;
      const cellOf = (x: number, c: number) => Math.floor((x - grid.origin[c]!) * grid.inverseCell);
      for (let c = 0; c < 3; c++) {
        const q = [...p] as [number, number, number];
        q[c] += e;
        if (cellOf(q[c], c) !== cellOf(p[c], c)) continue;
        expect((distanceAt(grid, q[0], q[1], q[2]) - d) / e).toBeCloseTo(g[c]!, 2);
      }
    }
  });

  it('pushes a point just under the skin out to the margin, like the sampled gradient', () => {
    const grid = head.distance;
    const random = new Random(8);
    for (let n = 0; n < 100; n++) {
      const t = head.scalpTriangles[Math.floor(random.next() * head.scalpTriangles.length)]!;
      const v = head.indices[t * 3]!;
      const p = Float64Array.of(head.positions[v * 3]!, head.positions[v * 3 + 1]! - 0.002, head.positions[v * 3 + 2]!);
      const q = Float64Array.from(p);
      expect(pushOutOfHead(grid, p, 0, 5e-4, 0.015, 'trilinear')).toBe(true);
      expect(pushOutOfHead(grid, q, 0, 5e-4, 0.015, 'sampled')).toBe(true);
      expect(distanceAt(grid, p[0]!, p[1]!, p[2]!)).toBeGreaterThanOrEqual(5e-4 * 0.999);
      expect(Math.hypot(p[0]! - q[0]!, p[1]! - q[1]!, p[2]! - q[2]!)).toBeLessThan(1e-3);
    }
  });
});
