/**
 * Painting which triangles of a head grow hair: a round brush on the skin.
 * Pure, so the editor can keep the masks it makes for undo.
 */

import type { HeadMesh } from './HeadMesh';

/**
 * A new mask: `mask` with `value` painted on the triangles whose centroid
 * lies within `radius` of `centre`, found by walking the triangles'
 * adjacency out from the triangle whose centroid is nearest `centre` and
 * stopping at any triangle outside the ball. So the brush covers one
 * connected patch of skin and never reaches through to the other side of a
 * thin part (an ear, the nose) that happens to lie inside the ball. When
 * no centroid is within the radius (a brush smaller than the triangle
 * under it, or far off the head) the mask comes back unchanged, as a copy.
 */
export function paintScalp(
  head: Pick<HeadMesh, 'topology'>,
  mask: Uint8Array,
  centre: readonly [number, number, number],
  radius: number,
  value: 0 | 1,
): Uint8Array {
  const { adjacency, centroids } = head.topology;
  const triangles = centroids.length / 3;
  if (mask.length !== triangles) throw new RangeError(`paintScalp: the mask has ${mask.length} entries for ${triangles} triangles`);
  const out = Uint8Array.from(mask);
  const [cx, cy, cz] = centre;
  const r2 = radius * radius;
  const distance2 = (t: number): number =>
    (centroids[t * 3]! - cx) ** 2 + (centroids[t * 3 + 1]! - cy) ** 2 + (centroids[t * 3 + 2]! - cz) ** 2;
  let seed = -1;
  let seedDistance = Infinity;
  for (let t = 0; t < triangles; t++) {
    const d2 = distance2(t);
    if (d2 < seedDistance) {
      seedDistance = d2;
      seed = t;
    }
  }
  if (seed < 0 || !(seedDistance <= r2)) return out;
  const seen = new Uint8Array(triangles);
  const stack = [seed];
  seen[seed] = 1;
  while (stack.length > 0) {
    const t = stack.pop()!;
    out[t] = value;
    for (let e = 0; e < 3; e++) {
      const u = adjacency[t * 3 + e]!;
      if (u < 0 || seen[u]) continue;
      seen[u] = 1;
      if (distance2(u) <= r2) stack.push(u);
    }
  }
  return out;
}

/** Indices of the triangles a mask marks as scalp, ascending (HeadMesh.scalpTriangles). */
export function scalpTrianglesOf(mask: Uint8Array): Uint32Array {
  let n = 0;
  for (let t = 0; t < mask.length; t++) if (mask[t]) n++;
  const out = new Uint32Array(n);
  let o = 0;
  for (let t = 0; t < mask.length; t++) if (mask[t]) out[o++] = t;
  return out;
}
