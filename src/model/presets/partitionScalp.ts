import type { HeadMesh } from '../../geometry/head/HeadMesh';

/**
 * Splits the scalp into `count` patches of about equal area, each grown
 * from a seed triangle over triangle adjacency (a geodesic Voronoi
 * partition). Seeds are spread by farthest-point sampling; each patch lists
 * its seed first (the anchor of its key strand, near the patch's middle),
 * then its other triangles in ascending order.
 *
 * On a head with a mirror map the right half is split and the left half is
 * its mirror image, so no patch straddles the midline: a parting is clean.
 */
export function partitionScalp(head: HeadMesh, count: number): number[][] {
  const { centroids } = head.topology;
  const mirrored = head.scalpTriangles.every((t) => head.mirror[t]! >= 0);
  if (!mirrored) return partitionTriangles(head, Array.from(head.scalpTriangles), count);
  const right = Array.from(head.scalpTriangles).filter((t) => centroids[t * 3]! > 0);
  const rightPatches = partitionTriangles(head, right, Math.ceil(count / 2));
  const leftPatches = rightPatches.map(([seed, ...rest]) => [
    head.mirror[seed!]!,
    ...rest.map((t) => head.mirror[t]!).sort((a, b) => a - b),
  ]);
  return [...rightPatches, ...leftPatches];
}

/** The geodesic Voronoi partition of `triangles` (a subset of the scalp) into `count` patches. */
function partitionTriangles(head: HeadMesh, triangles: readonly number[], count: number): number[][] {
  const { centroids, adjacency } = head.topology;
  const scalp = triangles;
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
