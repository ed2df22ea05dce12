import { distanceAt, type DistanceGrid } from '../../geometry/head/DistanceGrid';
import type { Vec3 } from '../HairStyle';

/** How a preset combs its hair: the direction a strand wants to go at a point (need not be unit). */
export type CombDirection = (point: Vec3, root: Vec3) => Vec3;

export interface TraceOptions {
  /** Total length of the path, metres. */
  readonly length: number;
  /** Height the strand rests at above the skin (the style's volume), metres. */
  readonly lift: number;
  readonly comb: CombDirection;
  /** How quickly the strand turns toward where it wants to go, per metre. */
  readonly stiffness?: number;
  /** Stop early once the strand falls below this height (a hem), metres. */
  readonly hemY?: number;
  /**
   * false: the strand rests on the skin its whole length, even where the head
   * curves away beneath it (short hair does not hang free). Default true.
   */
  readonly hang?: boolean;
  /**
   * true: where the way it is combed has (almost) no part along the skin,
   * or turns it back on itself (combed into the head, or toward a point the
   * comb converges on, as "up" does at the crown), the strand leaves the
   * skin there and hangs free: resting, it wandered to and fro within a
   * few centimetres, and a comb fitted its length to that pile (long hair
   * combed up came out a tenth as long). Combed upward and out of the skin
   * there, it stands up the comb's way instead (hair combed up stays up).
   * Default false (the presets).
   */
  readonly leaveAtSinks?: boolean;
}

/** Of the way it is combed, the share along the skin below which a strand resting there (leaveAtSinks) hangs instead. */
const ALONG_SKIN = 0.2;
/** The share of the way it is combed that must point up for a strand with no way on along the skin to stand up it rather than hang (leaveAtSinks). */
const UPWARD = 0.3;
/** The cosine between that way and the strand's heading below which it turns it back (leaveAtSinks). */
const TURNS_BACK = -0.2;

/**
 * Whether the way a strand resting on the skin is combed, (wx, wy, wz) with
 * `into` = its part along the normal n, leaves it no way on along the skin
 * (leaveAtSinks): its part along the skin is (almost) nothing, or turns the
 * heading (dx, dy, dz) back on itself.
 */
function noWayOn(wx: number, wy: number, wz: number, into: number, n: Float64Array, dx: number, dy: number, dz: number): boolean {
  const ax = wx - into * n[0]!;
  const ay = wy - into * n[1]!;
  const az = wz - into * n[2]!;
  const along = Math.hypot(ax, ay, az) || 1;
  return along < ALONG_SKIN * Math.hypot(wx, wy, wz) || ax * dx + ay * dy + az * dz < TURNS_BACK * along;
}

/** Whether a strand heading (dx, dy, dz) lies along the skin of normal n, within 30°: it has left the root and lain down (leaveAtSinks only asks then). */
function lyingDown(dx: number, dy: number, dz: number, n: Float64Array): boolean {
  const up = dx * n[0]! + dy * n[1]! + dz * n[2]!;
  return up * up < 0.25;
}

const STEP = 0.002;

/** The unit gradient of the distance (central differences half a cell wide) at (x, y, z), into `out`. */
function gradientInto(grid: DistanceGrid, x: number, y: number, z: number, out: Float64Array): void {
  const e = grid.cell * 0.5;
  const gx = distanceAt(grid, x + e, y, z) - distanceAt(grid, x - e, y, z);
  const gy = distanceAt(grid, x, y + e, z) - distanceAt(grid, x, y - e, z);
  const gz = distanceAt(grid, x, y, z + e) - distanceAt(grid, x, y, z - e);
  const l = Math.hypot(gx, gy, gz) || 1;
  out[0] = gx / l;
  out[1] = gy / l;
  out[2] = gz / l;
}

const DOWN: Vec3 = [0, -1, 0];
const _n = new Float64Array(3);
const _m = new Float64Array(3);

/**
 * Traces where a combed strand lies, as a polyline from its root: it leaves
 * the scalp along the normal, turns toward the comb direction (kept in the
 * skin's tangent plane while close to the head), rises to `lift` above the
 * skin and never sinks below it — the way brushed hair rests on a head —
 * and falls under gravity once it has left the head.
 */
export function traceStrandPath(grid: DistanceGrid, root: Vec3, normal: Vec3, options: TraceOptions): Vec3[] {
  const tracer = new StrandTracer(grid, root, normal, options);
  tracer.extend(options.length);
  return tracer.points;
}

/**
 * traceStrandPath, a step at a time: `extend` traces on to a length, and a
 * path traced on in pieces is the one traced at once (each step depends
 * only on the steps before it and how far it is from the root), so the
 * comb can trace only as far as its length fit turns out to need.
 *
 * In plain numbers rather than a vector per step: the comb brush traces a
 * path for every wisp under every dab.
 */
export class StrandTracer {
  /** The path so far, from the root. */
  readonly points: Vec3[];
  private readonly stiffness: number;
  private p: Vec3;
  private dx: number;
  private dy: number;
  private dz: number;
  // Combed hair lies on the head until the head curves away beneath it
  // (the skin faces downward); from there it hangs free under gravity.
  private resting = true;
  /** Combed upward off the skin where the comb had no way on along it (leaveAtSinks): it goes the comb's way into the air. */
  private standing = false;
  private steps = 0;
  private stopped = false;

  constructor(
    private readonly grid: DistanceGrid,
    private readonly root: Vec3,
    normal: Vec3,
    private readonly options: Omit<TraceOptions, 'length'>,
  ) {
    this.stiffness = options.stiffness ?? 60;
    this.points = [root];
    this.p = root;
    [this.dx, this.dy, this.dz] = normal;
  }

  /** Steps taken so far, STEP metres each. */
  get traced(): number {
    return this.steps * STEP;
  }

  /** Whether extend(length) would trace no further: it has been traced that far, or ended at its hem. */
  reached(length: number): boolean {
    return this.stopped || this.steps >= Math.ceil(length / STEP);
  }

  /** Traces on until the path is `length` metres from the root in steps (or reaches its hem). */
  extend(length: number): void {
    const { grid, options, root } = this;
    const n = _n;
    const m = _m;
    let p = this.p;
    let { dx, dy, dz, resting, standing } = this;
    const steps = Math.ceil(length / STEP);
    let i = this.steps + 1;
    for (; i <= steps && !this.stopped; i++) {
      const travelled = i * STEP;
      gradientInto(grid, p[0], p[1], p[2], n);
      if (resting && n[1]! < -0.2 && options.hang !== false) resting = false;
      // Where it wants to go: the comb's way while resting (or standing), straight down once hanging.
      let [wx, wy, wz] = resting || standing ? options.comb(p, root) : DOWN;
      let into = wx * n[0]! + wy * n[1]! + wz * n[2]!;
      if (options.leaveAtSinks && resting && lyingDown(dx, dy, dz, n) && noWayOn(wx, wy, wz, into, n, dx, dy, dz)) {
        // Combed upward and out of the skin, the strand stands up the comb's way; otherwise it hangs from here.
        resting = false;
        standing = wy > UPWARD * Math.hypot(wx, wy, wz) && into > 0;
        if (!standing) {
          [wx, wy, wz] = DOWN;
          into = wx * n[0]! + wy * n[1]! + wz * n[2]!;
        }
      }
      // Along the skin, never into it.
      if (resting || into < 0) {
        wx -= into * n[0]!;
        wy -= into * n[1]!;
        wz -= into * n[2]!;
      }
      const wl = Math.hypot(wx, wy, wz) || 1;
      wx /= wl;
      wy /= wl;
      wz /= wl;
      // Leave the root along the normal for the first few millimetres.
      const turn = Math.min(1, this.stiffness * STEP) * (travelled < 0.006 ? 0.25 : 1);
      dx += turn * (wx - dx);
      dy += turn * (wy - dy);
      dz += turn * (wz - dz);
      const dl = Math.hypot(dx, dy, dz) || 1;
      dx /= dl;
      dy /= dl;
      dz /= dl;
      let nx = p[0] + dx * STEP;
      let ny = p[1] + dy * STEP;
      let nz = p[2] + dz * STEP;
      // Height above the skin: `lift` once clear of the root (reached gradually);
      // resting hair is held at it, hanging hair only kept from sinking below.
      const height = Math.min(options.lift, travelled * 0.5);
      const skin = distanceAt(grid, nx, ny, nz);
      if (skin < height || (resting && travelled > 0.006)) {
        gradientInto(grid, nx, ny, nz, m);
        const push = height - skin;
        nx += m[0]! * push;
        ny += m[1]! * push;
        nz += m[2]! * push;
        const inward = dx * m[0]! + dy * m[1]! + dz * m[2]!;
        if (inward < 0 || resting) {
          dx -= inward * m[0]!;
          dy -= inward * m[1]!;
          dz -= inward * m[2]!;
          const l = Math.hypot(dx, dy, dz) || 1;
          dx /= l;
          dy /= l;
          dz /= l;
        }
      }
      p = [nx, ny, nz];
      this.points.push(p);
      if (options.hemY !== undefined && p[1] < options.hemY && travelled > 0.03) this.stopped = true;
    }
    this.steps = i - 1;
    this.p = p;
    this.dx = dx;
    this.dy = dy;
    this.dz = dz;
    this.resting = resting;
    this.standing = standing;
  }
}

/** `count` points at even arc length along a polyline, ends included: the key strand's control points. */
export function controlPointsAlong(path: readonly Vec3[], count: number): Vec3[] {
  const lengths = [0];
  for (let i = 1; i < path.length; i++) {
    const a = path[i - 1]!;
    const b = path[i]!;
    lengths.push(lengths[i - 1]! + Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]));
  }
  return evenlyAlong(path, lengths, count);
}

/** Arc length of a polyline, metres. */
export function pathLength(path: readonly Vec3[]): number {
  let total = 0;
  for (let i = 1; i < path.length; i++) {
    const a = path[i - 1]!;
    const b = path[i]!;
    total += Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
  }
  return total;
}

/** Control points for a key strand along `path`: one per `spacing` metres plus the ends, between `min` and `max`. */
export function controlPointCount(path: readonly Vec3[], spacing: number, min: number, max: number): number {
  return Math.min(max, Math.max(min, Math.round(pathLength(path) / spacing) + 1));
}

/** m: where controlPointsBending puts the first control point after the root. */
const ROOT_STEP = 0.01;

/**
 * `count` control points along a polyline: the root, one a centimetre out
 * (so the spline leaves the root the way the strand does, rather than on a
 * chord that cuts under the curve of the skull), then the rest spaced evenly
 * in arc length plus `bend` metres per radian the path turns: close together
 * where it curves over the head, far apart where it hangs straight. A long
 * strand gets a spline that follows the skull with the few points a key
 * strand may have.
 */
export function controlPointsBending(path: readonly Vec3[], count: number, bend: number): Vec3[] {
  let first = 1;
  let travelled = 0;
  for (; first < path.length - 1; first++) {
    const a = path[first - 1]!;
    const b = path[first]!;
    travelled += Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    if (travelled >= ROOT_STEP) break;
  }
  const rest = path.slice(first);
  if (count < 3 || rest.length < 2) return controlPointsAlong(path, count);
  const measure = [0];
  for (let i = 1; i < rest.length; i++) {
    const a = rest[i - 1]!;
    const b = rest[i]!;
    let turned = 0;
    if (i >= 2) {
      const z = rest[i - 2]!;
      const u = [a[0] - z[0], a[1] - z[1], a[2] - z[2]];
      const v = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
      const lu = Math.hypot(u[0]!, u[1]!, u[2]!);
      const lv = Math.hypot(v[0]!, v[1]!, v[2]!);
      if (lu > 0 && lv > 0) turned = Math.acos(Math.min(1, Math.max(-1, (u[0]! * v[0]! + u[1]! * v[1]! + u[2]! * v[2]!) / (lu * lv))));
    }
    measure.push(measure[i - 1]! + Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]) + bend * turned);
  }
  return [path[0]!, ...evenlyAlong(rest, measure, count - 1)];
}

/** `count` points of a polyline at even steps of a measure that grows along it (`measure[i]` at point i), ends included. */
export function evenlyAlong(path: readonly Vec3[], measure: readonly number[], count: number): Vec3[] {
  const lengths = measure;
  const total = lengths[lengths.length - 1]!;
  const points: Vec3[] = [];
  let j = 1;
  for (let k = 0; k < count; k++) {
    const target = (total * k) / (count - 1);
    while (j < path.length - 1 && lengths[j]! < target) j++;
    const a = path[j - 1]!;
    const b = path[j]!;
    const span = lengths[j]! - lengths[j - 1]!;
    const t = span > 0 ? Math.min(1, Math.max(0, (target - lengths[j - 1]!) / span)) : 0;
    points.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])]);
  }
  points[0] = path[0]!;
  return points;
}
