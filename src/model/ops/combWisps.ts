import type { HeadMesh } from '../../geometry/head/HeadMesh';
import { centripetalCatmullRom } from '../../geometry/spline/catmullRom';
import { sampleByArcLength } from '../../geometry/spline/sampleByArcLength';
import { deepFreeze } from '../deepFreeze';
import type { HairStyle, Vec3, Wisp, WispId } from '../HairStyle';
import { controlPointsAlong, traceStrandPath } from '../presets/traceStrandPath';
import { anchorNormal } from '../scalpAnchor';
import { OpError } from './OpError';
import { requireSpacing } from './opChecks';

const OP = 'combWisps';

/** m: how high combed hair rests above the skin. */
export const COMB_LIFT = 0.004;

/** Arc length of a key strand as it is drawn: along its spline, not its control polygon. */
export function keyStrandLength(points: readonly Vec3[]): number {
  return sampleByArcLength(centripetalCatmullRom(points.flat()), 2).length;
}

/** The first `length` metres of a polyline (all of it if it is shorter). */
function pathPrefix(path: readonly Vec3[], length: number): Vec3[] {
  const out: Vec3[] = [path[0]!];
  let travelled = 0;
  for (let i = 1; i < path.length; i++) {
    const a = path[i - 1]!;
    const b = path[i]!;
    const step = Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    if (travelled + step >= length) {
      const t = step > 0 ? (length - travelled) / step : 0;
      out.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])]);
      return out;
    }
    travelled += step;
    out.push(b);
  }
  return out;
}

/** Relative error in length a comb may leave: a hundred strokes stay well inside a per cent. */
const LENGTH_TOLERANCE = 1e-5;

/**
 * A key strand combed in `direction`: it leaves the root along the scalp
 * normal, lies along the skin the way the comb went, and hangs under gravity
 * where the head curves away beneath it — as brushed hair does. Its length
 * (along its spline, as drawn) and number of control points are kept: the
 * comb runs on every pointer move of a stroke, over what the stroke has
 * combed so far, so a length lost to chords across the path's bends would
 * add up stroke after stroke.
 */
export function combKeyStrand(head: HeadMesh, wisp: Wisp, direction: Vec3): Vec3[] {
  const root = wisp.keyStrand[0]!;
  const count = wisp.keyStrand.length;
  const target = keyStrandLength(wisp.keyStrand);
  // A traced path does not depend on how long it is traced (a longer one only goes on), so it is
  // traced once with room to spare, and the share of it the control points span is fitted so that
  // the spline through them is as long as the strand was.
  const path = traceStrandPath(head.distance, root, anchorNormal(head, wisp.triangles[0]!), { length: target * 1.5 + 0.01, lift: COMB_LIFT, comb: () => direction });
  const along = (span: number): Vec3[] => [root, ...controlPointsAlong(pathPrefix(path, span), count).slice(1)];
  let span = target;
  let points = along(span);
  for (let round = 0; round < 8; round++) {
    const got = keyStrandLength(points);
    if (Math.abs(got - target) <= LENGTH_TOLERANCE * target) break;
    span *= target / got;
    points = along(span);
  }
  return points;
}

/**
 * Combs the given wisps' key strands in one direction (a stroke of the comb
 * tool over them). `direction` is in head space; only its direction along
 * the skin matters. Wisps not named keep their identity.
 */
export function combWisps(style: HairStyle, { head, wispIds, direction }: { readonly head: HeadMesh; readonly wispIds: readonly WispId[]; readonly direction: Vec3 }): HairStyle {
  const length = Math.hypot(direction[0], direction[1], direction[2]);
  if (!Number.isFinite(length) || length < 1e-9) throw new OpError(OP, 'the comb direction must be a non-zero vector');
  const d: Vec3 = [direction[0] / length, direction[1] / length, direction[2] / length];
  const ids = new Set(wispIds);
  let changed = false;
  const wisps = style.wisps.map((wisp) => {
    if (!ids.has(wisp.id)) return wisp;
    const keyStrand = combKeyStrand(head, wisp, d);
    requireSpacing(OP, keyStrand);
    changed = true;
    return { ...wisp, keyStrand };
  });
  for (const id of ids) if (!style.wisps.some((w) => w.id === id)) throw new OpError(OP, `there is no wisp ${id}`);
  return changed ? deepFreeze({ ...style, wisps }) : style;
}
