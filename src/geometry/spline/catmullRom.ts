/**
 * Centripetal Catmull-Rom splines through the control points of a key strand
 * (xyz, metres). Centripetal knots (α = ½) are the one choice that never
 * forms a cusp or a loop inside a segment (Yuksel, Schaefer, Keyser 2011,
 * "Parameterization and applications of Catmull-Rom curves", CAD 43(7)),
 * which a stylist dragging two points close together would otherwise hit.
 *
 * The curve is evaluated by the Barry–Goldman pyramid ("A recursive
 * evaluation algorithm for a class of Catmull-Rom splines", SIGGRAPH 1988),
 * which works for any knot spacing. Ends get a phantom point each, the
 * reflection of the neighbouring control point, so the curve reaches the
 * first and last control points and leaves them heading at the next one.
 */

export interface CatmullRomCurve {
  /** xyz of (n + 2) points, metres: phantom start, the n control points, phantom end. */
  readonly points: Float64Array;
  /** Parameter of each of those n + 2 points; 0 at the first control point, increasing. */
  readonly knots: Float64Array;
  /** n, the number of real control points (≥ 2). */
  readonly count: number;
}

// Points closer than this still get distinct knots, so no segment divides by zero.
const MIN_CHORD = 1e-9; // metres

/** Centripetal Catmull-Rom through n ≥ 2 control points given as flat xyz (metres). */
export function centripetalCatmullRom(controlPoints: ArrayLike<number>): CatmullRomCurve {
  const n = Math.floor(controlPoints.length / 3);
  if (n < 2 || controlPoints.length !== n * 3) {
    throw new RangeError(`a curve needs 2 or more xyz control points, got ${controlPoints.length} numbers`);
  }
  const points = new Float64Array((n + 2) * 3);
  for (let i = 0; i < n * 3; i++) points[i + 3] = controlPoints[i]!;
  // Reflections: P₋₁ = 2P₀ − P₁ and Pₙ = 2Pₙ₋₁ − Pₙ₋₂.
  const last = (n + 1) * 3;
  for (let k = 0; k < 3; k++) {
    points[k] = 2 * points[3 + k]! - points[6 + k]!;
    points[last + k] = 2 * points[last - 3 + k]! - points[last - 6 + k]!;
  }
  const knots = new Float64Array(n + 2);
  for (let i = 1; i < n + 2; i++) {
    const dx = points[i * 3]! - points[i * 3 - 3]!;
    const dy = points[i * 3 + 1]! - points[i * 3 - 2]!;
    const dz = points[i * 3 + 2]! - points[i * 3 - 1]!;
    knots[i] = knots[i - 1]! + Math.sqrt(Math.max(Math.sqrt(dx * dx + dy * dy + dz * dz), MIN_CHORD));
  }
  // Shift so the first real control point sits at t = 0.
  const origin = knots[1]!;
  for (let i = 0; i < n + 2; i++) knots[i] = knots[i]! - origin;
  return { points, knots, count: n };
}

/** The parameter of the last control point: the curve runs over t ∈ [0, curveEnd]. */
export function curveEnd(curve: CatmullRomCurve): number {
  return curve.knots[curve.count]!;
}

/**
 * The segment holding parameter t (already clamped): s such that t lies in
 * [knots[s+1], knots[s+2]], between control points s and s + 1. A knot
 * belongs to the segment that starts there, the last to the last segment.
 */
export function segmentAt(curve: CatmullRomCurve, t: number): number {
  const knots = curve.knots;
  let lo = 0;
  let hi = curve.count - 2;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (knots[mid + 1]! <= t) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

function clampParameter(curve: CatmullRomCurve, t: number): number {
  const end = curve.knots[curve.count]!;
  return t > 0 ? (t < end ? t : end) : 0; // NaN lands on 0
}

/** Point at parameter t (clamped to [0, curveEnd]) written as xyz (metres) into out at offset. */
export function evaluateCurve(curve: CatmullRomCurve, t: number, out: Float64Array, offset = 0): void {
  const tc = clampParameter(curve, t);
  evaluateSegment(curve, segmentAt(curve, tc), tc, out, offset);
}

/** Point at parameter t on segment s (t need not lie inside it), xyz metres into out at offset. */
export function evaluateSegment(curve: CatmullRomCurve, s: number, t: number, out: Float64Array, offset: number): void {
  const { points: p, knots } = curve;
  const t0 = knots[s]!;
  const t1 = knots[s + 1]!;
  const t2 = knots[s + 2]!;
  const t3 = knots[s + 3]!;
  // Pyramid weights: each level blends two points of the level below.
  const a1 = (t - t0) / (t1 - t0);
  const a2 = (t - t1) / (t2 - t1);
  const a3 = (t - t2) / (t3 - t2);
  const b1 = (t - t0) / (t2 - t0);
  const b2 = (t - t1) / (t3 - t1);
  const c = a2;
  const i = s * 3;
  for (let k = 0; k < 3; k++) {
    const p0 = p[i + k]!;
    const p1 = p[i + 3 + k]!;
    const p2 = p[i + 6 + k]!;
    const p3 = p[i + 9 + k]!;
    const A1 = (1 - a1) * p0 + a1 * p1;
    const A2 = (1 - a2) * p1 + a2 * p2;
    const A3 = (1 - a3) * p2 + a3 * p3;
    const B1 = (1 - b1) * A1 + b1 * A2;
    const B2 = (1 - b2) * A2 + b2 * A3;
    out[offset + k] = (1 - c) * B1 + c * B2;
  }
}

/** Derivative d/dt at parameter t (clamped), metres per unit parameter, xyz into out at offset. */
export function curveDerivative(curve: CatmullRomCurve, t: number, out: Float64Array, offset = 0): void {
  const tc = clampParameter(curve, t);
  segmentDerivative(curve, segmentAt(curve, tc), tc, out, offset);
}

/** Derivative d/dt on segment s at parameter t, by differentiating each level of the pyramid. */
export function segmentDerivative(curve: CatmullRomCurve, s: number, t: number, out: Float64Array, offset: number): void {
  const { points: p, knots } = curve;
  const t0 = knots[s]!;
  const t1 = knots[s + 1]!;
  const t2 = knots[s + 2]!;
  const t3 = knots[s + 3]!;
  const i10 = 1 / (t1 - t0);
  const i21 = 1 / (t2 - t1);
  const i32 = 1 / (t3 - t2);
  const i20 = 1 / (t2 - t0);
  const i31 = 1 / (t3 - t1);
  const a1 = (t - t0) * i10;
  const a2 = (t - t1) * i21;
  const a3 = (t - t2) * i32;
  const b1 = (t - t0) * i20;
  const b2 = (t - t1) * i31;
  const i = s * 3;
  for (let k = 0; k < 3; k++) {
    const p0 = p[i + k]!;
    const p1 = p[i + 3 + k]!;
    const p2 = p[i + 6 + k]!;
    const p3 = p[i + 9 + k]!;
    const A1 = (1 - a1) * p0 + a1 * p1;
    const A2 = (1 - a2) * p1 + a2 * p2;
    const A3 = (1 - a3) * p2 + a3 * p3;
    const dA1 = (p1 - p0) * i10;
    const dA2 = (p2 - p1) * i21;
    const dA3 = (p3 - p2) * i32;
    const B1 = (1 - b1) * A1 + b1 * A2;
    const B2 = (1 - b2) * A2 + b2 * A3;
    const dB1 = (A2 - A1) * i20 + (1 - b1) * dA1 + b1 * dA2;
    const dB2 = (A3 - A2) * i31 + (1 - b2) * dA2 + b2 * dA3;
    out[offset + k] = (B2 - B1) * i21 + (1 - a2) * dB1 + a2 * dB2;
  }
}

/**
 * The point at parameter t (clamped) as Σ weights[q] · controlPoint[indices[q]],
 * over real control points only: the phantom ends are expanded into the
 * points they reflect. Fewer than four distinct contributors (end segments,
 * two-point curves) are padded by repeating the last index with weight 0.
 *
 * For fixed knots the curve is linear in its control points, so these
 * weights applied to any per-control-point vectors (offsets, colours)
 * interpolate them along the same parameterisation.
 */
export function curveWeights(curve: CatmullRomCurve, t: number, indices: Int32Array, weights: Float64Array): void {
  const tc = clampParameter(curve, t);
  const s = segmentAt(curve, tc);
  const n = curve.count;
  const knots = curve.knots;
  const t0 = knots[s]!;
  const t1 = knots[s + 1]!;
  const t2 = knots[s + 2]!;
  const t3 = knots[s + 3]!;
  const a1 = (tc - t0) / (t1 - t0);
  const a2 = (tc - t1) / (t2 - t1);
  const a3 = (tc - t2) / (t3 - t2);
  const b1 = (tc - t0) / (t2 - t0);
  const b2 = (tc - t1) / (t3 - t1);
  // The pyramid read top-down: how much of each level-below point reaches C.
  const wB1 = 1 - a2;
  const wB2 = a2;
  const wA1 = wB1 * (1 - b1);
  const wA2 = wB1 * b1 + wB2 * (1 - b2);
  const wA3 = wB2 * b2;
  let w0 = wA1 * (1 - a1); // on pyramid point s (real control point s − 1)
  let w1 = wA1 * a1 + wA2 * (1 - a2);
  let w2 = wA2 * a2 + wA3 * (1 - a3);
  let w3 = wA3 * a3; // on pyramid point s + 3 (real control point s + 2)
  let first = s - 1;
  if (s === 0) {
    // P₋₁ = 2P₀ − P₁
    w1 += 2 * w0;
    w2 -= w0;
    w0 = w1;
    w1 = w2;
    w2 = w3;
    w3 = 0;
    first = 0;
  }
  let distinct = s === 0 ? 3 : 4;
  if (s === n - 2) {
    // Pₙ = 2Pₙ₋₁ − Pₙ₋₂: the last contributor so far is the phantom end.
    const phantom = distinct === 4 ? w3 : w2;
    if (distinct === 4) {
      w3 = 0;
      w2 += 2 * phantom;
      w1 -= phantom;
    } else {
      w2 = 0;
      w1 += 2 * phantom;
      w0 -= phantom;
    }
    distinct--;
  }
  weights[0] = w0;
  weights[1] = w1;
  weights[2] = w2;
  weights[3] = w3;
  for (let q = 0; q < 4; q++) {
    indices[q] = first + (q < distinct ? q : distinct - 1);
    if (q >= distinct) weights[q] = 0;
  }
}
