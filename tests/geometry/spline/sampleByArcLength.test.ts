import { describe, expect, it } from 'vitest';
import { centripetalCatmullRom, curveDerivative, curveEnd, evaluateCurve, type CatmullRomCurve } from '../../../src/geometry/spline/catmullRom';
import { sampleByArcLength } from '../../../src/geometry/spline/sampleByArcLength';
import { mulberry32, randomControlPoints } from './seededRandom';

const _d = new Float64Array(3);
const _p = new Float64Array(3);
const speed = (curve: CatmullRomCurve, t: number): number => {
  curveDerivative(curve, t, _d);
  return Math.hypot(_d[0]!, _d[1]!, _d[2]!);
};

/** Reference arc length between two parameters: composite Simpson on |C′|, split at the knots it crosses. */
function arcLength(curve: CatmullRomCurve, a: number, b: number, intervals = 400): number {
  const cuts = [a, ...Array.from(curve.knots).filter((k) => k > a && k < b), b];
  let total = 0;
  for (let c = 0; c + 1 < cuts.length; c++) {
    const lo = cuts[c]!;
    const h = (cuts[c + 1]! - lo) / intervals;
    let sum = speed(curve, lo) + speed(curve, cuts[c + 1]!);
    for (let i = 1; i < intervals; i++) sum += (i % 2 ? 4 : 2) * speed(curve, lo + i * h);
    total += (sum * h) / 3;
  }
  return total;
}

/** A hair-like strand: falls from the scalp and curls about one and a half turns. */
function curlyStrand(n: number): Float64Array {
  const p = new Float64Array(n * 3);
  for (let i = 0; i < n; i++) {
    const a = (i / (n - 1)) * 3 * Math.PI;
    p.set([0.02 * Math.sin(a), -0.25 * (i / (n - 1)), 0.02 * (1 - Math.cos(a))], i * 3);
  }
  return p;
}

const strands: Array<[string, Float64Array]> = [
  ['a sharp turn through close points', Float64Array.from([0, 0, 0, 1, 1, 0, 1.1, 1, 0, 2, 0, 0].map((v) => v * 0.1))],
  ['a curl over 6 key points', curlyStrand(6)],
  ['a curl over 12 key points', curlyStrand(12)],
  ['unevenly spaced key points', Float64Array.from([0, 0, 0, 0.001, -0.002, 0, 0.03, -0.1, 0.01, 0.031, -0.105, 0.012, -0.02, -0.25, 0.05])],
];

describe('sampling by arc length', () => {
  for (const [name, points] of strands) {
    it(`spaces samples evenly along ${name}`, () => {
      const curve = centripetalCatmullRom(points);
      const count = 32;
      const { positions, params, length } = sampleByArcLength(curve, count);
      const reference = arcLength(curve, 0, curveEnd(curve));
      expect(Math.abs(length - reference) / reference).toBeLessThan(1e-3);
      const mean = reference / (count - 1);
      let worst = 0;
      for (let k = 0; k + 1 < count; k++) {
        expect(params[k + 1]).toBeGreaterThan(params[k]!);
        worst = Math.max(worst, Math.abs(arcLength(curve, params[k]!, params[k + 1]!) - mean) / mean);
      }
      expect(worst).toBeLessThan(0.005);
      // Positions are the curve at those parameters.
      for (let k = 0; k < count; k++) {
        evaluateCurve(curve, params[k]!, _p);
        expect(Math.hypot(_p[0]! - positions[k * 3]!, _p[1]! - positions[k * 3 + 1]!, _p[2]! - positions[k * 3 + 2]!)).toBeLessThan(1e-14);
      }
    });
  }

  it('spaces samples evenly along random strands', () => {
    const random = mulberry32(11);
    let worst = 0;
    for (let trial = 0; trial < 40; trial++) {
      const curve = centripetalCatmullRom(randomControlPoints(random, 3 + Math.floor(random() * 6)));
      const count = 8 + Math.floor(random() * 57);
      const { params, length } = sampleByArcLength(curve, count);
      const mean = length / (count - 1);
      for (let k = 0; k + 1 < count; k++) {
        worst = Math.max(worst, Math.abs(arcLength(curve, params[k]!, params[k + 1]!, 100) - mean) / mean);
      }
    }
    expect(worst).toBeLessThan(0.005);
  });

  it('starts and ends exactly on the first and last control points', () => {
    const random = mulberry32(7);
    for (let trial = 0; trial < 20; trial++) {
      const n = 2 + Math.floor(random() * 7);
      const p = randomControlPoints(random, n);
      const count = 2 + Math.floor(random() * 40);
      const { positions, params } = sampleByArcLength(centripetalCatmullRom(p), count);
      expect(Array.from(positions.subarray(0, 3))).toEqual(Array.from(p.subarray(0, 3)));
      expect(Array.from(positions.subarray(count * 3 - 3))).toEqual(Array.from(p.subarray(n * 3 - 3)));
      expect(params[0]).toBe(0);
    }
  });

  it('measures a straight two-point strand exactly, samples on the line', () => {
    const p = [0.01, 0.09, 0.02, 0.04, -0.16, 0.05];
    const { positions, tangents, length } = sampleByArcLength(centripetalCatmullRom(p), 11);
    const chord = Math.hypot(0.03, -0.25, 0.03);
    expect(Math.abs(length - chord)).toBeLessThan(1e-15);
    for (let k = 0; k < 11; k++) {
      for (let c = 0; c < 3; c++) {
        expect(positions[k * 3 + c]).toBeCloseTo(p[c]! + ((p[3 + c]! - p[c]!) * k) / 10, 15);
        expect(tangents[k * 3 + c]).toBeCloseTo((p[3 + c]! - p[c]!) / chord, 14);
      }
    }
  });

  it('measures a quarter circle through many key points to within 0.1 %', () => {
    const r = 0.12;
    const n = 24;
    const p = new Float64Array(n * 3);
    for (let i = 0; i < n; i++) {
      const a = (i / (n - 1)) * (Math.PI / 2);
      p.set([r * Math.cos(a), r * Math.sin(a), 0], i * 3);
    }
    const { positions, length } = sampleByArcLength(centripetalCatmullRom(p), 64);
    expect(Math.abs(length - (Math.PI / 2) * r) / ((Math.PI / 2) * r)).toBeLessThan(1e-3);
    // The samples lie on the circle too (the reflected end segments stray most, by ~0.03 %).
    for (let k = 0; k < 64; k++) expect(Math.abs(Math.hypot(positions[k * 3]!, positions[k * 3 + 1]!) - r)).toBeLessThan(1e-3 * r);
  });

  it('gives unit tangents along the curve derivative', () => {
    const curve = centripetalCatmullRom(curlyStrand(8));
    const { tangents, params } = sampleByArcLength(curve, 40);
    for (let k = 0; k < 40; k++) {
      curveDerivative(curve, params[k]!, _d);
      const s = Math.hypot(_d[0]!, _d[1]!, _d[2]!);
      expect(Math.hypot(tangents[k * 3]!, tangents[k * 3 + 1]!, tangents[k * 3 + 2]!)).toBeCloseTo(1, 14);
      for (let c = 0; c < 3; c++) expect(tangents[k * 3 + c]).toBeCloseTo(_d[c]! / s, 12);
    }
  });

  it('stays defined when every control point is the same', () => {
    const { positions, tangents, length } = sampleByArcLength(centripetalCatmullRom([0.1, 0.2, 0.3, 0.1, 0.2, 0.3]), 4);
    expect(length).toBeLessThan(1e-12);
    for (let k = 0; k < 4; k++) {
      expect(Array.from(positions.subarray(k * 3, k * 3 + 3))).toEqual([0.1, 0.2, 0.3]);
      expect(Math.hypot(tangents[k * 3]!, tangents[k * 3 + 1]!, tangents[k * 3 + 2]!)).toBeCloseTo(1, 14);
    }
  });

  it('rejects fewer than two samples', () => {
    expect(() => sampleByArcLength(centripetalCatmullRom([0, 0, 0, 1, 0, 0]), 1)).toThrow(RangeError);
  });
});
