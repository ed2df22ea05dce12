import { distanceAt } from '../../geometry/head/DistanceGrid';
import type { HeadMesh } from '../../geometry/head/HeadMesh';
import { centripetalCatmullRom, evaluateSegment } from '../../geometry/spline/catmullRom';
import type { Vec3, Wisp, WispId, WispParams } from '../HairStyle';
import type { Modifier } from '../modifiers';
import { anchorNormal, triangleCentroid } from '../scalpAnchor';
import { partitionScalp } from './partitionScalp';
import { controlPointCount, controlPointsBending } from './traceStrandPath';

/** Where a wisp's key strand starts: its anchor triangle's centroid and the scalp normal there (head space). */
export function anchor(head: HeadMesh, triangle: number): { root: Vec3; normal: Vec3 } {
  return { root: triangleCentroid(head, triangle), normal: anchorNormal(head, triangle) };
}

function round(p: Vec3): Vec3 {
  // Tenth-of-a-millimetre precision keeps preset files small and exact in JSON.
  const r = (v: number): number => Math.round(v * 1e5) / 1e5;
  return [r(p[0]), r(p[1]), r(p[2])];
}

/** `count` wisps covering the scalp (partitionScalp), each with the key strand `keyStrand` combs from its anchor triangle. */
export function wispsOf(
  head: HeadMesh,
  count: number,
  keyStrand: (triangle: number, index: number) => Vec3[],
  params: WispParams,
  modifiers: readonly Modifier[] = [],
): Wisp[] {
  return partitionScalp(head, count).map((triangles, i) => {
    const points = keyStrand(triangles[0]!, i);
    // The root is exactly the anchor centroid; the rest rounded for compact files.
    const anchorRoot = anchor(head, triangles[0]!).root;
    return {
      id: `w${i + 1}` as WispId,
      triangles,
      keyStrand: [anchorRoot, ...points.slice(1).map(round)],
      params,
      modifiers,
    };
  });
}

/** 0 at or below `from`, 1 at or above `to`, linear between: how far a point is into a region of the head. */
export function ramp(value: number, from: number, to: number): number {
  return Math.min(1, Math.max(0, (value - from) / (to - from)));
}

/** Moves a control point that lies closer than `clearance` (metres) to the skin out along the distance gradient. */
export function liftOutOfHead(head: HeadMesh, p: Vec3, clearance: number): Vec3 {
  const grid = head.distance;
  let q: Vec3 = p;
  for (let step = 0; step < 4; step++) {
    const d = distanceAt(grid, q[0], q[1], q[2]);
    if (d >= clearance) break;
    const e = grid.cell * 0.5;
    const g: Vec3 = [
      distanceAt(grid, q[0] + e, q[1], q[2]) - distanceAt(grid, q[0] - e, q[1], q[2]),
      distanceAt(grid, q[0], q[1] + e, q[2]) - distanceAt(grid, q[0], q[1] - e, q[2]),
      distanceAt(grid, q[0], q[1], q[2] + e) - distanceAt(grid, q[0], q[1], q[2] - e),
    ];
    const l = Math.hypot(...g) || 1;
    q = [q[0] + (g[0] / l) * (clearance - d), q[1] + (g[1] / l) * (clearance - d), q[2] + (g[2] / l) * (clearance - d)];
  }
  return q;
}

/** m: how far the key strands of the gallery's presets keep from the skin (see keepSplineOutOfHead). */
export const KEY_STRAND_CLEARANCE = 0.001;

/**
 * The key strand of a traced path: about one control point per `spacing`
 * metres (4 to `max`), closer together where it bends (controlPointsBending,
 * `bend` metres per radian), its spline kept clear of the skin.
 */
export function keyStrandAlong(head: HeadMesh, path: readonly Vec3[], spacing: number, max: number, bend: number): Vec3[] {
  return keepSplineOutOfHead(head, controlPointsBending(path, controlPointCount(path, spacing, 4, max), bend), KEY_STRAND_CLEARANCE);
}

const SAMPLES_PER_SPAN = 16;
const _point = new Float64Array(3);

/**
 * Moves a key strand's control points (never the root) out from the head
 * until the spline through them keeps `clearance` metres from the skin
 * (less within the first millimetres, where it leaves the root). Control
 * points far apart bridge the skull's curve, and the span between them
 * would sink into it; the generator would push the hair back out, but the
 * key strand a person edits should not lie inside the head either.
 */
export function keepSplineOutOfHead(head: HeadMesh, points: readonly Vec3[], clearance: number): Vec3[] {
  const moved: Vec3[] = points.slice();
  const root = points[0]!;
  for (let pass = 0; pass < 8; pass++) {
    const curve = centripetalCatmullRom(moved.flat());
    let changed = false;
    for (let s = 0; s < moved.length - 1; s++) {
      const t1 = curve.knots[s + 1]!;
      const t2 = curve.knots[s + 2]!;
      let deficit = 0;
      let at = 0;
      for (let k = 1; k < SAMPLES_PER_SPAN; k++) {
        evaluateSegment(curve, s, t1 + ((t2 - t1) * k) / SAMPLES_PER_SPAN, _point, 0);
        const fromRoot = Math.hypot(_point[0]! - root[0], _point[1]! - root[1], _point[2]! - root[2]);
        const wanted = Math.min(clearance, 0.5 * fromRoot);
        const short = wanted - distanceAt(head.distance, _point[0]!, _point[1]!, _point[2]!);
        if (short > deficit) {
          deficit = short;
          at = k / SAMPLES_PER_SPAN;
        }
      }
      if (deficit <= 1e-5) continue;
      // The span's two ends move out in proportion to their pull on the sinking
      // sample (the least movement that lifts it, were the span linear); the root stays.
      const pull = s === 0 ? [0, at] : [1 - at, at];
      const norm = pull[0]! ** 2 + pull[1]! ** 2;
      for (let e = 0; e < 2; e++) {
        const i = s + e;
        if (i === 0 || pull[e]! === 0) continue;
        const p = moved[i]!;
        const push = Math.min(3 * deficit, (deficit * pull[e]!) / norm);
        moved[i] = liftOutOfHead(head, p, distanceAt(head.distance, p[0], p[1], p[2]) + push);
      }
      changed = true;
    }
    if (!changed) break;
  }
  return moved;
}
