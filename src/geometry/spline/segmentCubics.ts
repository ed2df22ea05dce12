/**
 * A Catmull-Rom segment is a cubic polynomial, so for work that evaluates
 * it hundreds of times (arc length) it is rewritten once in power form,
 * a + b·u + c·u² + d·u³ with u = (t − tₛ)/(tₛ₊₁ − tₛ) ∈ [0, 1], after which
 * a point or a speed costs a handful of multiplies instead of a pyramid.
 *
 * Layout: 12 numbers per segment, a then b then c then d, each xyz.
 */

import { segmentDerivative, type CatmullRomCurve } from './catmullRom';

const _ends = new Float64Array(6);

/** Power-form coefficients of every segment of `curve` (metres per uᵏ), 12 per segment into `out`. */
export function writeSegmentCubics(curve: CatmullRomCurve, out: Float64Array): void {
  const { points, knots } = curve;
  for (let s = 0; s < curve.count - 1; s++) {
    const t1 = knots[s + 1]!;
    const t2 = knots[s + 2]!;
    const span = t2 - t1;
    // Exact: a cubic is fixed by its end points and end derivatives (Hermite form).
    segmentDerivative(curve, s, t1, _ends, 0);
    segmentDerivative(curve, s, t2, _ends, 3);
    const c = s * 12;
    for (let k = 0; k < 3; k++) {
      const p1 = points[s * 3 + 3 + k]!;
      const p2 = points[s * 3 + 6 + k]!;
      const m1 = _ends[k]! * span;
      const m2 = _ends[3 + k]! * span;
      out[c + k] = p1;
      out[c + 3 + k] = m1;
      out[c + 6 + k] = 3 * (p2 - p1) - 2 * m1 - m2;
      out[c + 9 + k] = 2 * (p1 - p2) + m1 + m2;
    }
  }
}

/** |dC/du| of the cubic at offset c, metres per unit u. */
export function cubicSpeed(cubics: Float64Array, c: number, u: number): number {
  const v = 2 * u;
  const w = 3 * u * u;
  const dx = cubics[c + 3]! + v * cubics[c + 6]! + w * cubics[c + 9]!;
  const dy = cubics[c + 4]! + v * cubics[c + 7]! + w * cubics[c + 10]!;
  const dz = cubics[c + 5]! + v * cubics[c + 8]! + w * cubics[c + 11]!;
  return Math.sqrt(dx * dx + dy * dy + dz * dz);
}

/** Point of the cubic at offset c and parameter u, xyz metres into out at o. */
export function writeCubicPoint(cubics: Float64Array, c: number, u: number, out: Float64Array, o: number): void {
  for (let k = 0; k < 3; k++) out[o + k] = cubics[c + k]! + u * (cubics[c + 3 + k]! + u * (cubics[c + 6 + k]! + u * cubics[c + 9 + k]!));
}

/** dC/du of the cubic at offset c (metres per unit u), xyz into out at o. */
export function writeCubicDerivative(cubics: Float64Array, c: number, u: number, out: Float64Array, o: number): void {
  for (let k = 0; k < 3; k++) out[o + k] = cubics[c + 3 + k]! + u * (2 * cubics[c + 6 + k]! + 3 * u * cubics[c + 9 + k]!);
}
