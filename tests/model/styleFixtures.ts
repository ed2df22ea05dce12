import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { emptyStyle, type HairStyle, type Vec3, type WispId } from '../../src/model/HairStyle';
import { createWisp } from '../../src/model/ops/createWisp';
import { fromRootFrame, rootFrame } from '../../src/model/rootFrame';

/** Freezes every object in a tree, already-frozen ones included, so a test catches any write into an op's input. */
export function freezeAll<T>(value: T): T {
  if (typeof value !== 'object' || value === null) return value;
  for (const key of Object.keys(value)) freezeAll((value as Record<string, unknown>)[key]);
  return Object.freeze(value);
}

/** Every object in the tree is frozen. */
export function isFrozenAll(value: unknown): boolean {
  if (typeof value !== 'object' || value === null) return true;
  return Object.isFrozen(value) && Object.values(value).every(isFrozenAll);
}

export const id = (s: string): WispId => s as WispId;

export function centroid(head: HeadMesh, t: number): Vec3 {
  const c = head.topology.centroids;
  return [c[t * 3]!, c[t * 3 + 1]!, c[t * 3 + 2]!];
}

/** `count` scalp triangles starting at position `from` of the scalp list (Hilbert order keeps them close together). */
export function scalpRun(head: HeadMesh, from: number, count: number): number[] {
  return Array.from(head.scalpTriangles.subarray(from, from + count));
}

/** A style with `wisps` wisps (w1, w2, …) of 8 triangles each, spread over the scalp, built by createWisp. */
export function styleWithWisps(head: HeadMesh, wisps: number): HairStyle {
  let style = emptyStyle(head, 'Fixture');
  const stride = Math.floor(head.scalpTriangles.length / (wisps + 1));
  for (let k = 0; k < wisps; k++) style = createWisp(style, { head, triangles: scalpRun(head, stride * (k + 1), 8) });
  return style;
}

/** The scalp triangle whose centroid is highest (y), lowest (y), or furthest along an axis. */
export function extremeScalpTriangle(head: HeadMesh, score: (c: Vec3) => number): number {
  let best = -1;
  let bestScore = -Infinity;
  for (const t of head.scalpTriangles) {
    const s = score(centroid(head, t));
    if (s > bestScore) {
      bestScore = s;
      best = t;
    }
  }
  return best;
}

/**
 * `style` with wisps[index]'s key strand replaced by `local` points given in
 * its root frame ([along, across, normal], m; point 0 is taken as the root):
 * a strand of known shape, e.g. straight out along the normal, well clear
 * of the head so pasting it never pushes anything out.
 */
export function withLocalKeyStrand(head: HeadMesh, style: HairStyle, index: number, local: readonly Vec3[]): HairStyle {
  const wisp = style.wisps[index]!;
  const anchor = wisp.triangles[0]!;
  const frame = rootFrame(head, anchor);
  const root = centroid(head, anchor);
  const wisps = style.wisps.slice();
  wisps[index] = { ...wisp, keyStrand: local.map((p, i) => (i === 0 ? root : fromRootFrame(frame, root, p))) };
  return freezeAll({ ...style, wisps });
}

/** Control points out along the normal, leaning a little, 2 cm apart: clear of any convex patch of scalp. */
export const STRAIGHT_OUT: readonly Vec3[] = [
  [0, 0, 0],
  [0, 0, 0.02],
  [0.004, -0.003, 0.04],
  [0.012, 0.005, 0.06],
];
