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
   * Per fine sample, the key strand's spline as weights over 4 control
   * points: applied to per-control-point offsets, they give the member's
   * offset curve through the same knots.
   */
  readonly weightIndex: Int32Array;
  readonly weights: Float64Array;
  /** Offset growth at each control point: 0 at the root, 1 at the first control point, 1 + offsetGrowth at the tip. */
  readonly controlGrowth: Float64Array;
  /** The rotation-minimising frame at each control point: tangent, normal, binormal (xyz each, 9 per point). */
  readonly controlFrames: Float64Array;
  /**
   * Per fine sample, the spline through the control points' frames scaled
   * by their growth (tangent, normal, binormal: 9 numbers): the paper's
   * member offset there is ℓ·(d_T·T̃ + d_N·Ñ + d_B·B̃), no per-member spline.
   */
  readonly grownFrames: Float64Array;
  /** The rotation-minimising frame at each fine sample: tangent, normal, binormal (9 numbers): where modifiers displace members. */
  readonly frames: Float64Array;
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
  const { normals } = rotationMinimizingFrames(sampled.positions, sampled.tangents, fine, rootNormal ?? undefined);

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

  const weightIndex = new Int32Array(fine * 4);
  const weights = new Float64Array(fine * 4);
  const clearance = new Float64Array(fine);
  const spanClearance = new Float64Array(fine - 1);
  const idx = new Int32Array(4);
  const w = new Float64Array(4);
  const p = sampled.positions;
  for (let i = 0; i < fine; i++) {
    curveWeights(curve, params[i]!, idx, w);
    weightIndex.set(idx, i * 4);
    weights.set(w, i * 4);
    clearance[i] = grid ? distanceAt(grid, p[i * 3]!, p[i * 3 + 1]!, p[i * 3 + 2]!) : Infinity;
  }
  // The distance changes by at most the distance moved (times the field's
  // slope, about 1 near the skin): a little below the lower end is safe.
  const span = sampled.length / (fine - 1);
  for (let i = 0; i < fine - 1; i++) spanClearance[i] = Math.min(clearance[i]!, clearance[i + 1]!) - 0.75 * span;

  const controlGrowth = new Float64Array(n);
  const controlFrames = new Float64Array(n * 9);
  for (let k = 0; k < n; k++) {
    controlGrowth[k] = offsetGrowthAt(controlFraction[k]!, s1, offsetGrowth);
    frameAt(controlFraction[k]! * (fine - 1), sampled.tangents, normals, controlFrames, k * 9);
  }

  const grownFrames = new Float64Array(fine * 9);
  for (let i = 0; i < fine; i++) {
    for (let q = 0; q < 4; q++) {
      const k = weightIndex[i * 4 + q]!;
      const weight = weights[i * 4 + q]! * controlGrowth[k]!;
      for (let c = 0; c < 9; c++) grownFrames[i * 9 + c] += weight * controlFrames[k * 9 + c]!;
    }
  }

  const frames = new Float64Array(fine * 9);
  const tangents = sampled.tangents;
  for (let i = 0; i < fine; i++) {
    const tx = tangents[i * 3]!;
    const ty = tangents[i * 3 + 1]!;
    const tz = tangents[i * 3 + 2]!;
    const nx = normals[i * 3]!;
    const ny = normals[i * 3 + 1]!;
    const nz = normals[i * 3 + 2]!;
    frames.set([tx, ty, tz, nx, ny, nz, ty * nz - tz * ny, tz * nx - tx * nz, tx * ny - ty * nx], i * 9);
  }

  return {
    fine,
    frames,
    positions: sampled.positions,
    weightIndex,
    weights,
    controlGrowth,
    controlFrames,
    grownFrames,
    spanClearance,
    length: sampled.length,
    controlPointCount: n,
  };
}

/**
 * The frame at fractional fine index f: tangent and normal interpolated
 * between the neighbouring samples, then made orthonormal again (the
 * binormal is their cross product). Written as 9 numbers at `offset`.
 */
function frameAt(f: number, tangents: Float64Array, normals: Float64Array, out: Float64Array, offset: number): void {
  const last = tangents.length / 3 - 1;
  const i = Math.min(last - 1, Math.max(0, Math.floor(f)));
  const a = Math.min(1, Math.max(0, f - i));
  const t = [0, 1, 2].map((c) => tangents[i * 3 + c]! + a * (tangents[i * 3 + 3 + c]! - tangents[i * 3 + c]!));
  const tl = Math.hypot(t[0]!, t[1]!, t[2]!) || 1;
  const tx = t[0]! / tl;
  const ty = t[1]! / tl;
  const tz = t[2]! / tl;
  let nx = normals[i * 3]! + a * (normals[i * 3 + 3]! - normals[i * 3]!);
  let ny = normals[i * 3 + 1]! + a * (normals[i * 3 + 4]! - normals[i * 3 + 1]!);
  let nz = normals[i * 3 + 2]! + a * (normals[i * 3 + 5]! - normals[i * 3 + 2]!);
  const along = nx * tx + ny * ty + nz * tz;
  nx -= along * tx;
  ny -= along * ty;
  nz -= along * tz;
  const nl = Math.hypot(nx, ny, nz) || 1;
  nx /= nl;
  ny /= nl;
  nz /= nl;
  out[offset] = tx;
  out[offset + 1] = ty;
  out[offset + 2] = tz;
  out[offset + 3] = nx;
  out[offset + 4] = ny;
  out[offset + 5] = nz;
  out[offset + 6] = ty * nz - tz * ny;
  out[offset + 7] = tz * nx - tx * nz;
  out[offset + 8] = tx * ny - ty * nx;
}
