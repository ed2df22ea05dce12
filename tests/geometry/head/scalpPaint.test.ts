import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { paintScalp, scalpTrianglesOf } from '../../../src/geometry/head/scalpPaint';
import { computeTriangleTopology } from '../../../src/geometry/mesh/triangleTopology';
import { runs } from '../../fuzzSettings';
import { displaced, icosphere, type TestMesh } from '../../io/head/meshFixtures';

type Vec3 = [number, number, number];

const headOf = (mesh: TestMesh) => ({ topology: computeTriangleTopology(mesh.positions, mesh.indices) });
const ball = headOf(icosphere(4, 0.1));
const triangles = ball.topology.centroids.length / 3;
const centroid = (head: typeof ball, t: number): Vec3 => [
  head.topology.centroids[t * 3]!,
  head.topology.centroids[t * 3 + 1]!,
  head.topology.centroids[t * 3 + 2]!,
];
const within = (head: typeof ball, t: number, c: Vec3, r: number): boolean => {
  const p = centroid(head, t);
  return Math.hypot(p[0] - c[0], p[1] - c[1], p[2] - c[2]) <= r;
};

describe('paintScalp', () => {
  it('paints the triangles whose centroid is within the radius, in a new mask', () => {
    const mask = new Uint8Array(triangles);
    const centre: Vec3 = [0, 0.1, 0];
    const painted = paintScalp(ball, mask, centre, 0.03, 1);
    expect(painted).not.toBe(mask);
    expect(mask.every((m) => m === 0)).toBe(true);
    let count = 0;
    for (let t = 0; t < triangles; t++) {
      expect(painted[t]).toBe(within(ball, t, centre, 0.03) ? 1 : 0);
      count += painted[t]!;
    }
    expect(count).toBeGreaterThan(50);
    // Erasing with the same brush gives the mask back.
    expect(Array.from(paintScalp(ball, painted, centre, 0.03, 0))).toEqual(Array.from(mask));
  });

  it('leaves the mask as it is (a copy) when no centroid is within the radius', () => {
    const mask = new Uint8Array(triangles).fill(1);
    const same = paintScalp(ball, mask, [0, 0.5, 0], 0.01, 0);
    expect(same).not.toBe(mask);
    expect(same.every((m) => m === 1)).toBe(true);
    expect(() => paintScalp(ball, new Uint8Array(3), [0, 0, 0], 1, 1)).toThrow(RangeError);
  });

  it('does not reach through a thin part to the skin on its other side', () => {
    // A disc 20 cm across and 4 mm thick: its faces are 4 mm apart, the brush is 3 cm.
    const disc = headOf(displaced(icosphere(4, 0.1), (x, y, z) => [x, y * 0.02, z]));
    const n = disc.topology.centroids.length / 3;
    const centre: Vec3 = [0, 0.002, 0];
    const painted = paintScalp(disc, new Uint8Array(n), centre, 0.03, 1);
    let top = 0;
    let bottomInReach = 0;
    for (let t = 0; t < n; t++) {
      const [, y] = centroid(disc, t);
      if (painted[t]) {
        expect(y).toBeGreaterThan(0);
        top++;
      } else if (y < 0 && within(disc, t, centre, 0.03)) {
        bottomInReach++;
      }
    }
    expect(top).toBeGreaterThan(20);
    expect(bottomInReach).toBeGreaterThan(20);
  });

  it('on a ball, paints exactly the triangles within reach and nothing else, for any brush a few triangles across', () => {
    // (A brush about one triangle across may reach two triangles joined only through one outside it: it paints one.)
    fc.assert(
      fc.property(
        fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true })),
        fc.double({ min: 0.02, max: 0.08, noNaN: true }),
        fc.constantFrom<0 | 1>(0, 1),
        fc.nat(1000),
        ([x, y, z], radius, value, seed) => {
          const length = Math.hypot(x, y, z);
          fc.pre(length > 0.1);
          const centre: Vec3 = [(x / length) * 0.1, (y / length) * 0.1, (z / length) * 0.1];
          const mask = new Uint8Array(triangles).map((_, t) => ((t * 2654435761 + seed) >>> 7) & 1);
          const painted = paintScalp(ball, mask, centre, radius, value);
          const wrong: number[] = [];
          for (let t = 0; t < triangles; t++) if (painted[t] !== (within(ball, t, centre, radius) ? value : mask[t])) wrong.push(t);
          expect(wrong).toEqual([]);
        },
      ),
      { numRuns: runs(200) },
    );
  });
});

describe('scalpTrianglesOf', () => {
  it('lists the marked triangles in ascending order', () => {
    expect(Array.from(scalpTrianglesOf(Uint8Array.of(0, 1, 1, 0, 0, 1)))).toEqual([1, 2, 5]);
    expect(scalpTrianglesOf(new Uint8Array(4))).toEqual(new Uint32Array(0));
  });
});
