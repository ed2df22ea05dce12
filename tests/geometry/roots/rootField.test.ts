import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../../src/geometry/head/mannequin';
import { MIN_ROOT_DISTANCE_FACTOR, rootCounts, sampleRootField, type RootField } from '../../../src/geometry/roots/rootField';
import { partitionScalp } from '../../../src/model/presets/partitionScalp';

const PER_CM2 = 1e4; // strands per cm² → per m²
let head: HeadMesh;
let density: Float64Array;
let field: RootField;

beforeAll(() => {
  head = buildMannequinHead();
  density = new Float64Array(head.indices.length / 3);
  for (const t of head.scalpTriangles) density[t] = 120 * PER_CM2;
  field = sampleRootField(head, density, 7);
});

function rootsOf(f: RootField, t: number): number[] {
  return Array.from({ length: f.counts[t]! }, (_, i) => f.start[t]! + i);
}

/** Every root's xyz, triangle after triangle. */
function rootPositions(f: RootField): Float32Array {
  const out = new Float32Array(f.count * 3);
  let n = 0;
  for (let t = 0; t < f.counts.length; t++) for (const r of rootsOf(f, t)) out.set(f.positions.subarray(r * 3, r * 3 + 3), 3 * n++);
  return out;
}

/**
 * The nearest other root of every root: the closest pair's distance, and the
 * median of nearest distances over the local mean spacing (`spacing` of the
 * root's triangle), over the roots on triangles `among` picks (all of them
 * unless given).
 */
function neighbours(f: RootField, spacing: (t: number) => number, among: (t: number) => boolean = () => true): { closest: number; medianRatio: number } {
  const positions = rootPositions(f);
  const triangleOf = new Uint32Array(f.count);
  for (let t = 0, n = 0; t < f.counts.length; t++) for (let j = 0; j < f.counts[t]!; j++) triangleOf[n++] = t;
  let cell = 0;
  for (const t of head.scalpTriangles) cell = Math.max(cell, spacing(t));
  const grid = new Map<string, number[]>();
  const key = (x: number, y: number, z: number) => `${Math.floor(x / cell)},${Math.floor(y / cell)},${Math.floor(z / cell)}`;
  for (let r = 0; r < f.count; r++) {
    const k = key(positions[r * 3]!, positions[r * 3 + 1]!, positions[r * 3 + 2]!);
    (grid.get(k) ?? grid.set(k, []).get(k)!).push(r);
  }
  let closest = Infinity;
  const ratios: number[] = [];
  for (let r = 0; r < f.count; r++) {
    const [x, y, z] = [positions[r * 3]!, positions[r * 3 + 1]!, positions[r * 3 + 2]!];
    const [ix, iy, iz] = [Math.floor(x / cell), Math.floor(y / cell), Math.floor(z / cell)];
    let best = Infinity;
    for (let dx = -1; dx <= 1; dx++)
      for (let dy = -1; dy <= 1; dy++)
        for (let dz = -1; dz <= 1; dz++)
          for (const q of grid.get(`${ix + dx},${iy + dy},${iz + dz}`) ?? []) {
            if (q === r) continue;
            best = Math.min(best, Math.hypot(positions[q * 3]! - x, positions[q * 3 + 1]! - y, positions[q * 3 + 2]! - z));
          }
    closest = Math.min(closest, best);
    if (among(triangleOf[r]!)) ratios.push(best / spacing(triangleOf[r]!));
  }
  ratios.sort((a, b) => a - b);
  return { closest, medianRatio: ratios[Math.floor(ratios.length / 2)]! };
}

describe('the root field', () => {
  it('puts every root on its own triangle', () => {
    let worstPlane = 0;
    let worstInside = 0;
    for (const t of head.scalpTriangles) {
      const corner = (k: number) => Array.from(head.positions.subarray(head.indices[t * 3 + k]! * 3, head.indices[t * 3 + k]! * 3 + 3));
      const [a, b, c] = [corner(0), corner(1), corner(2)];
      const ab = a.map((v, i) => b[i]! - v);
      const ac = a.map((v, i) => c[i]! - v);
      const normal = [ab[1]! * ac[2]! - ab[2]! * ac[1]!, ab[2]! * ac[0]! - ab[0]! * ac[2]!, ab[0]! * ac[1]! - ab[1]! * ac[0]!];
      const area2 = normal[0]! ** 2 + normal[1]! ** 2 + normal[2]! ** 2;
      for (const r of rootsOf(field, t)) {
        const ap = [0, 1, 2].map((i) => field.positions[r * 3 + i]! - a[i]!);
        // Distance from the triangle's plane (float32 rounding only) …
        worstPlane = Math.max(worstPlane, Math.abs(ap[0]! * normal[0]! + ap[1]! * normal[1]! + ap[2]! * normal[2]!) / Math.sqrt(area2));
        // … and barycentric coordinates within [0, 1].
        const cross = (u: number[], v: number[]) => [u[1]! * v[2]! - u[2]! * v[1]!, u[2]! * v[0]! - u[0]! * v[2]!, u[0]! * v[1]! - u[1]! * v[0]!];
        const dot = (u: number[], v: number[]) => u[0]! * v[0]! + u[1]! * v[1]! + u[2]! * v[2]!;
        const beta = dot(cross(ap, ac), normal) / area2;
        const gamma = dot(cross(ab, ap), normal) / area2;
        worstInside = Math.max(worstInside, -beta, -gamma, beta + gamma - 1);
      }
    }
    expect(worstPlane).toBeLessThan(1e-7); // 0.1 µm
    expect(worstInside).toBeLessThan(1e-4);
    // Off the scalp, nothing grows.
    for (let t = 0; t < head.indices.length / 3; t++) if (!head.scalpMask[t]) expect(field.counts[t]).toBe(0);
  });

  it('grows density × area roots: within one per triangle, without bias over runs and the scalp', () => {
    const counts = rootCounts(head, density);
    let expected = 0;
    for (const t of head.scalpTriangles) {
      const exact = density[t]! * head.topology.areas[t]!;
      expect(field.counts[t]).toBe(counts[t]);
      expect(Math.abs(counts[t]! - exact)).toBeLessThan(1);
      expected += exact;
    }
    expect(Math.abs(field.count - expected) / expected).toBeLessThan(0.001);
    // Each triangle rounds by itself (so a density edit recounts only its own
    // triangles): a run's rounding errors add up like a random walk of
    // σ ≈ √(n/12) roots, not within one root as error diffusion would keep
    // them. 5,000 triangles: σ ≈ 20 of about 19,000 roots; allow 4σ.
    let run = 0;
    let runExpected = 0;
    for (const t of head.scalpTriangles.subarray(1000, 6000)) {
      run += counts[t]!;
      runExpected += density[t]! * head.topology.areas[t]!;
    }
    expect(Math.abs(run - runExpected)).toBeLessThanOrEqual(4 * Math.sqrt(5000 / 12));
  });

  it('keeps every pair of roots at least the minimum distance apart, as blue noise', () => {
    const spacing = 1 / Math.sqrt(120 * PER_CM2);
    const { closest, medianRatio } = neighbours(field, () => spacing);
    expect(closest).toBeGreaterThanOrEqual(MIN_ROOT_DISTANCE_FACTOR * spacing);
    // Blue noise: typical neighbours near the mean spacing, not clumped.
    expect(medianRatio).toBeGreaterThan(0.65);
  });

  it('keeps them so across the border of a painted region (80 and 200/cm² either side of x = 0)', () => {
    const painted = new Float64Array(density.length);
    const rightSide = (t: number) => head.positions[head.indices[t * 3]! * 3]! > 0;
    for (const t of head.scalpTriangles) painted[t] = (rightSide(t) ? 200 : 80) * PER_CM2;
    const split = sampleRootField(head, painted, 7);
    // No pair closer than the denser side allows (the tightest anywhere) …
    const spacing = (t: number) => 1 / Math.sqrt(painted[t]!);
    const { closest, medianRatio } = neighbours(split, spacing);
    expect(closest).toBeGreaterThanOrEqual(MIN_ROOT_DISTANCE_FACTOR / Math.sqrt(200 * PER_CM2));
    expect(medianRatio).toBeGreaterThan(0.65);
    // … and blue noise right at the border, on either side: the denser side's
    // extra points were placed around points of the sparser side's that it
    // does not use, which packs them a little (median ≈ 0.74 there, 0.76 away).
    const atBorder = (t: number) => Math.abs(head.positions[head.indices[t * 3]! * 3]!) < 0.003;
    for (const side of [true, false]) expect(neighbours(split, spacing, (t) => atBorder(t) && rightSide(t) === side).medianRatio).toBeGreaterThan(0.65);
    // … and in count: each side grows its own density × area.
    for (const side of [true, false]) {
      const triangles = Array.from(head.scalpTriangles).filter((t) => rightSide(t) === side);
      const expected = triangles.reduce((s, t) => s + painted[t]! * head.topology.areas[t]!, 0);
      const grown = triangles.reduce((s, t) => s + split.counts[t]!, 0);
      expect(Math.abs(grown / expected - 1)).toBeLessThan(0.002);
    }
  });

  it('covers the whole scalp evenly: strands per equal-area patch within ±20 % of the mean', () => {
    // Cut the scalp into runs of consecutive (Hilbert-ordered) triangles of equal area.
    const patchArea = 4e-4; // 4 cm²: about 480 roots
    const patches: Array<{ area: number; roots: number }> = [];
    let area = 0;
    let roots = 0;
    for (const t of head.scalpTriangles) {
      area += head.topology.areas[t]!;
      roots += field.counts[t]!;
      if (area >= patchArea) {
        patches.push({ area, roots });
        area = 0;
        roots = 0;
      }
    }
    const mean = patches.reduce((s, p) => s + p.roots / p.area, 0) / patches.length;
    for (const p of patches) expect(Math.abs(p.roots / p.area / mean - 1)).toBeLessThan(0.2);
    // Geodesic patches (how wisps are made) too.
    const wisps = partitionScalp(head, 60);
    for (const triangles of wisps) {
      const a = triangles.reduce((s, t) => s + head.topology.areas[t]!, 0);
      const n = triangles.reduce((s, t) => s + field.counts[t]!, 0);
      expect(Math.abs(n / a / mean - 1)).toBeLessThan(0.2);
    }
  });

  it('follows the density map', () => {
    const painted = Float64Array.from(density);
    const crown = head.scalpTriangles.subarray(0, 2000);
    for (const t of crown) painted[t] = 240 * PER_CM2;
    const denser = sampleRootField(head, painted, 7);
    const count = (f: RootField) => Array.from(crown).reduce((s, t) => s + f.counts[t]!, 0);
    expect(count(denser) / count(field)).toBeCloseTo(2, 1);
  });

  it('is the same for the same seed and different for another, with the same counts', () => {
    const again = sampleRootField(head, density, 7);
    expect(again.positions).toEqual(field.positions);
    const other = sampleRootField(head, density, 8);
    expect(other.counts).toEqual(field.counts);
    expect(other.positions).not.toEqual(field.positions);
  });

  it('gives each root a unit normal pointing out of the head', () => {
    for (let r = 0; r < field.positions.length / 3; r += 13) {
      const n = [field.normals[r * 3]!, field.normals[r * 3 + 1]!, field.normals[r * 3 + 2]!];
      expect(Math.hypot(...n)).toBeCloseTo(1, 5);
      const p = [field.positions[r * 3]!, field.positions[r * 3 + 1]!, field.positions[r * 3 + 2]!];
      // The head's centre is inside; the normal points away from it.
      expect(n[0]! * p[0]! + n[1]! * (p[1]! - 0.02) + n[2]! * (p[2]! + 0.01)).toBeGreaterThan(0);
    }
  });
});
