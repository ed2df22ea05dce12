import { beforeAll, describe, expect, it } from 'vitest';
import { distanceAt, pushOutOfHead, skinFloor } from '../../../src/geometry/head/DistanceGrid';
import type { HeadMesh } from '../../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../../src/geometry/head/mannequin';
import { Random } from '../../../src/geometry/random';

let head: HeadMesh;
beforeAll(() => {
  head = buildMannequinHead();
});

/** A scalp vertex moved up to `spread` metres in any direction. */
function nearSkin(random: Random, spread: number): [number, number, number] {
  const t = head.scalpTriangles[Math.floor(random.next() * head.scalpTriangles.length)]!;
  const v = head.indices[t * 3]!;
  return [0, 1, 2].map((c) => head.positions[v * 3 + c]! + (random.next() - 0.5) * spread) as [number, number, number];
}

describe('pushing a point out of the head', () => {
  it('along the trilinear gradient: a point just under the skin lands on the margin, where the sampled gradient puts it', () => {
    const grid = head.distance;
    const random = new Random(8);
    for (let n = 0; n < 100; n++) {
      const t = head.scalpTriangles[Math.floor(random.next() * head.scalpTriangles.length)]!;
      const v = head.indices[t * 3]!;
      const p = Float64Array.of(head.positions[v * 3]!, head.positions[v * 3 + 1]! - 0.002, head.positions[v * 3 + 2]!);
      const q = Float64Array.from(p);
      const start = Float64Array.from(p);
      const before = distanceAt(grid, p[0]!, p[1]!, p[2]!);
      expect(pushOutOfHead(grid, p, 0, 5e-4, 0.015, 'trilinear')).toBe(true);
      expect(pushOutOfHead(grid, q, 0, 5e-4, 0.015, 'sampled')).toBe(true);
      const after = distanceAt(grid, p[0]!, p[1]!, p[2]!);
      expect(after).toBeGreaterThanOrEqual(5e-4 * 0.999);
      // Moved about as far as it lacked (straight out, not along the skin): the gradient is the field's.
      const moved = Math.hypot(p[0]! - q[0]!, p[1]! - q[1]!, p[2]! - q[2]!);
      expect(moved).toBeLessThan(1e-3);
      const pushed = Math.hypot(p[0]! - start[0]!, p[1]! - start[1]!, p[2]! - start[2]!);
      expect(pushed).toBeLessThan(2 * (after - before) + 1e-4);
    }
  });

  it('leaves a point that is out already where it is', () => {
    const grid = head.distance;
    const random = new Random(3);
    for (let n = 0; n < 100; n++) {
      const p = Float64Array.from(nearSkin(random, 0.02));
      if (distanceAt(grid, p[0]!, p[1]!, p[2]!) < 5e-4) continue;
      const q = Float64Array.from(p);
      expect(pushOutOfHead(grid, p, 0, 5e-4, 0.015, 'trilinear')).toBe(true);
      expect(Array.from(p)).toEqual(Array.from(q));
    }
  });
});

describe('the skin floor', () => {
  it('never clears a point closer to the skin than the margin, and clears most that are a cell out', () => {
    const grid = head.distance;
    const floor = skinFloor(grid, 5e-4);
    const random = new Random(11);
    const count = 4000;
    const points = new Float32Array(count * 3);
    for (let n = 0; n < count; n++) points.set(nearSkin(random, 0.03), n * 3);
    const near = new Int32Array(count);
    const found = floor.nearPoints(points, 0, count, near);
    const flagged = new Set(Array.from(near.subarray(0, found)));
    let far = 0;
    let farCleared = 0;
    for (let n = 0; n < count; n++) {
      const d = distanceAt(grid, points[n * 3]!, points[n * 3 + 1]!, points[n * 3 + 2]!);
      if (d < 5e-4) expect(flagged.has(n)).toBe(true);
      if (d > 5e-4 + 2 * grid.cell) {
        far++;
        if (!flagged.has(n)) farCleared++;
      }
    }
    expect(far).toBeGreaterThan(500);
    expect(farCleared / far).toBeGreaterThan(0.9);
  });
});
