/**
 * What the scalp tools need to know about a triangle mesh: which triangle
 * lies across each edge, how large each triangle is and where its centre is.
 * Pure typed-array code: it runs in Node, in the worker and on the main thread.
 */

export interface TriangleTopology {
  /** Per triangle, three entries: the triangle across edge (v0 v1), (v1 v2), (v2 v0); −1 where open or non-manifold. */
  readonly adjacency: Int32Array;
  /** Per triangle area, m². */
  readonly areas: Float64Array;
  /** Per triangle centroid xyz, metres. */
  readonly centroids: Float64Array;
}

/** Key of the undirected edge between vertices a and b (a, b < 2^26). */
function edgeKey(a: number, b: number): number {
  return a < b ? a * 67108864 + b : b * 67108864 + a;
}

/**
 * Triangle t's (b − a) × (c − a) into `out`: its normal, as long as twice its
 * area, counter-clockwise corners seen from outside.
 */
export function triangleCross(positions: ArrayLike<number>, indices: ArrayLike<number>, t: number, out: number[] | Float64Array): void {
  const a = indices[t * 3]! * 3;
  const b = indices[t * 3 + 1]! * 3;
  const c = indices[t * 3 + 2]! * 3;
  const abx = positions[b]! - positions[a]!;
  const aby = positions[b + 1]! - positions[a + 1]!;
  const abz = positions[b + 2]! - positions[a + 2]!;
  const acx = positions[c]! - positions[a]!;
  const acy = positions[c + 1]! - positions[a + 1]!;
  const acz = positions[c + 2]! - positions[a + 2]!;
  out[0] = aby * acz - abz * acy;
  out[1] = abz * acx - abx * acz;
  out[2] = abx * acy - aby * acx;
}

/** Centroid xyz of every triangle. */
export function triangleCentroids(positions: ArrayLike<number>, indices: ArrayLike<number>): Float64Array {
  const triangleCount = indices.length / 3;
  const centroids = new Float64Array(triangleCount * 3);
  for (let t = 0; t < triangleCount; t++) {
    const a = indices[t * 3]! * 3;
    const b = indices[t * 3 + 1]! * 3;
    const c = indices[t * 3 + 2]! * 3;
    for (let k = 0; k < 3; k++) centroids[t * 3 + k] = (positions[a + k]! + positions[b + k]! + positions[c + k]!) / 3;
  }
  return centroids;
}

export function computeTriangleTopology(positions: ArrayLike<number>, indices: ArrayLike<number>): TriangleTopology {
  const triangleCount = indices.length / 3;
  const areas = new Float64Array(triangleCount);
  const centroids = triangleCentroids(positions, indices);
  const n = new Float64Array(3);
  for (let t = 0; t < triangleCount; t++) {
    triangleCross(positions, indices, t, n);
    areas[t] = 0.5 * Math.sqrt(n[0]! * n[0]! + n[1]! * n[1]! + n[2]! * n[2]!);
  }

  const adjacency = findEdgeNeighbours(indices, triangleCount);
  return { adjacency, areas, centroids };
}

/**
 * For every triangle edge (a → b), the triangle holding the opposite edge
 * (b → a); −1 where there is none or more than one. Uses a vertex → triangle
 * index rather than a hash map of edges: typed arrays only, and several
 * times faster on 50k triangles.
 */
function findEdgeNeighbours(indices: ArrayLike<number>, triangleCount: number): Int32Array {
  let vertexCount = 0;
  for (let i = 0; i < indices.length; i++) vertexCount = Math.max(vertexCount, indices[i]! + 1);
  const start = new Uint32Array(vertexCount + 1);
  for (let i = 0; i < indices.length; i++) start[indices[i]! + 1]!++;
  for (let v = 0; v < vertexCount; v++) start[v + 1]! += start[v]!;
  const fill = start.slice(0, vertexCount);
  const around = new Uint32Array(indices.length);
  for (let i = 0; i < indices.length; i++) around[fill[indices[i]!]!++] = Math.floor(i / 3);

  const adjacency = new Int32Array(triangleCount * 3).fill(-1);
  for (let t = 0; t < triangleCount; t++) {
    for (let e = 0; e < 3; e++) {
      const a = indices[t * 3 + e]!;
      const b = indices[t * 3 + ((e + 1) % 3)]!;
      let found = -1;
      let matches = 0;
      for (let k = start[b]!; k < start[b + 1]!; k++) {
        const u = around[k]!;
        if (u === t) continue;
        for (let f = 0; f < 3; f++) {
          const p = indices[u * 3 + f]!;
          const q = indices[u * 3 + ((f + 1) % 3)]!;
          if ((p === b && q === a) || (p === a && q === b)) {
            found = u;
            matches++;
          }
        }
      }
      adjacency[t * 3 + e] = matches === 1 ? found : -1;
    }
  }
  return adjacency;
}

export interface ManifoldReport {
  /** Undirected edges used by a number of triangles other than two. */
  readonly badEdges: number;
  /** Directed edges used twice: neighbours wound inconsistently. */
  readonly flippedEdges: number;
  /** Vertices whose triangles do not form one closed fan. */
  readonly pinchedVertices: number;
  readonly vertexCount: number;
  readonly edgeCount: number;
  readonly triangleCount: number;
  /** V − E + F: 2 for a closed surface of genus 0. */
  readonly eulerCharacteristic: number;
}

/** Checks that a mesh is a closed, consistently oriented 2-manifold. */
export function checkManifold(vertexCount: number, indices: ArrayLike<number>): ManifoldReport {
  const triangleCount = indices.length / 3;
  const undirected = new Map<number, number>();
  const directed = new Set<string>();
  let flippedEdges = 0;
  // Per vertex, the "next" vertex of each fan wedge, to walk the fan.
  const wedges: Array<Map<number, number>> = Array.from({ length: vertexCount }, () => new Map());
  let pinchedVertices = 0;
  for (let t = 0; t < triangleCount; t++) {
    for (let e = 0; e < 3; e++) {
      const a = indices[t * 3 + e]!;
      const b = indices[t * 3 + ((e + 1) % 3)]!;
      const c = indices[t * 3 + ((e + 2) % 3)]!;
      const key = edgeKey(a, b);
      undirected.set(key, (undirected.get(key) ?? 0) + 1);
      const dkey = `${a},${b}`;
      if (directed.has(dkey)) flippedEdges++;
      directed.add(dkey);
      wedges[a]!.set(b, c);
    }
  }
  let badEdges = 0;
  for (const n of undirected.values()) if (n !== 2) badEdges++;
  for (let v = 0; v < vertexCount; v++) {
    const fan = wedges[v]!;
    if (fan.size === 0) continue;
    // Walk from one wedge around the vertex; a manifold vertex visits every wedge once.
    const start = fan.keys().next().value as number;
    let at = start;
    let steps = 0;
    do {
      const nextVertex = fan.get(at);
      if (nextVertex === undefined) break;
      at = nextVertex;
      steps++;
    } while (at !== start && steps <= fan.size);
    if (at !== start || steps !== fan.size) pinchedVertices++;
  }
  const edgeCount = undirected.size;
  return {
    badEdges,
    flippedEdges,
    pinchedVertices,
    vertexCount,
    edgeCount,
    triangleCount,
    eulerCharacteristic: vertexCount - edgeCount + triangleCount,
  };
}
