import { deepFreeze } from './deepFreeze';
import type { HairStyle, Vec3, Wisp } from './HairStyle';
import { LIMITS } from './limits';

/**
 * Control points are kept on a 10 µm grid (an eighth of a hair's width, far
 * below what anyone can see or place): a coordinate on the grid is a small
 * whole number of steps, so share links carry it in two or three bytes and
 * still give back exactly the same document.
 */
export const STEPS_PER_METRE = 1e5;

/** The grid coordinate nearest `v` (never −0, which JSON cannot carry). */
export function snapCoordinate(v: number): number {
  return (Math.round(v * STEPS_PER_METRE) || 0) / STEPS_PER_METRE;
}

/** Whether `v` is exactly a grid coordinate. */
export function onGrid(v: number): boolean {
  return !Object.is(v, -0) && snapCoordinate(v) === v;
}

function snapPoint(p: Vec3): Vec3 {
  return onGrid(p[0]) && onGrid(p[1]) && onGrid(p[2]) ? p : [snapCoordinate(p[0]), snapCoordinate(p[1]), snapCoordinate(p[2])];
}

/**
 * The wisp with its key strand's control points on the grid. The root stays
 * exactly where it is (the anchor triangle's centroid); a wisp whose points
 * would come closer than the spline allows once snapped is kept as it is.
 */
export function snapWisp(wisp: Wisp): Wisp {
  const points = wisp.keyStrand.map((p, i) => (i === 0 ? p : snapPoint(p)));
  if (points.every((p, i) => p === wisp.keyStrand[i])) return wisp;
  for (let i = 1; i < points.length; i++) {
    const a = points[i - 1]!;
    const b = points[i]!;
    if (Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]) < LIMITS.minControlPointSpacing) return wisp;
  }
  return { ...wisp, keyStrand: points };
}

/** `next` with the key strands of the wisps that changed since `previous` snapped to the grid (unchanged wisps keep their identity). */
export function snapChangedWisps(previous: HairStyle, next: HairStyle): HairStyle {
  if (next === previous) return next;
  const before = new Set(previous.wisps);
  let changed = false;
  const wisps = next.wisps.map((wisp) => {
    if (before.has(wisp)) return wisp;
    const snapped = snapWisp(wisp);
    if (snapped !== wisp) changed = true;
    return snapped;
  });
  return changed ? deepFreeze({ ...next, wisps }) : next;
}
