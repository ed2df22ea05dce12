import { pushOutOfHead, type DistanceGrid } from '../geometry/head/DistanceGrid';
import type { HeadMesh } from '../geometry/head/HeadMesh';
import type { Vec3 } from './HairStyle';
import { anchorNormal, triangleCentroid } from './scalpAnchor';

/** Segment lengths of a new key strand, root to tip: 0.12 m in all, short at the root where it bends most. */
const SEGMENTS = [0.02, 0.03, 0.035, 0.035];
/** m: how far above the scalp every control point after the root must stay. Pushed to a little more, so the check has slack. */
export const KEY_STRAND_CLEARANCE = 0.005;
const PUSH_TO = KEY_STRAND_CLEARANCE + 0.001;

const normalize = (x: number, y: number, z: number): Vec3 => {
  const length = Math.hypot(x, y, z);
  return [x / length, y / length, z / length];
};

/**
 * The direction hair is combed along the scalp at a root whose normal is n:
 * gravity plus a pull toward the back of the head, projected onto the
 * tangent plane. The pull grows as the scalp faces forward (n.z → 1), so at
 * the hairline hair is swept up and back over the head rather than down
 * over the face; on the sides and the back gravity wins and hair falls.
 */
export function combDirection(n: Vec3): Vec3 {
  const facing = Math.max(0, n[2]);
  const back = 0.3 + 4 * facing * facing;
  const f: Vec3 = [0, -1, -back];
  const along = f[0] * n[0] + f[1] * n[1] + f[2] * n[2];
  const t: Vec3 = [f[0] - along * n[0], f[1] - along * n[1], f[2] - along * n[2]];
  // Only where the scalp faces exactly along f (nowhere on a head) is the projection empty: then back (−z) along the scalp.
  if (Math.hypot(t[0], t[1], t[2]) < 1e-6) return normalize(n[0] * n[2], n[1] * n[2], -1 + n[2] * n[2]);
  return normalize(t[0], t[1], t[2]);
}

/** How much gravity (−y) the third and fourth segments add to the comb direction: the strand bends over, then falls. */
const FALL = [0.3, 1];

const centres = new WeakMap<HeadMesh, Vec3>();

/** Centre of the head's bounding box, cached per head (one pass over its vertices). */
function headCentre(head: HeadMesh): Vec3 {
  let centre = centres.get(head);
  if (!centre) {
    const lo = [Infinity, Infinity, Infinity];
    const hi = [-Infinity, -Infinity, -Infinity];
    const p = head.positions;
    for (let i = 0; i < p.length; i++) {
      const k = i % 3;
      if (p[i]! < lo[k]!) lo[k] = p[i]!;
      if (p[i]! > hi[k]!) hi[k] = p[i]!;
    }
    centre = [(lo[0]! + hi[0]!) / 2, (lo[1]! + hi[1]!) / 2, (lo[2]! + hi[2]!) / 2];
    centres.set(head, centre);
  }
  return centre;
}

/**
 * Which way is "out" at a point of a strand in the air: away from the head's
 * centre. Smoother than the skin's normal (which flips around the ears and
 * is undefined beyond the distance grid), and what combing needs: where the
 * strand is on the head, not the detail of the skin under it.
 */
function outward(head: HeadMesh, p: Vec3): Vec3 {
  const c = headCentre(head);
  return normalize(p[0] - c[0], p[1] - c[1], p[2] - c[2]);
}

/**
 * p moved out of the head to PUSH_TO above the skin if it is closer
 * (pushOutOfHead works on packed xyz). Beyond its grid the distance field
 * reports "far"; the mannequin's grid ends a centimetre or more from the skin.
 */
function outside(grid: DistanceGrid, p: Vec3): Vec3 {
  const xyz = Float64Array.of(p[0], p[1], p[2]);
  return pushOutOfHead(grid, xyz, 0, PUSH_TO) ? [xyz[0]!, xyz[1]!, xyz[2]!] : p;
}

/**
 * The key strand a new wisp starts with: five control points, the root at
 * the centroid of `anchor`; the first segment leaves along the scalp normal,
 * the second leans into the comb direction, the last two follow the comb
 * direction where they are with more and more gravity (−y): about 0.12 m in
 * all. Each point after the root is pushed out of the head's distance field
 * to stay ≥ 5 mm above the skin and put back at its segment's length from
 * the point before, so the strand drapes over the scalp instead of passing
 * through it. About 0.05 ms.
 */
export function defaultKeyStrand(head: HeadMesh, anchor: number): Vec3[] {
  const grid = head.distance;
  const root = triangleCentroid(head, anchor);
  const n = anchorNormal(head, anchor);
  const points: Vec3[] = [root];
  for (let i = 0; i < SEGMENTS.length; i++) {
    const from = points[i]!;
    let d: Vec3;
    if (i === 0) d = n;
    else if (i === 1) {
      const t = combDirection(n);
      d = normalize(n[0] + 2 * t[0], n[1] + 2 * t[1], n[2] + 2 * t[2]);
    } else {
      const t = combDirection(outward(head, from));
      d = normalize(t[0], t[1] - FALL[i - 2]!, t[2]);
    }
    const length = SEGMENTS[i]!;
    const p = outside(grid, [from[0] + d[0] * length, from[1] + d[1] * length, from[2] + d[2] * length]);
    const back = normalize(p[0] - from[0], p[1] - from[1], p[2] - from[2]);
    points.push(outside(grid, [from[0] + back[0] * length, from[1] + back[1] * length, from[2] + back[2] * length]));
  }
  return points;
}
