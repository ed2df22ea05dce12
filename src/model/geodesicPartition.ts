import type { HeadMesh } from '../geometry/head/HeadMesh';
import { LIMITS } from './limits';

/**
 * The geodesic Voronoi partition of `triangles` (a subset of the scalp)
 * into `count` patches (at most one per triangle): farthest-point seeds
 * from the highest triangle, then each triangle joins the seed nearest it
 * over adjacency within the subset. Each patch lists its seed first, then
 * the rest ascending. Triangles no seed can reach over the subset (another
 * piece of it) are left out: partitionRegion splits a subset into its
 * pieces first.
 */
export function partitionTriangles(head: HeadMesh, triangles: readonly number[], count: number): number[][] {
  const { centroids, adjacency } = head.topology;
  const scalp = triangles;
  count = Math.min(count, triangles.length);
  if (count < 1) return [];
  const member = new Uint8Array(head.indices.length / 3);
  for (const t of triangles) member[t] = 1;
  const distanceTo = (a: number, b: number): number =>
    Math.hypot(centroids[a * 3]! - centroids[b * 3]!, centroids[a * 3 + 1]! - centroids[b * 3 + 1]!, centroids[a * 3 + 2]! - centroids[b * 3 + 2]!);

  // Farthest-point seeds, starting from the crown (the highest scalp triangle).
  let first = scalp[0]!;
  for (const t of scalp) if (centroids[t * 3 + 1]! > centroids[first * 3 + 1]!) first = t;
  const seeds = [first];
  const nearest = new Float64Array(head.indices.length / 3).fill(Infinity);
  for (let s = 1; s < count; s++) {
    const last = seeds[seeds.length - 1]!;
    let farthest = -1;
    let farthestDistance = -1;
    for (const t of scalp) {
      nearest[t] = Math.min(nearest[t]!, distanceTo(t, last));
      if (nearest[t]! > farthestDistance) {
        farthestDistance = nearest[t]!;
        farthest = t;
      }
    }
    seeds.push(farthest);
  }

  // Multi-source Dijkstra over scalp adjacency: each triangle joins its nearest seed.
  const owner = new Int32Array(head.indices.length / 3).fill(-1);
  const best = new Float64Array(head.indices.length / 3).fill(Infinity);
  const heap = new MinHeap();
  seeds.forEach((t, i) => {
    best[t] = 0;
    owner[t] = i;
    heap.push(0, t);
  });
  while (heap.size > 0) {
    const [d, t] = heap.pop();
    if (d > best[t]!) continue;
    for (let e = 0; e < 3; e++) {
      const n = adjacency[t * 3 + e]!;
      if (n < 0 || !member[n]) continue;
      const nd = d + distanceTo(t, n);
      if (nd < best[n]!) {
        best[n] = nd;
        owner[n] = owner[t]!;
        heap.push(nd, n);
      }
    }
  }
  const patches: number[][] = seeds.map((seed) => [seed]);
  for (const t of scalp) {
    const o = owner[t]!;
    if (o >= 0 && t !== seeds[o]) patches[o]!.push(t);
  }
  return patches.map(([seed, ...rest]) => [seed!, ...rest.sort((a, b) => a - b)]);
}

/** A binary min-heap of (priority, value) pairs. */
class MinHeap {
  private readonly priorities: number[] = [];
  private readonly values: number[] = [];

  get size(): number {
    return this.values.length;
  }

  push(priority: number, value: number): void {
    this.priorities.push(priority);
    this.values.push(value);
    let i = this.values.length - 1;
    while (i > 0) {
      const parent = (i - 1) >> 1;
      if (this.priorities[parent]! <= this.priorities[i]!) break;
      this.swap(i, parent);
      i = parent;
    }
  }

  pop(): [number, number] {
    const top: [number, number] = [this.priorities[0]!, this.values[0]!];
    const lastPriority = this.priorities.pop()!;
    const lastValue = this.values.pop()!;
    if (this.values.length > 0) {
      this.priorities[0] = lastPriority;
      this.values[0] = lastValue;
      let i = 0;
      for (;;) {
        const l = i * 2 + 1;
        const r = l + 1;
        let smallest = i;
        if (l < this.values.length && this.priorities[l]! < this.priorities[smallest]!) smallest = l;
        if (r < this.values.length && this.priorities[r]! < this.priorities[smallest]!) smallest = r;
        if (smallest === i) break;
        this.swap(i, smallest);
        i = smallest;
      }
    }
    return top;
  }

  private swap(a: number, b: number): void {
    [this.priorities[a], this.priorities[b]] = [this.priorities[b]!, this.priorities[a]!];
    [this.values[a], this.values[b]] = [this.values[b]!, this.values[a]!];
  }
}

/** A region of scalp cut into wisp-sized patches (partitionRegion). */
export interface RegionPartition {
  /** Each patch: its seed (the anchor) first, then the rest ascending. */
  readonly patches: number[][];
  /** Per patch, the index of the patch it is the mirror image of, or −1. */
  readonly mirrorOf: number[];
}

/**
 * Cuts `triangles` (scalp triangles, in any order) into patches of about
 * `patchArea` m² each: every connected piece of the region is partitioned
 * on its own (partitionTriangles), into round(area / patchArea) patches and
 * at least one, so every triangle lands in exactly one patch. Where the
 * head has a mirror map and the region is its own mirror image, the half
 * at x > 0 is partitioned and the other half is its mirror image (each
 * mirror patch follows its source), so no patch straddles the midline.
 */
export function partitionRegion(head: HeadMesh, triangles: readonly number[], patchArea: number): RegionPartition {
  const region = [...new Set(triangles)].sort((a, b) => a - b);
  if (!isSymmetric(head, region)) {
    const patches = pieces(head, region).flatMap((piece) => partitionTriangles(head, piece, patchCount(head, piece, patchArea)));
    return { patches, mirrorOf: patches.map(() => -1) };
  }
  const { centroids } = head.topology;
  const right = region.filter((t) => centroids[t * 3]! > 0);
  const patches: number[][] = [];
  const mirrorOf: number[] = [];
  for (const piece of pieces(head, right)) {
    for (const [seed, ...rest] of partitionTriangles(head, piece, patchCount(head, piece, patchArea))) {
      patches.push([seed!, ...rest], [head.mirror[seed!]!, ...rest.map((t) => head.mirror[t]!).sort((a, b) => a - b)]);
      mirrorOf.push(-1, patches.length - 2);
    }
  }
  return { patches, mirrorOf };
}

/** Whether every triangle of `region` has a mirror image in it on the other side of x = 0. */
function isSymmetric(head: HeadMesh, region: readonly number[]): boolean {
  if (region.length === 0) return false;
  const { centroids } = head.topology;
  const member = new Set(region);
  return region.every((t) => {
    const m = head.mirror[t]!;
    return m >= 0 && m !== t && member.has(m) && centroids[t * 3]! !== 0 && centroids[t * 3]! > 0 !== centroids[m * 3]! > 0;
  });
}

/** The connected pieces of `region` (ascending triangle indices) over triangle adjacency, each in the order found from its smallest index. */
function pieces(head: HeadMesh, region: readonly number[]): number[][] {
  const { adjacency } = head.topology;
  // 1: in the region, not yet in a piece; 2: placed.
  const state = new Uint8Array(head.indices.length / 3);
  for (const t of region) state[t] = 1;
  const out: number[][] = [];
  for (const start of region) {
    if (state[start] !== 1) continue;
    state[start] = 2;
    const piece = [start];
    for (let i = 0; i < piece.length; i++) {
      const t = piece[i]!;
      for (let e = 0; e < 3; e++) {
        const n = adjacency[t * 3 + e]!;
        if (n >= 0 && state[n] === 1) {
          state[n] = 2;
          piece.push(n);
        }
      }
    }
    out.push(piece.sort((a, b) => a - b));
  }
  return out;
}

/** Patches for one piece: round(area / patchArea), at least one, and no patch over LIMITS' triangles per wisp. */
function patchCount(head: HeadMesh, piece: readonly number[], patchArea: number): number {
  let area = 0;
  for (const t of piece) area += head.topology.areas[t]!;
  return Math.max(1, Math.round(area / patchArea), Math.ceil(piece.length / LIMITS.trianglesPerWisp));
}
