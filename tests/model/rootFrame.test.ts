import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import type { Vec3 } from '../../src/model/HairStyle';
import { fromRootFrame, rootFrame, toRootFrame } from '../../src/model/rootFrame';
import { anchorNormal } from '../../src/model/scalpAnchor';
import { combDirection } from '../../src/model/defaultKeyStrand';
import { centroid } from './styleFixtures';

let head: HeadMesh;
beforeAll(() => {
  head = buildMannequinHead();
});

const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: Vec3, b: Vec3): Vec3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];

/** A one-triangle head whose vertex normals all point along n: enough for anchorNormal. */
function flatHead(n: Vec3): HeadMesh {
  return {
    indices: Uint32Array.of(0, 1, 2),
    normals: Float32Array.of(...n, ...n, ...n),
    positions: Float32Array.of(0, 0, 0, 1, 0, 0, 0, 0, 1),
  } as unknown as HeadMesh;
}

describe('rootFrame', () => {
  it('is orthonormal and right-handed on every scalp triangle, with the anchor normal and "along" the comb direction', () => {
    let worst = 0;
    for (const t of head.scalpTriangles) {
      const { normal, along, across } = rootFrame(head, t);
      expect(normal).toEqual(anchorNormal(head, t));
      const errors = [dot(normal, normal) - 1, dot(along, along) - 1, dot(across, across) - 1, dot(normal, along), dot(normal, across), dot(along, across)];
      const handed = cross(along, across);
      for (let k = 0; k < 3; k++) errors.push(handed[k]! - normal[k]!);
      worst = Math.max(worst, ...errors.map(Math.abs));
      // The way hair is combed there: down on the sides and the back, back over the crown.
      const comb = combDirection(normal);
      for (let k = 0; k < 3; k++) expect(along[k]).toBeCloseTo(comb[k]!, 9);
      if (normal[2] < -0.5) expect(along[1]).toBeLessThan(0);
      if (normal[1] > 0.95) expect(along[2]).toBeLessThan(0);
    }
    expect(worst).toBeLessThan(1e-12);
  });

  it.each<[string, Vec3]>([
    ['straight up (a crown)', [0, 1, 0]],
    ['straight down (under a chin)', [0, -1, 0]],
  ])('falls back to the back of the head (−z) where the normal points %s', (_, n) => {
    const frame = rootFrame(flatHead(n), 0);
    expect(frame.normal).toEqual(n);
    expect(frame.along).toEqual([0, 0, -1]);
    expect(cross(frame.along, frame.across)).toEqual(n);
  });

  it('converts points to the frame and back (round trip to 1e-12), the root to the origin', () => {
    const t = head.scalpTriangles[5000]!;
    const frame = rootFrame(head, t);
    const root = centroid(head, t);
    expect(toRootFrame(frame, root, root)).toEqual([0, 0, 0]);
    // One unit along each axis lands on that axis of the frame.
    const along: Vec3 = [root[0] + frame.along[0], root[1] + frame.along[1], root[2] + frame.along[2]];
    const local = toRootFrame(frame, root, along);
    expect(local[0]).toBeCloseTo(1, 12);
    expect(local[1]).toBeCloseTo(0, 12);
    expect(local[2]).toBeCloseTo(0, 12);
    for (const p of [[0.1, -0.2, 0.05], [-0.03, 0.15, -0.1], [0, 0, 0]] as Vec3[]) {
      const back = fromRootFrame(frame, root, toRootFrame(frame, root, p));
      for (let k = 0; k < 3; k++) expect(back[k]).toBeCloseTo(p[k]!, 12);
      const there = toRootFrame(frame, root, fromRootFrame(frame, root, p));
      for (let k = 0; k < 3; k++) expect(there[k]).toBeCloseTo(p[k]!, 12);
    }
    expect(fromRootFrame(frame, root, [0, 0, 0.02])).toEqual(root.map((x, k) => x + 0.02 * frame.normal[k]!));
  });
});
