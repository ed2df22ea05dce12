/**
 * Evenly spaced samples along a key strand. Hair is simulated and rendered
 * as chains of equal-length segments, but a Catmull-Rom's parameter runs
 * at uneven speed (fast across long spans, slow beside clustered points),
 * so samples are placed by arc length instead.
 *
 * The segments are rewritten as power-form cubics, measured into an
 * arc-length table (arcLengthTable.ts), and the table is walked once:
 * the targets ascend, so one forward pass replaces a binary search per
 * sample. This runs on every wisp edit; its scratch is module-level and
 * only grows, and the outputs share one allocation.
 */

import { curveEnd, type CatmullRomCurve } from './catmullRom';
import { buildArcLengthTable, parameterAtLength } from './arcLengthTable';
import { writeCubicDerivative, writeCubicPoint, writeSegmentCubics } from './segmentCubics';

/** Its three arrays are views of one ArrayBuffer: transfer `positions.buffer` once to move them all. */
export interface ArcLengthSamples {
  /** xyz per sample, metres; the first and last are the first and last control points. */
  readonly positions: Float64Array;
  /** Unit tangent (direction of increasing parameter) per sample. */
  readonly tangents: Float64Array;
  /** Curve parameter of each sample, 0 … curveEnd. */
  readonly params: Float64Array;
  /** Arc length of the whole curve, metres. */
  readonly length: number;
}

let cubicScratch = new Float64Array(12 * 16);

/** The curve's arc length, metres: sampleByArcLength's `length`, without placing samples (the comb's length fit measures a spline several times a strand). */
export function splineLength(curve: CatmullRomCurve): number {
  const segments = curve.count - 1;
  if (cubicScratch.length < segments * 12) cubicScratch = new Float64Array(segments * 12);
  writeSegmentCubics(curve, cubicScratch);
  return buildArcLengthTable(cubicScratch, segments).total;
}

/** `count` ≥ 2 samples at even arc length (metres) from the first control point to the last. */
export function sampleByArcLength(curve: CatmullRomCurve, count: number): ArcLengthSamples {
  if (!Number.isInteger(count) || count < 2) throw new RangeError(`need an integer count ≥ 2, got ${count}`);
  const segments = curve.count - 1;
  if (cubicScratch.length < segments * 12) cubicScratch = new Float64Array(segments * 12);
  const cubics = cubicScratch;
  writeSegmentCubics(curve, cubics);
  const table = buildArcLengthTable(cubics, segments);
  const total = table.total;

  // One backing store for all three: typed arrays this size live off the V8
  // heap, and three separate allocations took about a fifth of the call.
  const bytes = Float64Array.BYTES_PER_ELEMENT;
  const buffer = new ArrayBuffer(count * 7 * bytes);
  const positions = new Float64Array(buffer, 0, count * 3);
  const tangents = new Float64Array(buffer, count * 3 * bytes, count * 3);
  const params = new Float64Array(buffer, count * 6 * bytes, count);

  const last = count - 1;
  const { points, knots } = curve;
  // The ends are the control points themselves, not ulps away from them.
  positions.set(points.subarray(3, 6), 0);
  positions.set(points.subarray(curve.count * 3, curve.count * 3 + 3), last * 3);
  params[last] = curveEnd(curve);
  writeCubicDerivative(cubics, 0, 0, tangents, 0);
  writeCubicDerivative(cubics, (segments - 1) * 12, 1, tangents, last * 3);

  const lengths = table.length;
  const end = table.entries - 2; // the last interval starts here
  let j = 0;
  for (let k = 1; k < last; k++) {
    const target = (total * k) / last;
    // Never stops on a segment's last entry: the next segment's first repeats its length.
    while (j < end && lengths[j + 1]! < target) j++;
    const s = table.segment[j + 1]!;
    const u = parameterAtLength(table, cubics, j, target);
    const t0 = knots[s + 1]!;
    params[k] = t0 + u * (knots[s + 2]! - t0);
    writeCubicPoint(cubics, s * 12, u, positions, k * 3);
    writeCubicDerivative(cubics, s * 12, u, tangents, k * 3);
  }

  for (let o = 0; o < count * 3; o += 3) {
    const l = Math.sqrt(tangents[o]! * tangents[o]! + tangents[o + 1]! * tangents[o + 1]! + tangents[o + 2]! * tangents[o + 2]!);
    if (l > 0) {
      tangents[o] = tangents[o]! / l;
      tangents[o + 1] = tangents[o + 1]! / l;
      tangents[o + 2] = tangents[o + 2]! / l;
    } else {
      writeFallbackTangent(tangents, positions, o / 3, count);
    }
  }
  return { positions, tangents, params, length: total };
}

/**
 * Where the curve stops (all control points at one spot), the direction to
 * the neighbouring sample, else the previous tangent, else straight down
 * (−y, the way hair falls), so frames built on it stay defined.
 */
function writeFallbackTangent(tangents: Float64Array, positions: Float64Array, k: number, count: number): void {
  const o = k * 3;
  const n = k + 1 < count ? o + 3 : o - 3;
  const sign = k + 1 < count ? 1 : -1;
  const dx = (positions[n]! - positions[o]!) * sign;
  const dy = (positions[n + 1]! - positions[o + 1]!) * sign;
  const dz = (positions[n + 2]! - positions[o + 2]!) * sign;
  const d = Math.sqrt(dx * dx + dy * dy + dz * dz);
  if (d > 0) {
    tangents[o] = dx / d;
    tangents[o + 1] = dy / d;
    tangents[o + 2] = dz / d;
  } else if (k > 0) {
    tangents.copyWithin(o, o - 3, o);
  } else {
    tangents[o] = 0;
    tangents[o + 1] = -1;
    tangents[o + 2] = 0;
  }
}
