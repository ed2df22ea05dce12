import { centripetalCatmullRom, type CatmullRomCurve } from '../../../geometry/spline/catmullRom';
import { sampleByArcLength } from '../../../geometry/spline/sampleByArcLength';
import { deepFreeze } from '../../deepFreeze';
import type { HairStyle, Vec3, Wisp } from '../../HairStyle';
import { LIMITS } from '../../limits';
import type { BrushDab, RootFalloff } from './BrushDab';
import { rootsMayReach, splineMayReach, wispSpread } from './brushReach';

/**
 * What every key-strand brush shares: which wisps' key strands lie under
 * a dab and how much, how an effect fades from root to tip, and how the
 * strands it reshapes go back into the style. settleKeyStrand.ts keeps
 * each reshaped strand's length and keeps it out of the skin.
 */

/** m: about how far apart a key strand's spline is sampled to find it under a brush (and to cut it). */
export const SAMPLE_SPACING = 0.001;
/** Samples per key strand at most: a 1 m strand is still sampled every millimetre. */
const MAX_SAMPLES = 1024;
/** Weights at or below this leave a wisp alone: its change would not show, and it would cost the wisp a regrow. */
const MIN_WEIGHT = 1e-3;
/** m: behind `center` the brush reaches `radius` + this unless the dab says (see BrushDab.depth). */
export const DEPTH_MARGIN = 0.01;

/** A key strand's spline sampled at even arc length, with the knots that place its control points on it. */
export interface StrandSamples {
  /** xyz per sample, m. */
  readonly positions: Float64Array;
  /** Curve parameter per sample. */
  readonly params: Float64Array;
  /** Parameter of each control point (knots of the real points). */
  readonly knots: Float64Array;
  readonly count: number;
  /** Spline length, m. */
  readonly length: number;
}

export interface StrandUnderBrush {
  /** Index of the wisp in style.wisps. */
  readonly index: number;
  readonly wisp: Wisp;
  /** 0 < weight ≤ 1: the radial falloff at the strand's nearest sample to the brush line (or nearest root, see strandsUnderBrush). */
  readonly weight: number;
  readonly samples: StrandSamples;
  /** The sample that weight is from (0 where the wisp is under the brush by its roots alone). */
  readonly nearest: number;
}

/** The brush's cylinder as plain numbers: the hot loop reads them for every sample. */
export interface BrushCylinder {
  readonly cx: number;
  readonly cy: number;
  readonly cz: number;
  readonly ax: number;
  readonly ay: number;
  readonly az: number;
  readonly radius: number;
  readonly depth: number;
}

/** The dab's cylinder, its axis made unit and its depth defaulted. */
export function brushCylinder(dab: BrushDab): BrushCylinder {
  const [ax, ay, az] = dab.axis;
  const l = Math.hypot(ax, ay, az) || 1; // a tool's axis is unit already; a rounded one must not bend the cylinder
  return { cx: dab.center[0], cy: dab.center[1], cz: dab.center[2], ax: ax / l, ay: ay / l, az: az / l, radius: dab.radius, depth: dab.depth ?? dab.radius + DEPTH_MARGIN };
}

/** 0..1: `(1 − (d/r)²)²` for a point d from the brush line, 0 outside the radius or more than `depth` behind the centre. */
export function radialWeight(c: BrushCylinder, x: number, y: number, z: number): number {
  const dx = x - c.cx;
  const dy = y - c.cy;
  const dz = z - c.cz;
  const along = dx * c.ax + dy * c.ay + dz * c.az;
  if (along > c.depth) return 0;
  const d2 = dx * dx + dy * dy + dz * dz - along * along;
  const r2 = c.radius * c.radius;
  if (!(d2 < r2)) return 0;
  const q = 1 - d2 / r2;
  return q * q;
}

/** How much of a brush's effect reaches arc fraction `s` of a strand (0 root … 1 tip). */
export function rootFalloff(curve: RootFalloff, s: number): number {
  const t = Math.min(1, Math.max(0, s));
  if (curve === 'none') return 1;
  if (curve === 'linear') return t;
  return t * t * (3 - 2 * t);
}

/**
 * Per key strand (immutable, so kept by identity), its spline and its
 * samples: a dab tests every wisp near the brush, twice in symmetry mode,
 * and most of them are the same strands dab after dab.
 */
const curves = new WeakMap<readonly Vec3[], CatmullRomCurve>();
const sampled = new WeakMap<readonly Vec3[], StrandSamples>();

function curveOf(points: readonly Vec3[]): CatmullRomCurve {
  let curve = curves.get(points);
  if (!curve) curves.set(points, (curve = centripetalCatmullRom(points.flat())));
  return curve;
}

/** The spline through `points` sampled about every SAMPLE_SPACING (the same object for the same points: read it, never write it). */
export function sampleStrand(points: readonly Vec3[]): StrandSamples {
  let samples = sampled.get(points);
  if (!samples) {
    const curve = curveOf(points);
    // The count is set from the control polygon, which the spline's length is close to.
    const count = Math.min(MAX_SAMPLES, Math.max(2, Math.ceil(polygonLength(points) / SAMPLE_SPACING) + 1));
    const { positions, params, length } = sampleByArcLength(curve, count);
    samples = { positions, params, knots: curve.knots.subarray(1, points.length + 1), count, length };
    sampled.set(points, samples);
  }
  return samples;
}

/**
 * Samples the key strands `strands` ahead of the dab that will test them
 * (kept as sampleStrand keeps them): a stroke's next dab nearly always
 * lands on the strands its last one reshaped, which are new arrays, and a
 * tool that samples them while the page is idle spares that dab the work.
 */
export function sampleAhead(strands: Iterable<readonly Vec3[]>): void {
  for (const points of strands) sampleStrand(points);
}

/**
 * 0..1: the radial weight of a point of a wisp's key strand whose members
 * spread `spread` m around it: the brush reaches the wisp's hair as soon as
 * its ring reaches that tube, and weighs it fully once the ring's centre is
 * within it.
 */
export function tubeWeight(c: BrushCylinder, spread: number, x: number, y: number, z: number): number {
  const dx = x - c.cx;
  const dy = y - c.cy;
  const dz = z - c.cz;
  const along = dx * c.ax + dy * c.ay + dz * c.az;
  if (along > c.depth + spread) return 0;
  const d = Math.max(0, Math.sqrt(Math.max(0, dx * dx + dy * dy + dz * dz - along * along)) - spread);
  if (!(d < c.radius)) return 0;
  const q = 1 - (d * d) / (c.radius * c.radius);
  return q * q;
}

/**
 * The wisps under the dab, in style order, each with the radial weight of
 * its sample nearest the brush line. A wisp is under the brush where its
 * hair is: around its key strand as far as its members spread (the hair a
 * person sees under the ring is rarely the one key strand itself: a head of
 * 4 cm² wisps has its key strands 2 cm apart), or where the scalp it grows
 * from is.
 */
export function strandsUnderBrush(style: HairStyle, dab: BrushDab): StrandUnderBrush[] {
  const c = brushCylinder(dab);
  if (!(c.radius > 0)) return [];
  const out: StrandUnderBrush[] = [];
  const centroids = dab.head.topology.centroids;
  style.wisps.forEach((wisp, index) => {
    const spread = wispSpread(wisp.triangles, centroids);
    // The brush widened by the spread: a ball that reaches radius + spread of the line, and depth + spread behind it.
    const curve = mayReach(c, wisp.keyStrand, spread) ? curveOf(wisp.keyStrand) : null;
    const byStrand = curve !== null && splineMayReach(c, curve, spread);
    let rootWeight = 0;
    if (rootsMayReach(c, wisp.triangles, centroids)) {
      for (const t of wisp.triangles) rootWeight = Math.max(rootWeight, radialWeight(c, centroids[t * 3]!, centroids[t * 3 + 1]!, centroids[t * 3 + 2]!));
    }
    if (!byStrand && rootWeight === 0) return;
    const samples = sampleStrand(wisp.keyStrand);
    let weight = 0;
    let nearest = 0;
    const p = samples.positions;
    if (byStrand) {
      for (let k = 0; k < samples.count; k++) {
        const w = tubeWeight(c, spread, p[k * 3]!, p[k * 3 + 1]!, p[k * 3 + 2]!);
        if (w > weight) [weight, nearest] = [w, k];
      }
    }
    if (rootWeight > weight) [weight, nearest] = [rootWeight, 0];
    if (weight > MIN_WEIGHT) out.push({ index, wisp, weight, samples, nearest });
  });
  return out;
}

/**
 * The cheapest test, before the curve is even built: a spline span stays
 * within its chord's length of its ends, so a strand none of whose control
 * points comes within radius + `widen` + its longest span of the line cannot
 * be under the brush. What passes is tested again, tighter, by splineMayReach.
 */
function mayReach(c: BrushCylinder, points: readonly Vec3[], widen: number): boolean {
  const reach = (c.radius + widen + longestSpan(points)) ** 2;
  return points.some(([x, y, z]) => {
    const dx = x - c.cx;
    const dy = y - c.cy;
    const dz = z - c.cz;
    const along = dx * c.ax + dy * c.ay + dz * c.az;
    return dx * dx + dy * dy + dz * dz - along * along < reach;
  });
}

/** Per key strand, its longest control-polygon span, m (kept by identity, as its spline is). */
const spans = new WeakMap<readonly Vec3[], number>();

function longestSpan(points: readonly Vec3[]): number {
  let span = spans.get(points);
  if (span === undefined) {
    span = 0;
    for (let i = 1; i < points.length; i++) span = Math.max(span, distance(points[i - 1]!, points[i]!));
    spans.set(points, span);
  }
  return span;
}

/** Arc fraction (0 root … 1 tip) of each control point along the sampled spline. */
export function arcFractions(samples: StrandSamples): number[] {
  const { params, knots, count } = samples;
  const out: number[] = [0];
  let j = 0;
  for (let i = 1; i < knots.length - 1; i++) {
    const t = knots[i]!;
    while (j < count - 2 && params[j + 1]! < t) j++;
    const span = params[j + 1]! - params[j]!;
    const u = span > 0 ? Math.min(1, Math.max(0, (t - params[j]!) / span)) : 0;
    out.push((j + u) / (count - 1));
  }
  out.push(1);
  return out;
}

export function distance(a: Vec3, b: Vec3): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

export function polygonLength(points: readonly Vec3[]): number {
  let total = 0;
  for (let i = 1; i < points.length; i++) total += distance(points[i - 1]!, points[i]!);
  return total;
}

/** Length of each control-polygon span: lengths[i] runs from point i − 1 to point i (lengths[0] = 0). */
export function segmentLengths(points: readonly Vec3[]): number[] {
  return points.map((p, i) => (i === 0 ? 0 : distance(points[i - 1]!, p)));
}

/**
 * The style with each touched wisp's key strand replaced by what `edit`
 * makes of it (null: left as it is). A result that is no change, or that
 * would break the document's rules (spacing, coordinates), keeps the old
 * strand: a brush runs on every pointer move and must not throw mid-stroke
 * over one strand it cannot move. The same style when nothing changed.
 */
export function editKeyStrands(style: HairStyle, touched: readonly StrandUnderBrush[], edit: (strand: StrandUnderBrush) => readonly Vec3[] | null): HairStyle {
  let wisps: Wisp[] | null = null;
  for (const strand of touched) {
    const old = strand.wisp.keyStrand;
    const next = edit(strand);
    if (!next || next.length < LIMITS.minControlPoints || !isLegal(next) || sameStrand(old, next)) continue;
    wisps ??= style.wisps.slice();
    // The root is the anchor's, exactly: never a rebuilt copy of it.
    wisps[strand.index] = { ...strand.wisp, keyStrand: [old[0]!, ...next.slice(1)] };
  }
  return wisps ? deepFreeze({ ...style, wisps }) : style;
}

function isLegal(points: readonly Vec3[]): boolean {
  const m = LIMITS.maxCoordinate;
  for (let i = 0; i < points.length; i++) {
    const p = points[i]!;
    if (!p.every((v) => Number.isFinite(v) && Math.abs(v) <= m)) return false;
    if (i > 0 && !(distance(points[i - 1]!, p) >= LIMITS.minControlPointSpacing)) return false;
  }
  return true;
}

/**
 * m: a point moved less than this has not moved. Relaying a strand from its
 * span directions and lengths gives back an untouched one only to the last
 * bit or so, and a faint dab must not count as an edit (a new wisp object
 * is a regrow).
 */
const UNMOVED = 1e-12;

function sameStrand(a: readonly Vec3[], b: readonly Vec3[]): boolean {
  return a.length === b.length && a.every((p, i) => Math.abs(p[0] - b[i]![0]) <= UNMOVED && Math.abs(p[1] - b[i]![1]) <= UNMOVED && Math.abs(p[2] - b[i]![2]) <= UNMOVED);
}
