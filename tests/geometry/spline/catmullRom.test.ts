import { describe, expect, it } from 'vitest';
import {
  centripetalCatmullRom,
  curveDerivative,
  curveEnd,
  curveWeights,
  evaluateCurve,
  segmentDerivative,
  type CatmullRomCurve,
} from '../../../src/geometry/spline/catmullRom';
import { mulberry32, randomControlPoints } from './seededRandom';

const at = (curve: CatmullRomCurve, t: number): [number, number, number] => {
  const out = new Float64Array(3);
  evaluateCurve(curve, t, out);
  return [out[0]!, out[1]!, out[2]!];
};
const derivative = (curve: CatmullRomCurve, t: number): [number, number, number] => {
  const out = new Float64Array(3);
  curveDerivative(curve, t, out);
  return [out[0]!, out[1]!, out[2]!];
};
const distance = (a: ArrayLike<number>, b: ArrayLike<number>): number => Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!);

// Yuksel et al.'s example: a sharp turn through two close points.
const BAD_CASE = [0, 0, 0, 1, 1, 0, 1.1, 1, 0, 2, 0, 0];

/** Whether the 2D polyline (x, y pairs) crosses itself, by brute force over non-adjacent pieces. */
function selfIntersects(xy: number[]): boolean {
  const m = xy.length / 2 - 1;
  const cross = (ax: number, ay: number, bx: number, by: number, cx: number, cy: number): number =>
    (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  for (let i = 0; i < m; i++) {
    for (let j = i + 2; j < m; j++) {
      const [ax, ay, bx, by] = [xy[2 * i]!, xy[2 * i + 1]!, xy[2 * i + 2]!, xy[2 * i + 3]!];
      const [cx, cy, dx, dy] = [xy[2 * j]!, xy[2 * j + 1]!, xy[2 * j + 2]!, xy[2 * j + 3]!];
      const d1 = cross(ax, ay, bx, by, cx, cy);
      const d2 = cross(ax, ay, bx, by, dx, dy);
      const d3 = cross(cx, cy, dx, dy, ax, ay);
      const d4 = cross(cx, cy, dx, dy, bx, by);
      if (d1 * d2 < 0 && d3 * d4 < 0) return true;
    }
  }
  return false;
}

/** Uniform-parameter Catmull-Rom on the middle segment P1 → P2, for contrast (Hermite form, tangents (Pᵢ₊₁ − Pᵢ₋₁)/2). */
function uniformMiddleSegment(p: number[], u: number): [number, number] {
  const h00 = 2 * u ** 3 - 3 * u ** 2 + 1;
  const h10 = u ** 3 - 2 * u ** 2 + u;
  const h01 = -2 * u ** 3 + 3 * u ** 2;
  const h11 = u ** 3 - u ** 2;
  const c = (k: number): number =>
    h00 * p[3 + k]! + h10 * ((p[6 + k]! - p[k]!) / 2) + h01 * p[6 + k]! + h11 * ((p[9 + k]! - p[3 + k]!) / 2);
  return [c(0), c(1)];
}

describe('centripetal Catmull-Rom', () => {
  it('spaces knots by the square root of the chord, with reflected phantom ends', () => {
    const curve = centripetalCatmullRom([0, 0, 0, 4, 0, 0, 4, 9, 0]);
    expect(curve.count).toBe(3);
    expect(Array.from(curve.knots)).toEqual([-2, 0, 2, 5, 8]);
    expect(curveEnd(curve)).toBe(5);
    expect(Array.from(curve.points.subarray(0, 3))).toEqual([-4, 0, 0]);
    expect(Array.from(curve.points.subarray(12, 15))).toEqual([4, 18, 0]);
  });

  it('passes through every control point at its knot', () => {
    const random = mulberry32(1);
    for (let trial = 0; trial < 50; trial++) {
      const n = 2 + Math.floor(random() * 7);
      const p = randomControlPoints(random, n);
      const curve = centripetalCatmullRom(p);
      for (let i = 0; i < n; i++) {
        expect(distance(at(curve, curve.knots[i + 1]!), p.subarray(i * 3))).toBeLessThan(1e-12);
      }
    }
  });

  it('clamps the parameter to the ends', () => {
    const p = [0, 0, 0, 0.1, 0.05, 0, 0.2, -0.03, 0.01];
    const curve = centripetalCatmullRom(p);
    expect(distance(at(curve, -1), p)).toBeLessThan(1e-15);
    expect(distance(at(curve, curveEnd(curve) + 1), p.slice(6))).toBeLessThan(1e-15);
  });

  it('draws a straight line at constant speed through two points', () => {
    const curve = centripetalCatmullRom([0.01, 0.2, -0.03, 0.05, -0.1, 0.02]);
    const end = curveEnd(curve);
    const mid = at(curve, end / 4);
    expect(distance(mid, [0.02, 0.125, -0.0175])).toBeLessThan(1e-15);
    const speed0 = Math.hypot(...derivative(curve, 0));
    const speed1 = Math.hypot(...derivative(curve, end * 0.7));
    const chord = Math.hypot(0.04, 0.3, 0.05);
    expect(speed0).toBeCloseTo(chord / end, 14);
    expect(speed1).toBeCloseTo(chord / end, 14);
  });

  it('has an analytic derivative that matches central differences', () => {
    const random = mulberry32(2);
    for (let trial = 0; trial < 50; trial++) {
      const n = 2 + Math.floor(random() * 7);
      const curve = centripetalCatmullRom(randomControlPoints(random, n));
      const end = curveEnd(curve);
      // Stay off the knots so the difference never straddles two segments.
      const t = end * (0.02 + 0.96 * random());
      const h = 1e-6;
      const a = at(curve, t - h);
      const b = at(curve, t + h);
      const d = derivative(curve, t);
      const scale = Math.hypot(...d);
      for (let k = 0; k < 3; k++) expect(Math.abs((b[k]! - a[k]!) / (2 * h) - d[k]!)).toBeLessThan(1e-6 * scale + 1e-9);
    }
  });

  it('is C1 at the joins between segments', () => {
    const random = mulberry32(3);
    const out = new Float64Array(3);
    for (let trial = 0; trial < 30; trial++) {
      const n = 3 + Math.floor(random() * 6);
      const curve = centripetalCatmullRom(randomControlPoints(random, n));
      for (let i = 1; i < n - 1; i++) {
        const ti = curve.knots[i + 1]!;
        // Both segments' own analytic derivative at the shared knot.
        segmentDerivative(curve, i - 1, ti, out, 0);
        const left = [out[0]!, out[1]!, out[2]!];
        segmentDerivative(curve, i, ti, out, 0);
        const right = [out[0]!, out[1]!, out[2]!];
        const scale = Math.hypot(...right);
        expect(distance(left, right)).toBeLessThan(1e-10 * scale);
        // And through the public entry point, just either side of the knot.
        const eps = 1e-7;
        const dl = derivative(curve, ti - eps);
        const dr = derivative(curve, ti + eps);
        expect(distance(dl, dr)).toBeLessThan(1e-4 * scale);
        expect(distance(dl, left)).toBeLessThan(1e-4 * scale);
        expect(distance(dr, right)).toBeLessThan(1e-4 * scale);
      }
    }
  });

  it('makes no loop or cusp on a sharp turn through close points, where uniform Catmull-Rom loops', () => {
    const curve = centripetalCatmullRom(BAD_CASE);
    const end = curveEnd(curve);
    const steps = 600;
    const xy: number[] = [];
    let minSpeed = Infinity;
    for (let k = 0; k <= steps; k++) {
      const t = (end * k) / steps;
      const p = at(curve, t);
      xy.push(p[0], p[1]);
      minSpeed = Math.min(minSpeed, Math.hypot(...derivative(curve, t)));
    }
    expect(selfIntersects(xy)).toBe(false);
    // The slowest spot is the tight turn; it is slow but nowhere near stopping.
    expect(minSpeed).toBeGreaterThan(0.1);
    // The short middle segment stays over its chord and bulges 1.4 cm (uniform: 12.5 cm).
    for (let k = 0; k <= 100; k++) {
      const p = at(curve, curve.knots[2]! + ((curve.knots[3]! - curve.knots[2]!) * k) / 100);
      expect(p[0]).toBeGreaterThanOrEqual(1 - 1e-12);
      expect(p[0]).toBeLessThanOrEqual(1.1 + 1e-12);
      expect(p[1]).toBeLessThan(1.02);
    }

    const uniform: number[] = [];
    for (let k = 0; k <= 200; k++) uniform.push(...uniformMiddleSegment(BAD_CASE, k / 200));
    expect(selfIntersects(uniform)).toBe(true);
  });

  it('writes the point as weights over real control points that reproduce evaluateCurve', () => {
    const random = mulberry32(4);
    const indices = new Int32Array(4);
    const weights = new Float64Array(4);
    for (let trial = 0; trial < 400; trial++) {
      const n = 2 + Math.floor(random() * 7);
      const p = randomControlPoints(random, n);
      const curve = centripetalCatmullRom(p);
      const end = curveEnd(curve);
      // Random parameters, plus the knots and ends where segments switch.
      const t = trial % 5 === 0 ? curve.knots[1 + Math.floor(random() * n)]! : end * random();
      curveWeights(curve, t, indices, weights);
      const sum = [0, 0, 0];
      let weightSum = 0;
      for (let q = 0; q < 4; q++) {
        const i = indices[q]!;
        expect(i).toBeGreaterThanOrEqual(0);
        expect(i).toBeLessThan(n);
        if (q > 0) expect(i).toBeGreaterThanOrEqual(indices[q - 1]!);
        if (q > 0 && i === indices[q - 1]) expect(weights[q]).toBe(0);
        weightSum += weights[q]!;
        for (let k = 0; k < 3; k++) sum[k]! += weights[q]! * p[i * 3 + k]!;
      }
      expect(weightSum).toBeCloseTo(1, 12);
      expect(distance(sum, at(curve, t))).toBeLessThan(1e-12);
    }
  });

  it('pads the weights of short curves and end segments with repeated indices', () => {
    const indices = new Int32Array(4);
    const weights = new Float64Array(4);
    const two = centripetalCatmullRom([0, 0, 0, 0.3, 0, 0]);
    curveWeights(two, curveEnd(two) / 3, indices, weights);
    expect(Array.from(indices)).toEqual([0, 1, 1, 1]);
    expect(weights[0]).toBeCloseTo(2 / 3, 14);
    expect(weights[1]).toBeCloseTo(1 / 3, 14);
    expect([weights[2], weights[3]]).toEqual([0, 0]);

    const five = centripetalCatmullRom([0, 0, 0, 1, 0, 0, 1, 1, 0, 2, 1, 0, 2, 2, 1]);
    curveWeights(five, 0.5, indices, weights);
    expect(Array.from(indices)).toEqual([0, 1, 2, 2]);
    curveWeights(five, (five.knots[2]! + five.knots[3]!) / 2, indices, weights);
    expect(Array.from(indices)).toEqual([0, 1, 2, 3]);
    curveWeights(five, curveEnd(five) - 0.01, indices, weights);
    expect(Array.from(indices)).toEqual([2, 3, 4, 4]);
    expect(weights[3]).toBe(0);
  });

  it('rejects fewer than two points', () => {
    expect(() => centripetalCatmullRom([0, 0, 0])).toThrow(RangeError);
    expect(() => centripetalCatmullRom([0, 0, 0, 1, 1])).toThrow(RangeError);
  });
});
