import { distanceAt, type DistanceGrid } from '../head/DistanceGrid';
import { centripetalCatmullRom, curveWeights } from '../spline/catmullRom';
import { rotationMinimizingFrames } from '../spline/rotationMinimizingFrames';
import { sampleByArcLength } from '../spline/sampleByArcLength';

/** Fine samples per output segment: members of shorter length are read between them. */
export const FINE_PER_SEGMENT = 4;

/**
 * A key strand prepared for its members: the spline sampled at even arc
 * length, finer than the output so that shortened members (length
 * variation) can be read off it, with everything a member needs per sample.
 * Built once per key strand edit; members then cost a few dozen flops a point.
 */
export interface KeyStrandSampling {
  /** Number of fine samples: FINE_PER_SEGMENT · (pointsPerStrand − 1) + 1. */
  readonly fine: number;
  /** xyz per fine sample, metres, evenly spaced along the key strand. */
  readonly positions: Float64Array;
  /**
   * The rotation-minimising frame per fine sample, pre-scaled by the offset
   * growth there: a member's offset at sample i is ℓ·(d_T·Tg + d_N·Ng + d_B·Bg).
   */
  readonly tangentGrowth: Float64Array;
  readonly normalGrowth: Float64Array;
  readonly binormalGrowth: Float64Array;
  /** Offset growth g per fine sample: 0 at the root, 1 at the first control point, 1 + offsetGrowth at the tip. */
  readonly growth: Float64Array;
  /** Per fine sample, the spline as weights over 4 control points (for per-control-point offsets). */
  readonly weightIndex: Int32Array;
  readonly weights: Float64Array;
  /** Offset growth at each control point. */
  readonly controlGrowth: Float64Array;
  /**
   * Per span between fine samples i and i + 1, a lower bound on the signed
   * distance (metres) from any point of the span to the head; +∞ without a head.
   */
  readonly spanClearance: Float64Array;
  /** Arc length of the key strand, metres. */
  readonly length: number;
  readonly controlPointCount: number;
}

/**
 * Offset growth at arc fraction s (0 root … 1 tip): rises linearly from 0 at
 * the root to 1 at the first control point s1 (the paper's "initial offset"),
 * then linearly to 1 + growth at the tip. Zero at the root keeps roots on the scalp.
 */
export function offsetGrowthAt(s: number, s1: number, growth: number): number {
  if (s1 >= 1) return s;
  if (s <= s1) return s / s1;
  return 1 + (growth * (s - s1)) / (1 - s1);
}

/**
 * Prepares a key strand (control points, metres) for generating members
 * with `pointsPerStrand` points each.
 *
 * @param rootNormal scalp normal at the root: fixes the frame's rotation about the strand
 */
export function sampleKeyStrand(
  controlPoints: readonly (readonly [number, number, number])[],
  pointsPerStrand: number,
  offsetGrowth: number,
  rootNormal: readonly [number, number, number] | null,
  grid: DistanceGrid | null,
): KeyStrandSampling {
  const n = controlPoints.length;
  const flat = new Float64Array(n * 3);
  controlPoints.forEach((p, i) => flat.set(p, i * 3));
  const curve = centripetalCatmullRom(flat);
  const fine = FINE_PER_SEGMENT * (pointsPerStrand - 1) + 1;
  const sampled = sampleByArcLength(curve, fine);
  const { normals, binormals } = rotationMinimizingFrames(sampled.positions, sampled.tangents, fine, rootNormal ?? undefined);

  // Arc fraction of each control point: where the sample parameters pass its knot.
  const controlFraction = new Float64Array(n);
  const params = sampled.params;
  for (let k = 1; k < n; k++) {
    const knot = curve.knots[k + 1]!; // knots[0] belongs to the phantom start point
    let i = 1;
    while (i < fine - 1 && params[i]! < knot) i++;
    const t0 = params[i - 1]!;
    const t1 = params[i]!;
    const a = t1 > t0 ? Math.min(1, Math.max(0, (knot - t0) / (t1 - t0))) : 1;
    controlFraction[k] = (i - 1 + a) / (fine - 1);
  }
  controlFraction[n - 1] = 1;
  const s1 = n > 1 ? controlFraction[1]! : 1;

  const growth = new Float64Array(fine);
  const tangentGrowth = new Float64Array(fine * 3);
  const normalGrowth = new Float64Array(fine * 3);
  const binormalGrowth = new Float64Array(fine * 3);
  const weightIndex = new Int32Array(fine * 4);
  const weights = new Float64Array(fine * 4);
  const clearance = new Float64Array(fine);
  const spanClearance = new Float64Array(fine - 1);
  const idx = new Int32Array(4);
  const w = new Float64Array(4);
  for (let i = 0; i < fine; i++) {
    const g = offsetGrowthAt(i / (fine - 1), s1, offsetGrowth);
    growth[i] = g;
    for (let c = 0; c < 3; c++) {
      tangentGrowth[i * 3 + c] = g * sampled.tangents[i * 3 + c]!;
      normalGrowth[i * 3 + c] = g * normals[i * 3 + c]!;
      binormalGrowth[i * 3 + c] = g * binormals[i * 3 + c]!;
    }
    curveWeights(curve, params[i]!, idx, w);
    weightIndex.set(idx, i * 4);
    weights.set(w, i * 4);
    const p = sampled.positions;
    clearance[i] = grid ? distanceAt(grid, p[i * 3]!, p[i * 3 + 1]!, p[i * 3 + 2]!) : Infinity;
  }
  // The distance changes by at most the distance moved (times the field's
  // slope, about 1 near the skin): half a span below the lower end is safe.
  const span = sampled.length / (fine - 1);
  for (let i = 0; i < fine - 1; i++) spanClearance[i] = Math.min(clearance[i]!, clearance[i + 1]!) - 0.75 * span;
  const controlGrowth = new Float64Array(n);
  for (let k = 0; k < n; k++) controlGrowth[k] = offsetGrowthAt(controlFraction[k]!, s1, offsetGrowth);

  return {
    fine,
    positions: sampled.positions,
    tangentGrowth,
    normalGrowth,
    binormalGrowth,
    growth,
    weightIndex,
    weights,
    controlGrowth,
    spanClearance,
    length: sampled.length,
    controlPointCount: n,
  };
}
