import { distanceAt, pushOutOfHead, type DistanceGrid } from '../../../geometry/head/DistanceGrid';
import type { HeadMesh } from '../../../geometry/head/HeadMesh';
import type { Vec3 } from '../../HairStyle';
import { LIMITS } from '../../limits';
import { COMB_LIFT, keyStrandLength } from '../combWisps';
import type { StrandSamples } from './strandsUnderBrush';

/**
 * Putting a brushed key strand back in order: its length as it was, its
 * points out of the skin, its control points far enough apart. Brushes
 * move points freely; these are the steps after.
 */

/** m: no brush makes a key strand shorter (Shrink, Cut). */
export const MIN_KEY_STRAND_LENGTH = 0.005;
/** m: how far a brush keeps the points it moves out of the skin (half what the comb rests hair at). */
export const BRUSH_LIFT = COMB_LIFT / 2;
/** m: the least clearance a point is pushed to; exactly 0 would let rounding leave it inside. */
const MIN_CLEARANCE = 1e-5;
/** A resampled strand keeps its control points this many times the least spacing apart, so chords shorter than arcs stay legal. */
const SPACING_MARGIN = 4;
/** Push-and-reach steps a relayed point takes to sit both out of the skin and a span from its predecessor. */
const COLLIDE_STEPS = 4;
/** Rescalings of the spans settleStrand makes at most to bring the spline to its length. */
const LENGTH_ROUNDS = 4;
/** Relative length error left alone: what the comb itself leaves (see combKeyStrand). */
const LENGTH_TOLERANCE = 1e-5;

/**
 * How far out of the skin a point that was at `was` must be: BRUSH_LIFT,
 * or where it was if that was closer, so a brush that barely moves a
 * point resting near the skin does not jerk it outward.
 */
function clearance(grid: DistanceGrid, was: Vec3): number {
  return Math.max(MIN_CLEARANCE, Math.min(BRUSH_LIFT, distanceAt(grid, was[0], was[1], was[2])));
}

const _point = new Float64Array(3);

/** `p` pushed out of the skin to `margin` (where it was, if the push cannot get out). */
function pushedOut(grid: DistanceGrid, p: Vec3, margin: number): Vec3 {
  _point[0] = p[0];
  _point[1] = p[1];
  _point[2] = p[2];
  return pushOutOfHead(grid, _point, 0, margin) ? [_point[0]!, _point[1]!, _point[2]!] : p;
}

/** The point `length` m from `from` straight away from the skin (along the distance gradient there). */
function straightOut(grid: DistanceGrid, from: Vec3, length: number): Vec3 {
  const e = grid.cell * 0.5;
  const [x, y, z] = from;
  const g: Vec3 = [
    distanceAt(grid, x + e, y, z) - distanceAt(grid, x - e, y, z),
    distanceAt(grid, x, y + e, z) - distanceAt(grid, x, y - e, z),
    distanceAt(grid, x, y, z + e) - distanceAt(grid, x, y, z - e),
  ];
  const s = length / (Math.hypot(g[0], g[1], g[2]) || 1);
  return [x + s * g[0], y + s * g[1], z + s * g[2]];
}

/**
 * Points (never the root) moved out of the skin (see `clearance`), where
 * `before[i]` is where point i was; points equal to it are left. Without
 * `before` (points resampled along the strand's own spline) only points
 * inside the head are moved.
 */
export function keepOutOfHead(head: HeadMesh, points: readonly Vec3[], before: readonly Vec3[] | null): Vec3[] {
  const grid = head.distance;
  return points.map((p, i) => {
    const was = before?.[i] ?? p;
    if (i === 0 || (before && was[0] === p[0] && was[1] === p[1] && was[2] === p[2])) return p;
    const margin = clearance(grid, was);
    return distanceAt(grid, p[0], p[1], p[2]) >= margin ? p : pushedOut(grid, p, margin);
  });
}

/**
 * How a relay aims each span: 'follow' from the point just placed toward
 * where the brush moved the next (follow-the-leader: what the brush drags
 * drags the rest behind it, as a held hair does); 'directions' along the
 * brushed strand's own span (its bends kept exactly).
 */
export type Relay = 'follow' | 'directions';

/**
 * `moved` laid out again from the root, span i `spans[i]` long, each point
 * out of the skin: pushed out, then put back a span from its predecessor,
 * a few times, so the strand slides over the head instead of through it
 * (follow-the-leader with collisions, as in Müller et al. 2012, "Fast
 * simulation of inextensible hair and fur"). `old` is where the points
 * were (their clearance, and each span's way where the brush left none).
 */
function relayOutside(grid: DistanceGrid, moved: readonly Vec3[], old: readonly Vec3[], spans: readonly number[], relay: Relay): Vec3[] {
  const out: Vec3[] = [old[0]!];
  for (let i = 1; i < moved.length; i++) {
    const prev = out[i - 1]!;
    const from = relay === 'follow' ? prev : moved[i - 1]!;
    let d: Vec3 = [moved[i]![0] - from[0], moved[i]![1] - from[1], moved[i]![2] - from[2]];
    if (!(Math.hypot(d[0], d[1], d[2]) > 1e-12)) d = [old[i]![0] - old[i - 1]![0], old[i]![1] - old[i - 1]![1], old[i]![2] - old[i - 1]![2]];
    const reach = (q: Vec3): Vec3 => {
      const l = Math.hypot(q[0] - prev[0], q[1] - prev[1], q[2] - prev[2]) || 1;
      const s = spans[i]! / l;
      return [prev[0] + s * (q[0] - prev[0]), prev[1] + s * (q[1] - prev[1]), prev[2] + s * (q[2] - prev[2])];
    };
    let p = reach([prev[0] + d[0], prev[1] + d[1], prev[2] + d[2]]);
    const margin = clearance(grid, old[i]!);
    for (let k = 0; k < COLLIDE_STEPS && distanceAt(grid, p[0], p[1], p[2]) < margin; k++) p = reach(pushedOut(grid, p, margin));
    // Still short of the margin after the last reach: out of the skin matters more than the span's last micrometres.
    if (distanceAt(grid, p[0], p[1], p[2]) < margin) p = pushedOut(grid, p, margin);
    // No way out found (a crease, an eye socket, where the gradient circles): the span stands straight out of the skin instead.
    if (distanceAt(grid, p[0], p[1], p[2]) < 0) p = straightOut(grid, prev, spans[i]!);
    out.push(p);
  }
  return out;
}

/**
 * The brushed strand `moved` made valid again: relayed from the root with
 * span lengths `spans` (see Relay) and out of the skin; then, if `length`
 * is given, the spans all rescaled alike until its spline is that long
 * again (the spline and its control polygon differ in length by how the
 * strand bends, which the brush changed). Where the skin catches the
 * relay (a strand combed forward over the ear) its length can jump from
 * one scale to the next, so the best of the tries is kept and what it
 * still misses is taken up at the tip.
 */
export function settleStrand(head: HeadMesh, moved: readonly Vec3[], old: readonly Vec3[], spans: readonly number[], relay: Relay, length: number | null): Vec3[] {
  let points = relayOutside(head.distance, moved, old, spans, relay);
  if (length === null) return points;
  let lengths = spans;
  let best = points;
  let bestError = Infinity;
  for (let round = 0; round <= LENGTH_ROUNDS; round++) {
    const got = keyStrandLength(points);
    const error = Math.abs(got - length);
    if (error < bestError) {
      best = points;
      bestError = error;
    }
    if (!(got > 0) || error <= LENGTH_TOLERANCE * length || round === LENGTH_ROUNDS) break;
    lengths = lengths.map((l) => (l * length) / got);
    points = relayOutside(head.distance, moved, old, lengths, relay);
  }
  return bestError <= LENGTH_TOLERANCE * length ? best : fitTip(head.distance, best, old, length);
}

/**
 * The strand's last span lengthened or shortened along itself until the
 * spline is `length` long (it grows about one for one with that span), as
 * far as the span can give, its tip kept out of the skin.
 */
function fitTip(grid: DistanceGrid, points: readonly Vec3[], old: readonly Vec3[], length: number): Vec3[] {
  const n = points.length;
  const margin = clearance(grid, old[n - 1]!);
  const a = points[n - 2]!;
  const b = points[n - 1]!;
  const d: Vec3 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
  const span = Math.hypot(d[0], d[1], d[2]);
  if (!(span > 0)) return points.slice();
  let best = points.slice();
  let got = keyStrandLength(best);
  let l = span;
  for (let k = 0; k < LENGTH_ROUNDS && Math.abs(got - length) > LENGTH_TOLERANCE * length; k++) {
    l = Math.max(SPACING_MARGIN * LIMITS.minControlPointSpacing, l + length - got);
    let tip: Vec3 = [a[0] + (l / span) * d[0], a[1] + (l / span) * d[1], a[2] + (l / span) * d[2]];
    // A span reaching into the skin slides over it instead.
    if (distanceAt(grid, tip[0], tip[1], tip[2]) < margin) tip = pushedOut(grid, tip, margin);
    if (distanceAt(grid, tip[0], tip[1], tip[2]) < 0) break;
    const next = [...best.slice(0, -1), tip];
    const nextGot = keyStrandLength(next);
    if (!(Math.abs(nextGot - length) < Math.abs(got - length))) break;
    best = next;
    got = nextGot;
  }
  return best;
}

/** The strand scaled about its root by k: the same shape, its spline exactly k times as long (centripetal knots scale with it). */
export function scaleAboutRoot(points: readonly Vec3[], k: number): Vec3[] {
  const r = points[0]!;
  return points.map((p, i) => (i === 0 ? r : [r[0] + k * (p[0] - r[0]), r[1] + k * (p[1] - r[1]), r[2] + k * (p[2] - r[2])]));
}

/** Control points a strand `length` m long keeps: `count`, fewer where they would crowd under the least spacing. */
export function controlPointsFor(count: number, length: number): number {
  return Math.max(LIMITS.minControlPoints, Math.min(count, Math.floor(length / (SPACING_MARGIN * LIMITS.minControlPointSpacing)) + 1));
}

/** Point at arc length `at` (m) along the sampled spline, between its two nearest samples. */
function pointAtLength(samples: StrandSamples, at: number): Vec3 {
  const step = samples.length / (samples.count - 1);
  const f = Math.min(samples.count - 1, Math.max(0, step > 0 ? at / step : 0));
  const j = Math.min(samples.count - 2, Math.floor(f));
  const u = f - j;
  const p = samples.positions;
  const o = j * 3;
  return [p[o]! + u * (p[o + 3]! - p[o]!), p[o + 1]! + u * (p[o + 4]! - p[o + 1]!), p[o + 2]! + u * (p[o + 5]! - p[o + 2]!)];
}

/**
 * The first `length` m of a strand's spline as `count` control points at
 * even arc length along it: the strand trimmed, on its own curve.
 */
export function trimKeyStrand(root: Vec3, samples: StrandSamples, length: number, count: number): Vec3[] {
  const out: Vec3[] = [root];
  for (let k = 1; k < count; k++) out.push(pointAtLength(samples, (length * k) / (count - 1)));
  return out;
}
