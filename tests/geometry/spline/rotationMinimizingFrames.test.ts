import { describe, expect, it } from 'vitest';
import { centripetalCatmullRom } from '../../../src/geometry/spline/catmullRom';
import { rotationMinimizingFrames } from '../../../src/geometry/spline/rotationMinimizingFrames';
import { sampleByArcLength } from '../../../src/geometry/spline/sampleByArcLength';
import { mulberry32, randomControlPoints } from './seededRandom';

type V = [number, number, number];
const get = (a: Float64Array, i: number): V => [a[i * 3]!, a[i * 3 + 1]!, a[i * 3 + 2]!];
const dot = (a: V, b: V): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: V, b: V): V => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const norm = (a: V): number => Math.hypot(...a);
const scale = (a: V, s: number): V => [a[0] * s, a[1] * s, a[2] * s];
const unit = (a: V): V => scale(a, 1 / norm(a));

/** Largest departure from an orthonormal right-handed frame (t, n, t × n) over all samples. */
function frameError(tangents: Float64Array, normals: Float64Array, binormals: Float64Array, count: number): number {
  let worst = 0;
  for (let i = 0; i < count; i++) {
    const t = get(tangents, i);
    const n = get(normals, i);
    const b = get(binormals, i);
    worst = Math.max(
      worst,
      Math.abs(norm(n) - 1),
      Math.abs(norm(b) - 1),
      Math.abs(dot(t, n)),
      Math.abs(dot(t, b)),
      Math.abs(dot(n, b)),
      Math.abs(dot(cross(t, n), b) - 1), // right-handed: det[t n b] = +1
    );
  }
  return worst;
}

const HELIX_A = 0.01;
const HELIX_B = 0.005;

/** One turn of x = a cos θ, y = a sin θ, z = bθ at `count` samples, with its Frenet frames. */
function helix(count: number): { positions: Float64Array; tangents: Float64Array; frenetN: V[]; frenetB: V[] } {
  const a = HELIX_A;
  const b = HELIX_B;
  const c = Math.hypot(a, b);
  const positions = new Float64Array(count * 3);
  const tangents = new Float64Array(count * 3);
  const frenetN: V[] = [];
  const frenetB: V[] = [];
  for (let i = 0; i < count; i++) {
    const theta = (2 * Math.PI * i) / (count - 1);
    positions.set([a * Math.cos(theta), a * Math.sin(theta), b * theta], i * 3);
    const t: V = [(-a * Math.sin(theta)) / c, (a * Math.cos(theta)) / c, b / c];
    tangents.set(t, i * 3);
    const n: V = [-Math.cos(theta), -Math.sin(theta), 0];
    frenetN.push(n);
    frenetB.push(cross(t, n));
  }
  return { positions, tangents, frenetN, frenetB };
}

/** Angle of the RMF normal from the Frenet normal toward the Frenet binormal at each sample, unwrapped (radians). */
function turnFromFrenet(count: number): number[] {
  const { positions, tangents, frenetN, frenetB } = helix(count);
  const { normals } = rotationMinimizingFrames(positions, tangents, count, frenetN[0]);
  const angles: number[] = [];
  for (let i = 0; i < count; i++) {
    const n = get(normals, i);
    const phi = Math.atan2(dot(n, frenetB[i]!), dot(n, frenetN[i]!));
    if (i === 0) {
      angles.push(phi);
      continue;
    }
    let step = phi - angles[i - 1]!;
    step -= 2 * Math.PI * Math.round(step / (2 * Math.PI));
    angles.push(angles[i - 1]! + step);
  }
  return angles;
}

describe('rotation-minimising frames', () => {
  it('are orthonormal and right-handed at every sample of random strands', () => {
    const random = mulberry32(21);
    for (let trial = 0; trial < 30; trial++) {
      const curve = centripetalCatmullRom(randomControlPoints(random, 2 + Math.floor(random() * 7)));
      const count = 2 + Math.floor(random() * 80);
      const { positions, tangents } = sampleByArcLength(curve, count);
      const first = [random() - 0.5, random() - 0.5, random() - 0.5];
      const { normals, binormals } = rotationMinimizingFrames(positions, tangents, count, first);
      expect(frameError(tangents, normals, binormals, count)).toBeLessThan(1e-12);
      // The first normal is the given one made perpendicular to the first tangent.
      const t0 = get(tangents, 0);
      const f = first as V;
      const expected = unit([f[0] - dot(f, t0) * t0[0], f[1] - dot(f, t0) * t0[1], f[2] - dot(f, t0) * t0[2]]);
      expect(norm([normals[0]! - expected[0], normals[1]! - expected[1], normals[2]! - expected[2]])).toBeLessThan(1e-12);
    }
  });

  it('turn against the Frenet frame by minus the integral of the torsion on a helix', () => {
    // Torsion b/(a² + b²), arc length θ·√(a² + b²): the frame turns by −bθ/√(a² + b²).
    const c = Math.hypot(HELIX_A, HELIX_B);
    const count = 1001;
    const angles = turnFromFrenet(count);
    let worst = 0;
    for (let i = 0; i < count; i++) {
      const theta = (2 * Math.PI * i) / (count - 1);
      worst = Math.max(worst, Math.abs(angles[i]! - (-HELIX_B * theta) / c));
    }
    // One turn: −2π b/√(a² + b²) ≈ −2.81 rad in all.
    expect(angles[count - 1]).toBeCloseTo((-2 * Math.PI * HELIX_B) / c, 3);
    expect(worst).toBeLessThan(1e-3);
  });

  it('converge at fourth order in the sample spacing, as double reflection does', () => {
    // Wang et al. 2008: global error O(h⁴). One reflection followed by a
    // projection is lower order (ratio ≈ 5.6 here) yet passes the test above.
    const exact = (-2 * Math.PI * HELIX_B) / Math.hypot(HELIX_A, HELIX_B);
    const coarse = Math.abs(turnFromFrenet(33)[32]! - exact);
    const fine = Math.abs(turnFromFrenet(65)[64]! - exact);
    expect(fine).toBeLessThan(1e-6);
    expect(coarse / fine).toBeGreaterThan(12); // 16 for fourth order, 4 for second
  });

  it('do not twist along a planar curve', () => {
    // A wavy strand in a tilted plane.
    const planeNormal = unit([1, 2, 3]);
    const e1 = unit(cross(planeNormal, [0, 0, 1]));
    const e2 = cross(planeNormal, e1);
    const n = 9;
    const control = new Float64Array(n * 3);
    for (let i = 0; i < n; i++) {
      const x = 0.03 * i;
      const y = 0.02 * Math.sin(i * 1.3) + 0.004 * i * i;
      control.set([x * e1[0] + y * e2[0], x * e1[1] + y * e2[1], x * e1[2] + y * e2[2]], i * 3);
    }
    const count = 64;
    const { positions, tangents } = sampleByArcLength(centripetalCatmullRom(control), count);

    // Normal in the plane: the binormal is the plane's normal all along.
    const inPlane = cross(planeNormal, get(tangents, 0));
    const flat = rotationMinimizingFrames(positions, tangents, count, inPlane);
    for (let i = 0; i < count; i++) {
      const bi = get(flat.binormals, i);
      expect(norm([bi[0] - planeNormal[0], bi[1] - planeNormal[1], bi[2] - planeNormal[2]])).toBeLessThan(1e-12);
    }
    // Normal out of the plane: it stays put while the tangent turns.
    const upright = rotationMinimizingFrames(positions, tangents, count, planeNormal);
    for (let i = 0; i < count; i++) {
      const ni = get(upright.normals, i);
      expect(norm([ni[0] - planeNormal[0], ni[1] - planeNormal[1], ni[2] - planeNormal[2]])).toBeLessThan(1e-12);
    }
  });

  it('pick a perpendicular first normal deterministically when none fits', () => {
    const positions = Float64Array.from([0, 0, 0, 0, -0.1, 0, 0.01, -0.2, 0]);
    const tangents = Float64Array.from([0, -1, 0, 0, -1, 0, ...unit([0.1, -1, 0])]);
    const none = rotationMinimizingFrames(positions, tangents, 3);
    const parallel = rotationMinimizingFrames(positions, tangents, 3, [0, 2, 0]);
    const zero = rotationMinimizingFrames(positions, tangents, 3, [0, 0, 0]);
    // Tangent −y is least aligned with x: the normal is +x.
    expect(Array.from(none.normals.subarray(0, 3))).toEqual([1, 0, 0]);
    expect(Array.from(parallel.normals)).toEqual(Array.from(none.normals));
    expect(Array.from(zero.normals)).toEqual(Array.from(none.normals));
    expect(frameError(tangents, none.normals, none.binormals, 3)).toBeLessThan(1e-12);
    // A first normal of any length, tilted off perpendicular, gives the same frame as its unit projection.
    const tilted = rotationMinimizingFrames(positions, tangents, 3, [0, 0, 5]);
    const tilted2 = rotationMinimizingFrames(positions, tangents, 3, [0, 0.3, 0.2]);
    for (let k = 0; k < 9; k++) expect(tilted.normals[k]).toBeCloseTo(tilted2.normals[k]!, 14);
    expect(Array.from(tilted.normals.subarray(0, 3))).toEqual([0, 0, 1]);
  });
});
