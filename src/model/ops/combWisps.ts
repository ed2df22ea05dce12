import type { HeadMesh } from '../../geometry/head/HeadMesh';
import { centripetalCatmullRom } from '../../geometry/spline/catmullRom';
import { splineLength } from '../../geometry/spline/sampleByArcLength';
import { deepFreeze } from '../deepFreeze';
import type { HairStyle, Vec3, Wisp, WispId } from '../HairStyle';
import { evenlyAlong, StrandTracer } from '../presets/traceStrandPath';
import { anchorNormal } from '../scalpAnchor';
import { OpError } from './OpError';
import { requireSpacing } from './opChecks';

const OP = 'combWisps';

/** m: how high combed hair rests above the skin. */
export const COMB_LIFT = 0.004;

/** Arc length of a key strand as it is drawn: along its spline, not its control polygon. */
export function keyStrandLength(points: readonly Vec3[]): number {
  return splineLength(centripetalCatmullRom(points.flat()));
}

/**
 * A comb's path, traced only as far as asked and measured as it goes: each
 * step's length and the running arc length at each point, summed in the
 * order a path traced at once would be, so a prefix of it is the same
 * numbers however far it has been traced.
 */
class MeasuredPath {
  /** steps[i]: from point i − 1 to point i (steps[0] = 0). */
  readonly steps: number[] = [0];
  /** Arc length from the root to point i, summed step by step. */
  readonly along: number[] = [0];
  constructor(
    private readonly tracer: StrandTracer,
    /** How far the path may be traced at most, m. */
    private readonly limit: number,
  ) {}

  get points(): readonly Vec3[] {
    return this.tracer.points;
  }

  /** Traces on until the path is at least `length` long along itself, or as long as it may be. */
  reach(length: number): void {
    const { tracer } = this;
    this.measure();
    while (!tracer.reached(this.limit) && !(this.along[this.along.length - 1]! >= length)) {
      const short = length - this.along[this.along.length - 1]!;
      tracer.extend(Math.min(this.limit, tracer.traced + 1.25 * short + 0.005));
      this.measure();
    }
  }

  /** Measures the points traced since last time. */
  private measure(): void {
    const points = this.tracer.points;
    for (let i = this.along.length; i < points.length; i++) {
      const a = points[i - 1]!;
      const b = points[i]!;
      const step = Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
      this.steps.push(step);
      this.along.push(this.along[i - 1]! + step);
    }
  }
}

/**
 * `count` points at even arc length along the first `length` metres of the
 * path (all of it if it is shorter), ends included. The same numbers as
 * cutting the polyline there and measuring the piece again (the sums run
 * in the same order), without remeasuring the path for every try of the
 * comb's length fit.
 */
function evenlyAlongPrefix(path: MeasuredPath, length: number, count: number): Vec3[] {
  path.reach(length);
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
    const lengths = along.slice(0, i);
    lengths.push(along[i - 1]! + Math.hypot(cut[0] - a[0], cut[1] - a[1], cut[2] - a[2]));
    return evenlyAlong(prefix, lengths, count);
  }
  return evenlyAlong(points, along, count);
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
  // traced as far as the fit needs, up to half as long again as the strand, and the share of it
  // the control points span is fitted so that the spline through them is as long as the strand was.
  const tracer = new StrandTracer(head.distance, root, anchorNormal(head, wisp.triangles[0]!), { lift: COMB_LIFT, comb: () => direction, leaveAtSinks: true });
  const limit = target * 1.5 + 0.01;
  // The strand's own length first: the fit reaches on (MeasuredPath.reach) only as far as it needs,
  // which is seldom much more; tracing 15 % further up front was a sixth of the comb's tracing for nothing.
  tracer.extend(Math.min(limit, target + 0.002));
  const path = new MeasuredPath(tracer, limit);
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
