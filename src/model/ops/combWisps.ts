import type { HeadMesh } from '../../geometry/head/HeadMesh';
import { centripetalCatmullRom } from '../../geometry/spline/catmullRom';
import { sampleByArcLength } from '../../geometry/spline/sampleByArcLength';
import { deepFreeze } from '../deepFreeze';
import type { HairStyle, Vec3, Wisp, WispId } from '../HairStyle';
import { evenlyAlong, traceStrandPath } from '../presets/traceStrandPath';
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

/** A traced path measured once: each step's length and the running arc length at each point. */
interface MeasuredPath {
  readonly points: readonly Vec3[];
  /** steps[i]: from point i − 1 to point i (steps[0] = 0). */
  readonly steps: Float64Array;
  /** Arc length from the root to point i, summed step by step. */
  readonly along: Float64Array;
}

function measure(points: readonly Vec3[]): MeasuredPath {
  const steps = new Float64Array(points.length);
  const along = new Float64Array(points.length);
  for (let i = 1; i < points.length; i++) {
    const a = points[i - 1]!;
    const b = points[i]!;
    steps[i] = Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    along[i] = along[i - 1]! + steps[i]!;
  }
  return { points, steps, along };
}

/**
 * `count` points at even arc length along the first `length` metres of the
 * path (all of it if it is shorter), ends included. The same numbers as
 * cutting the polyline there and measuring the piece again (the sums run
 * in the same order), without remeasuring the path for every try of the
 * comb's length fit.
 */
function evenlyAlongPrefix(path: MeasuredPath, length: number, count: number): Vec3[] {
  const { points, steps, along } = path;
  for (let i = 1; i < points.length; i++) {
    if (!(along[i]! >= length)) continue;
    const a = points[i - 1]!;
    const b = points[i]!;
    const step = steps[i]!;
    const t = step > 0 ? (length - along[i - 1]!) / step : 0;
    const cut: Vec3 = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])];
    const prefix = points.slice(0, i);
    prefix.push(cut);
    const lengths = Array.from(along.subarray(0, i));
    lengths.push(along[i - 1]! + Math.hypot(cut[0] - a[0], cut[1] - a[1], cut[2] - a[2]));
    return evenlyAlong(prefix, lengths, count);
  }
  return evenlyAlong(points, Array.from(along), count);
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
 * add up stroke after stroke. `target` is that spline length, where the
 * caller has it already (a brush that sampled the strand).
 */
export function combKeyStrand(head: HeadMesh, wisp: Wisp, direction: Vec3, target = keyStrandLength(wisp.keyStrand)): Vec3[] {
  const root = wisp.keyStrand[0]!;
  const count = wisp.keyStrand.length;
  // A traced path does not depend on how long it is traced (a longer one only goes on), so it is
  // traced once with room to spare, and the share of it the control points span is fitted so that
  // the spline through them is as long as the strand was.
  const path = measure(traceStrandPath(head.distance, root, anchorNormal(head, wisp.triangles[0]!), { length: target * 1.5 + 0.01, lift: COMB_LIFT, comb: () => direction }));
  const along = (span: number): Vec3[] => {
    const points = evenlyAlongPrefix(path, span, count);
    points[0] = root;
    return points;
  };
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
