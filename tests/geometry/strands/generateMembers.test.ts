import { beforeAll, describe, expect, it } from 'vitest';
import { distanceAt } from '../../../src/geometry/head/DistanceGrid';
import type { HeadMesh } from '../../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../../src/geometry/head/mannequin';
import { mannequinSdf } from '../../../src/geometry/head/mannequinSdf';
import { Random } from '../../../src/geometry/random';
import { drawMember, generateMembers, SKIN_MARGIN, type MemberDraw, type MemberParams } from '../../../src/geometry/strands/generateMembers';
import { offsetGrowthAt, sampleKeyStrand, type KeyStrandSampling } from '../../../src/geometry/strands/sampleKeyStrand';

type P3 = [number, number, number];
const POINTS = 9;
const SEED = 42;

function generate(key: KeyStrandSampling, roots: P3[], params: MemberParams, points = POINTS): Float32Array {
  const out = new Float32Array(roots.length * points * 3);
  generateMembers(key, Float32Array.from(roots.flat()), Uint32Array.from(roots.map((_, i) => i + 100)), params, points, SEED, null, out);
  return out;
}

function draw(root: number, params: MemberParams): MemberDraw {
  const d: MemberDraw = { length: 0, offset: 0, dt: 0, dn: 0, db: 0 };
  drawMember(new Random(0), SEED, root, params, d);
  return d;
}

const point = (a: Float32Array | Float64Array, i: number): P3 => [a[i * 3]!, a[i * 3 + 1]!, a[i * 3 + 2]!];
const sub = (a: P3, b: P3): P3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const length = (a: P3) => Math.hypot(...a);

const straight: P3[] = [[0, 0, 0], [0, -0.05, 0], [0, -0.1, 0], [0, -0.2, 0]];
// A circular arc (uniform curvature) in the x–y plane.
const arc: P3[] = Array.from({ length: 7 }, (_, k) => {
  const a = (k / 6) * Math.PI * 0.75;
  return [0.08 * Math.sin(a), 0.08 * Math.cos(a) - 0.08, 0] as P3;
});

describe('member strands', () => {
  it('start exactly at their roots', () => {
    const key = sampleKeyStrand(arc, POINTS, 1, [0, 0, 1], null);
    const roots: P3[] = [[0.001, 0, 0.002], [-0.003, 0.0005, 0.001]];
    const out = generate(key, roots, { maxOffset: 0.004, lengthVariation: 0.2, distribution: 'linear-offset' });
    roots.forEach((r, m) => expect(point(out, m * POINTS)).toEqual(Array.from(Float32Array.from(r))));
  });

  it('with no offset are the key strand translated to the root: parallel strands', () => {
    const key = sampleKeyStrand(arc, POINTS, 2, [0, 0, 1], null);
    const roots: P3[] = [[0.002, 0.001, 0.003], [-0.004, 0, -0.002], [0, 0, 0]];
    const out = generate(key, roots, { maxOffset: 0, lengthVariation: 0, distribution: 'linear-offset' });
    roots.forEach((r, m) => {
      for (let j = 0; j < POINTS; j++) {
        const expected = sub(point(key.positions, j * 4), sub([0, 0, 0], r));
        const got = point(out, m * POINTS + j);
        expect(length(sub(got, expected))).toBeLessThan(1e-7);
      }
    });
  });

  it('offsets grow as specified along a straight key strand: 0 at the root, ℓ at the first control point, ℓ(1 + growth) at the tip', () => {
    const growth = 1.5;
    const params: MemberParams = { maxOffset: 0.01, lengthVariation: 0, distribution: 'linear-offset' };
    const key = sampleKeyStrand(straight, POINTS, growth, [0, 0, 1], null);
    // Control points at 0, 0.05, 0.1, 0.2 m of 0.2 m: growth linear in arc length between them.
    expect(Array.from(key.controlGrowth)).toEqual([0, 1, 1 + growth / 3, 1 + growth].map((g) => expect.closeTo(g, 9)));
    const roots: P3[] = [[0, 0, 0], [0.002, 0, 0.001]];
    const out = generate(key, roots, params);
    roots.forEach((r, m) => {
      const d = draw(100 + m, params);
      expect(d.offset).toBeGreaterThan(0);
      expect(d.offset).toBeLessThanOrEqual(0.01);
      for (let j = 0; j < POINTS; j++) {
        const s = j / (POINTS - 1);
        const i = j * 4;
        // The member's growth here: the key strand's spline through the control points' growths.
        let g = 0;
        for (let q = 0; q < 4; q++) g += key.weights[i * 4 + q]! * key.controlGrowth[key.weightIndex[i * 4 + q]!]!;
        // On a straight strand the frame is constant: tangent −y, normal +z (from the root normal), binormal −x.
        const frameOffset: P3 = [-d.db * g * d.offset, -d.dt * g * d.offset, d.dn * g * d.offset];
        const keyPoint: P3 = [r[0], r[1] - 0.2 * s, r[2]];
        const expected: P3 = [keyPoint[0] + frameOffset[0], keyPoint[1] + frameOffset[1], keyPoint[2] + frameOffset[2]];
        expect(length(sub(point(out, m * POINTS + j), expected))).toBeLessThan(2e-6);
      }
      // Exactly the root at the root, exactly ℓ(1 + growth) at the tip.
      expect(length(sub(point(out, m * POINTS), r))).toBeLessThan(1e-7);
      expect(length(sub(point(out, m * POINTS + POINTS - 1), [r[0], r[1] - 0.2, r[2]]))).toBeCloseTo(d.offset * (1 + growth), 6);
    });
    expect(offsetGrowthAt(0, 0.25, growth)).toBe(0);
    expect(offsetGrowthAt(0.25, 0.25, growth)).toBe(1);
    expect(offsetGrowthAt(1, 0.25, growth)).toBe(1 + growth);
  });

  it('keep the key strand’s shape on a curved key strand: the offset is fixed in its rotation-minimising frame', () => {
    const params: MemberParams = { maxOffset: 0.006, lengthVariation: 0, distribution: 'linear-offset' };
    const growth = 0.5;
    const key = sampleKeyStrand(arc, POINTS, growth, [0, 0, 1], null);
    const out = generate(key, [[0, 0, 0]], params);
    const d = draw(100, params);
    const n = key.controlPointCount;
    // Each control point's offset: ℓ·g_k·(dt T_k + dn N_k + db B_k) in that point's frame.
    const controlOffset = (k: number): P3 =>
      [0, 1, 2].map((c) => {
        const f = key.controlFrames;
        return d.offset * key.controlGrowth[k]! * (d.dt * f[k * 9 + c]! + d.dn * f[k * 9 + 3 + c]! + d.db * f[k * 9 + 6 + c]!);
      }) as P3;
    for (let j = 0; j < POINTS; j++) {
      const i = j * 4;
      const expected: P3 = [0, 0, 0];
      for (let q = 0; q < 4; q++) {
        const o = controlOffset(key.weightIndex[i * 4 + q]!);
        for (let c = 0; c < 3; c++) expected[c] += key.weights[i * 4 + q]! * o[c]!;
      }
      expect(length(sub(sub(point(out, j), point(key.positions, i)), expected))).toBeLessThan(1e-6);
    }
    // At the tip the offset is the full grown one, in the tip's frame.
    const tip = sub(point(out, POINTS - 1), point(key.positions, key.fine - 1));
    expect(length(sub(tip, controlOffset(n - 1)))).toBeLessThan(1e-6);
    expect(length(tip)).toBeCloseTo(d.offset * (1 + growth), 6);
    // Frames are orthonormal and the member follows the arc: its radius of curvature stays near the key's.
    for (let k = 0; k < n; k++) {
      const f = Array.from(key.controlFrames.subarray(k * 9, k * 9 + 9));
      const dot = (a: number, b: number) => f[a]! * f[b]! + f[a + 1]! * f[b + 1]! + f[a + 2]! * f[b + 2]!;
      expect(dot(0, 0)).toBeCloseTo(1, 9);
      expect(dot(3, 3)).toBeCloseTo(1, 9);
      expect(dot(0, 3)).toBeCloseTo(0, 9);
    }
  });

  it('vary in length by up to the length variation', () => {
    const params: MemberParams = { maxOffset: 0, lengthVariation: 0.3, distribution: 'linear-offset' };
    const key = sampleKeyStrand(straight, POINTS, 0, [0, 0, 1], null);
    const roots: P3[] = Array.from({ length: 200 }, () => [0, 0, 0]);
    const out = generate(key, roots, params);
    const lengths = roots.map((_, m) => {
      let l = 0;
      for (let j = 1; j < POINTS; j++) l += length(sub(point(out, m * POINTS + j), point(out, m * POINTS + j - 1)));
      return l / 0.2;
    });
    expect(Math.min(...lengths)).toBeGreaterThanOrEqual(0.7 - 1e-6);
    expect(Math.max(...lengths)).toBeLessThanOrEqual(1 + 1e-6);
    expect(Math.max(...lengths) - Math.min(...lengths)).toBeGreaterThan(0.25);
  });

  it('Choe & Ko’s per-control-point offsets make a uniformly curved wisp wavy; the paper’s keep it smooth', () => {
    // Menger curvature (1 / radius of the circle through three neighbours) at each interior point.
    const curvatures = (points: Float32Array | Float64Array, first: number, count: number, stride: number): number[] => {
      const k: number[] = [];
      for (let j = 1; j < count - 1; j++) {
        const a = point(points, first + (j - 1) * stride);
        const b = point(points, first + j * stride);
        const c = point(points, first + (j + 1) * stride);
        const ab = sub(b, a);
        const ac = sub(c, a);
        const cross: P3 = [ab[1] * ac[2] - ab[2] * ac[1], ab[2] * ac[0] - ab[0] * ac[2], ab[0] * ac[1] - ab[1] * ac[0]];
        k.push((2 * length(cross)) / (length(ab) * length(sub(c, b)) * length(ac)));
      }
      return k;
    };
    const points = 33;
    const key = sampleKeyStrand(arc, points, 1, [0, 0, 1], null);
    const keyCurvature = curvatures(key.positions, 0, points, 4);
    const meanKey = keyCurvature.reduce((s, v) => s + v, 0) / keyCurvature.length;
    const roots: P3[] = Array.from({ length: 40 }, (_, m) => [0.001 * Math.cos(m), 0, 0.001 * Math.sin(m)]);
    // How far a member's bending departs from the key strand's, relative to the key's mean curvature.
    const departure = (distribution: MemberParams['distribution']): number => {
      const out = generate(key, roots, { maxOffset: 0.004, lengthVariation: 0, distribution }, points);
      let total = 0;
      roots.forEach((_, m) => {
        const k = curvatures(out, m * points, points, 1);
        total += k.reduce((s, v, j) => s + Math.abs(v - keyCurvature[j]!), 0) / k.length / meanKey;
      });
      return total / roots.length;
    };
    const ours = departure('linear-offset');
    const theirs = departure('choe-ko');
    expect(ours).toBeLessThan(0.1);
    expect(theirs).toBeGreaterThan(3 * ours);
  });

  it('are byte-identical for the same seed and roots', () => {
    const key = sampleKeyStrand(arc, POINTS, 1, [0, 0, 1], null);
    const roots: P3[] = [[0, 0, 0], [0.001, 0, 0]];
    for (const distribution of ['linear-offset', 'choe-ko'] as const) {
      const params: MemberParams = { maxOffset: 0.005, lengthVariation: 0.2, distribution };
      expect(generate(key, roots, params)).toEqual(generate(key, roots, params));
    }
  });
});

describe('member strands and the head', () => {
  let head: HeadMesh;
  beforeAll(() => {
    head = buildMannequinHead();
  });

  it('never go inside the head, even when the key strand does', () => {
    // A key strand from the crown straight through the skull and out of the chin.
    const through: P3[] = [[0, 0.125, 0], [0, 0.06, 0.02], [0, -0.02, 0.04], [0, -0.14, 0.05]];
    const key = sampleKeyStrand(through, 33, 1, [0, 1, 0], head.distance);
    const roots: P3[] = Array.from({ length: 50 }, (_, m) => [0.003 * Math.cos(m), 0.125, 0.003 * Math.sin(m)]);
    const out = new Float32Array(roots.length * 33 * 3);
    generateMembers(key, Float32Array.from(roots.flat()), Uint32Array.from(roots.map((_, i) => i)), { maxOffset: 0.004, lengthVariation: 0.1, distribution: 'linear-offset' }, 33, 1, head.distance, out);
    let worst = Infinity;
    let onMargin = 0;
    for (let p = 0; p < out.length / 3; p++) {
      const [x, y, z] = point(out, p);
      worst = Math.min(worst, mannequinSdf(x, y, z));
      if (p % 33 !== 0 && distanceAt(head.distance, x, y, z) >= SKIN_MARGIN * 0.99) onMargin++;
    }
    // Roots lie on the skin (to the mesh's accuracy); nothing is inside.
    expect(worst).toBeGreaterThan(-1e-4);
    // Points the key strand drove inside came out onto the margin, not to the root.
    expect(onMargin / (50 * 32)).toBeGreaterThan(0.9);
  });
});
