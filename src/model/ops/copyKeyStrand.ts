import { distanceAt, pushOutOfHead } from '../../geometry/head/DistanceGrid';
import type { HeadMesh } from '../../geometry/head/HeadMesh';
import { deepFreeze } from '../deepFreeze';
import { KEY_STRAND_CLEARANCE } from '../defaultKeyStrand';
import type { HairStyle, Vec3, WispId } from '../HairStyle';
import { LIMITS } from '../limits';
import { fromRootFrame, rootFrame, toRootFrame } from '../rootFrame';
import { triangleCentroid } from '../scalpAnchor';
import { OpError } from './OpError';
import { requireHead, requireInteger, requirePoint, requireSpacing, requireWisp } from './opChecks';

/**
 * A key strand's shape without its place on the head: the control points in
 * the root frame (rootFrame.ts: [along, across, normal], m) of the wisp it
 * was copied from, point 0 at [0, 0, 0]. What the strand clipboard holds, so
 * one shape can be pasted onto wisps anywhere on the scalp.
 */
export interface KeyStrandShape {
  readonly points: readonly Vec3[];
}

/** The shape of wisp `wispId`'s key strand, measured from its actual root (so point 0 is exactly [0, 0, 0]). */
export function copyKeyStrand(style: HairStyle, head: HeadMesh, wispId: WispId): KeyStrandShape {
  const op = 'copyKeyStrand';
  requireHead(op, style, head);
  const wisp = style.wisps[requireWisp(op, style, wispId)]!;
  const frame = rootFrame(head, wisp.triangles[0]!);
  const root = wisp.keyStrand[0]!;
  return deepFreeze({ points: wisp.keyStrand.map((p) => toRootFrame(frame, root, p)) });
}

/** Pushed to a little more than the clearance, so float rounding never leaves a pushed point just under it (as defaultKeyStrand does). */
const PUSH_TO = KEY_STRAND_CLEARANCE + 0.001;

/**
 * `shape` as a head-space key strand rooted at the centroid of `anchor`, in
 * that triangle's root frame. Points after the root that come closer than
 * KEY_STRAND_CLEARANCE to the skin are pushed out; points already clear are
 * left exactly where the frame puts them, so the shape survives unchanged
 * wherever it fits. Consecutive points are checked for spacing. Shared by pasteKeyStrand and duplicateWisp; `op` names
 * the caller in errors, `label` the wisp.
 */
export function placeKeyStrand(op: string, head: HeadMesh, shape: KeyStrandShape, anchor: number, label: string): Vec3[] {
  const points: unknown = shape?.points;
  if (!Array.isArray(points)) throw new OpError(op, 'the key strand shape must hold an array of points');
  requireInteger(op, 'the number of control points in the shape', points.length, LIMITS.minControlPoints, LIMITS.maxControlPoints);
  const frame = rootFrame(head, anchor);
  const root = triangleCentroid(head, anchor);
  const grid = head.distance;
  const m = LIMITS.maxCoordinate;
  const keyStrand = points.map((local: unknown, i): Vec3 => {
    const l = requirePoint(op, `shape point ${i}`, local);
    // The root sits on the anchor's centroid whatever point 0 says: the validator ties it there.
    if (i === 0) return root;
    const p = fromRootFrame(frame, root, l);
    let q: Vec3 = p;
    if (distanceAt(grid, p[0], p[1], p[2]) < KEY_STRAND_CLEARANCE) {
      const xyz = Float64Array.of(p[0], p[1], p[2]);
      // Deep inside (a shape pointing into the head) the push can fail or stop short; a strand through the skull is no paste.
      const pushed = pushOutOfHead(grid, xyz, 0, PUSH_TO);
      if (!pushed || distanceAt(grid, xyz[0]!, xyz[1]!, xyz[2]!) < KEY_STRAND_CLEARANCE) {
        throw new OpError(op, `control point ${i} would lie inside the head on wisp "${label}" and cannot be pushed out`);
      }
      q = [xyz[0]!, xyz[1]!, xyz[2]!];
    }
    if (q.some((x) => Math.abs(x) > m)) throw new OpError(op, `control point ${i} would lie beyond ${m} m on wisp "${label}"`);
    return q;
  });
  // Pushing can bring two points together; say which wisp, since a paste may have many targets.
  try {
    requireSpacing(op, keyStrand);
  } catch (error) {
    throw error instanceof OpError ? new OpError(op, `${error.reason} on wisp "${label}"`) : error;
  }
  return keyStrand;
}
