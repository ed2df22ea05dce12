import type { HeadMesh } from '../geometry/head/HeadMesh';
import { triangleCross } from '../geometry/mesh/triangleTopology';
import type { Vec3 } from './HairStyle';

/** Centroid of triangle `t` of the head, head space (m). */
export function triangleCentroid(head: HeadMesh, t: number): Vec3 {
  const c = head.topology.centroids;
  return [c[t * 3]!, c[t * 3 + 1]!, c[t * 3 + 2]!];
}

/**
 * The direction hair leaves triangle `t`: its three vertex normals averaged
 * and normalised (smoother across the scalp than the face normal). Falls back
 * to the face normal where the vertex normals cancel.
 */
export function anchorNormal(head: HeadMesh, t: number): Vec3 {
  const { indices, normals, positions } = head;
  let x = 0;
  let y = 0;
  let z = 0;
  for (let k = 0; k < 3; k++) {
    const v = indices[t * 3 + k]! * 3;
    x += normals[v]!;
    y += normals[v + 1]!;
    z += normals[v + 2]!;
  }
  let length = Math.hypot(x, y, z);
  if (length < 1e-6) {
    const n = [0, 0, 0];
    triangleCross(positions, indices, t, n);
    [x, y, z] = n as [number, number, number];
    length = Math.hypot(x, y, z) || 1;
  }
  return [x / length, y / length, z / length];
}

/** True when `t` is an integer index of a triangle hair grows on. */
export function isScalpTriangle(head: HeadMesh, t: number): boolean {
  return Number.isInteger(t) && t >= 0 && t < head.scalpMask.length && head.scalpMask[t] === 1;
}
