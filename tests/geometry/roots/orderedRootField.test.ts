import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../../src/geometry/head/mannequin';
import { levelDensity, levelFor, OrderedRootField, rootId } from '../../../src/geometry/roots/orderedRootField';
import { rootCount, rootCounts, rootDither } from '../../../src/geometry/roots/rootCount';
import { rootFieldView, sampleRootField, type RootField } from '../../../src/geometry/roots/rootField';

const PER_CM2 = 1e4; // strands per cm² → per m²
let head: HeadMesh;
let uniform: Float64Array;

beforeAll(() => {
  head = buildMannequinHead();
  uniform = new Float64Array(head.indices.length / 3);
  for (const t of head.scalpTriangles) uniform[t] = 120 * PER_CM2;
});

/** The bytes of triangle t's roots (positions and normals) in a field view. */
function rootBytes(f: RootField, t: number): Buffer {
  const from = f.start[t]! * 3;
  const to = (f.start[t]! + f.counts[t]!) * 3;
  return Buffer.concat([Buffer.from(f.positions.slice(from, to).buffer), Buffer.from(f.normals.slice(from, to).buffer)]);
}

function bytes(a: Float32Array | Uint32Array): Buffer {
  return Buffer.from(a.buffer, a.byteOffset, a.byteLength);
}

describe('the ordered root field', () => {
  it('is the same whether built at once or level by level: extending never moves a point', () => {
    const once = new OrderedRootField(head, 3);
    once.extendTo(14);
    const stepwise = new OrderedRootField(head, 3);
    stepwise.extendTo(5);
    const early = { start: stepwise.start, positions: stepwise.positions };
    stepwise.extendTo(9);
    stepwise.extendTo(14);
    expect(stepwise.levels).toBe(14);
    expect(bytes(stepwise.start).equals(bytes(once.start))).toBe(true);
    expect(bytes(stepwise.positions).equals(bytes(once.positions))).toBe(true);
    expect(bytes(stepwise.normals).equals(bytes(once.normals))).toBe(true);
    // The points of the first five levels are the first points of each triangle's list.
    for (const t of head.scalpTriangles.subarray(0, 3000)) {
      const n = early.start[t + 1]! - early.start[t]!;
      expect(n).toBe(rootCount(levelDensity(5), head.topology.areas[t]!, rootDither(t)));
      const a = early.positions.subarray(early.start[t]! * 3, (early.start[t]! + n) * 3);
      const b = once.positions.subarray(once.start[t]! * 3, (once.start[t]! + n) * 3);
      expect(bytes(a).equals(bytes(b))).toBe(true);
    }
  });

  it('holds n_t(ρ_ℓ) points per triangle after ℓ levels, so any density up to ρ_ℓ is a prefix', () => {
    const field = new OrderedRootField(head, 3);
    field.extendTo(levelFor(120 * PER_CM2));
    expect(field.levels).toBe(12);
    const counts = rootCounts(head, uniform);
    for (const t of head.scalpTriangles) {
      const held = field.start[t + 1]! - field.start[t]!;
      expect(held).toBe(rootCount(levelDensity(12), head.topology.areas[t]!, rootDither(t)));
      expect(counts[t]).toBeLessThanOrEqual(held);
    }
    // Covering what it holds samples nothing; asking for more extends it, with headroom.
    expect(field.cover(head.scalpTriangles, counts, uniform)).toBe(false);
    const denser = Float64Array.from(uniform);
    const t = Array.from(head.scalpTriangles).find((s) => rootCount(125 * PER_CM2, head.topology.areas[s]!, rootDither(s)) > counts[s]!)!;
    denser[t] = 125 * PER_CM2;
    expect(field.cover([t], rootCounts(head, denser), denser)).toBe(true);
    expect(field.levels).toBe(13 + 2); // the level asked for, and two more
    expect(field.start[t + 1]! - field.start[t]!).toBeGreaterThanOrEqual(rootCounts(head, denser)[t]!);
  });

  it('finds the lowest level at or above a density', () => {
    expect(levelFor(0)).toBe(0);
    expect(levelFor(1)).toBe(1);
    expect(levelFor(120 * PER_CM2)).toBe(12);
    expect(levelFor(120.5 * PER_CM2)).toBe(13);
    for (const d of [3.3, 47.1, 150, 999.9]) {
      const level = levelFor(d * PER_CM2);
      expect(levelDensity(level)).toBeGreaterThanOrEqual(d * PER_CM2);
      expect(levelDensity(level - 1)).toBeLessThan(d * PER_CM2);
    }
  });

  it.each([
    ['lowered to', 40],
    ['raised to', 180],
    ['raised above anything sampled so far, to', 420],
  ])('leaves every other triangle’s roots bit-identical when some triangles’ density is %s %d/cm²', (_, painted) => {
    // One field, as the generator keeps it: counted for the old map, then for the new one.
    const field = new OrderedRootField(head, 11);
    const oldCounts = rootCounts(head, uniform);
    field.cover(head.scalpTriangles, oldCounts, uniform);
    const levels = field.levels;
    const before = rootFieldView(field, oldCounts);
    const density = Float64Array.from(uniform);
    // A brush-sized patch (about 40 triangles, Hilbert-consecutive) and a few scattered triangles.
    const changed = new Set([...head.scalpTriangles.subarray(8000, 8040), ...[300, 4100, 17000].map((i) => head.scalpTriangles[i]!)]);
    for (const t of changed) density[t] = painted * PER_CM2;
    const newCounts = rootCounts(head, density);
    field.cover(head.scalpTriangles, newCounts, density);
    expect(field.levels > levels).toBe(painted * PER_CM2 > levelDensity(levels));
    const after = rootFieldView(field, newCounts);
    // The same as a field sampled for the new map from scratch.
    const fresh = sampleRootField(head, density, 11);
    for (const t of head.scalpTriangles) expect(rootBytes(after, t).equals(rootBytes(fresh, t))).toBe(true);
    let recounted = 0;
    for (const t of head.scalpTriangles) {
      if (changed.has(t)) {
        expect(after.counts[t]).toBe(rootCount(painted * PER_CM2, head.topology.areas[t]!, rootDither(t)));
        if (after.counts[t] !== before.counts[t]) recounted++;
        // The triangle's roots at the lower density are the first of those at the higher one.
        const shorter = before.counts[t]! < after.counts[t]! ? before : after;
        const n = shorter.counts[t]!;
        const a = before.positions.subarray(before.start[t]! * 3, (before.start[t]! + n) * 3);
        const b = after.positions.subarray(after.start[t]! * 3, (after.start[t]! + n) * 3);
        expect(bytes(a).equals(bytes(b))).toBe(true);
      } else {
        expect(after.counts[t]).toBe(before.counts[t]);
        expect(rootBytes(after, t).equals(rootBytes(before, t))).toBe(true);
      }
    }
    expect(recounted).toBeGreaterThan(changed.size / 2);
  });

  it('names each root by its triangle and index alone, uniquely', () => {
    const ids = new Set<number>();
    for (const t of head.scalpTriangles) for (let j = 0; j < 16; j++) ids.add(rootId(t, j));
    expect(ids.size).toBe(head.scalpTriangles.length * 16);
    expect(rootId(4_194_303, 1023)).toBe(0xffffffff);
  });
});
