/**
 * Removes the slivers surface nets leaves along curves where the surface
 * normal turns through a grid plane: there two cell vertices can land a
 * fraction of a cell apart, and the triangles between them stay small
 * however much the mesh is relaxed. Collapsing each such short edge into
 * its midpoint (and its mirror image likewise) leaves triangles of even size.
 *
 * A collapse is made only where it keeps the mesh a closed 2-manifold (the
 * link condition) and turns no triangle over.
 */

export interface SymmetricTriangleMesh {
  /** xyz per vertex, metres. */
  positions: Float64Array;
  /** Three vertex indices per triangle; triangle t + n/2 mirrors triangle t. */
  indices: Uint32Array;
  /** For each vertex, its mirror image (itself on the plane x = 0). */
  vertexMirror: Int32Array;
}

/** Moves a point onto the surface: (x, y, z) in, the projected point out. */
export type SurfaceProjection = (point: Float64Array) => void;

/** Collapses edges shorter than `minLength` (metres) on both halves; returns a compacted mesh. */
export function collapseShortEdges(
  mesh: SymmetricTriangleMesh,
  minLength: number,
  project: SurfaceProjection,
): SymmetricTriangleMesh {
  const { positions, vertexMirror } = mesh;
  const indices = Uint32Array.from(mesh.indices);
  const triangleCount = indices.length / 3;
  const half = triangleCount / 2;
  const vertexCount = positions.length / 3;
  const alive = new Uint8Array(triangleCount).fill(1);
  const vertexAlive = new Uint8Array(vertexCount).fill(1);
  const around = new VertexTriangles(indices, vertexCount);

  const length = (a: number, b: number): number =>
    Math.hypot(positions[a * 3]! - positions[b * 3]!, positions[a * 3 + 1]! - positions[b * 3 + 1]!, positions[a * 3 + 2]! - positions[b * 3 + 2]!);

  // Candidates: edges wholly right of the plane; their mirrors follow.
  const candidates: Array<[number, number, number]> = [];
  for (let t = 0; t < half; t++) {
    for (let k = 0; k < 3; k++) {
      const a = indices[t * 3 + k]!;
      const b = indices[t * 3 + ((k + 1) % 3)]!;
      if (a > b || vertexMirror[a] === a || vertexMirror[b] === b) continue;
      const l = length(a, b);
      if (l < minLength) candidates.push([l, a, b]);
    }
  }
  candidates.sort((p, q) => p[0] - q[0]);

  const point = new Float64Array(3);
  for (const [, a, b] of candidates) {
    if (!vertexAlive[a] || !vertexAlive[b] || length(a, b) >= minLength) continue;
    const aroundB = around.of(b);
    const shared = around.of(a).filter((t) => alive[t] && aroundB.includes(t));
    if (shared.length !== 2) continue;
    if (!linkConditionHolds(a, b, shared, around, indices, alive)) continue;
    point[0] = (positions[a * 3]! + positions[b * 3]!) / 2;
    point[1] = (positions[a * 3 + 1]! + positions[b * 3 + 1]!) / 2;
    point[2] = (positions[a * 3 + 2]! + positions[b * 3 + 2]!) / 2;
    project(point);
    if (point[0]! <= 0) continue;
    if (turnsTriangleOver(a, b, point, around, indices, alive, positions)) continue;
    collapse(a, b, point, shared);
    const mirroredShared = shared.map((t) => (t < half ? t + half : t - half));
    point[0] = -point[0]!;
    collapse(vertexMirror[a]!, vertexMirror[b]!, point, mirroredShared);
  }

  function collapse(a: number, b: number, p: Float64Array, shared: number[]): void {
    for (const t of shared) alive[t] = 0;
    const merged = around.of(b).filter((t) => alive[t]);
    for (const t of around.of(a)) {
      if (!alive[t]) continue;
      for (let k = 0; k < 3; k++) if (indices[t * 3 + k] === a) indices[t * 3 + k] = b;
      merged.push(t);
    }
    around.set(b, merged);
    around.set(a, []);
    vertexAlive[a] = 0;
    positions.set(p, b * 3);
  }

  return compact(positions, indices, vertexMirror, alive, vertexAlive);
}

/**
 * The triangles around each vertex: a typed index built once, with the few
 * vertices that collapses touch kept as overrides (no array per vertex).
 */
class VertexTriangles {
  private readonly start: Uint32Array;
  private readonly list: Uint32Array;
  private readonly changed = new Map<number, number[]>();

  constructor(indices: Uint32Array, vertexCount: number) {
    this.start = new Uint32Array(vertexCount + 1);
    for (let i = 0; i < indices.length; i++) this.start[indices[i]! + 1]!++;
    for (let v = 0; v < vertexCount; v++) this.start[v + 1]! += this.start[v]!;
    const fill = this.start.slice(0, vertexCount);
    this.list = new Uint32Array(indices.length);
    for (let i = 0; i < indices.length; i++) this.list[fill[indices[i]!]!++] = Math.floor(i / 3);
  }

  of(v: number): number[] {
    return this.changed.get(v) ?? Array.from(this.list.subarray(this.start[v]!, this.start[v + 1]!));
  }

  set(v: number, triangles: number[]): void {
    this.changed.set(v, triangles);
  }
}

/** The edge (a, b) may collapse only if a and b share no neighbours but the two across it. */
function linkConditionHolds(
  a: number,
  b: number,
  shared: number[],
  around: VertexTriangles,
  indices: Uint32Array,
  alive: Uint8Array,
): boolean {
  const neighbours = (v: number): Set<number> => {
    const set = new Set<number>();
    for (const t of around.of(v)) {
      if (!alive[t]) continue;
      for (let k = 0; k < 3; k++) set.add(indices[t * 3 + k]!);
    }
    set.delete(v);
    return set;
  };
  const na = neighbours(a);
  const nb = neighbours(b);
  const opposite = new Set<number>();
  for (const t of shared) for (let k = 0; k < 3; k++) opposite.add(indices[t * 3 + k]!);
  opposite.delete(a);
  opposite.delete(b);
  let common = 0;
  for (const v of na) if (nb.has(v)) {
    if (!opposite.has(v)) return false;
    common++;
  }
  return common === 2;
}

/** Whether moving a and b to p flips or flattens any triangle that survives the collapse. */
function turnsTriangleOver(
  a: number,
  b: number,
  p: Float64Array,
  around: VertexTriangles,
  indices: Uint32Array,
  alive: Uint8Array,
  positions: Float64Array,
): boolean {
  for (const v of [a, b]) {
    for (const t of around.of(v)) {
      if (!alive[t]) continue;
      const corners = [indices[t * 3]!, indices[t * 3 + 1]!, indices[t * 3 + 2]!];
      if (corners.includes(a) && corners.includes(b)) continue;
      const before = normalOf(corners.map((c) => [positions[c * 3]!, positions[c * 3 + 1]!, positions[c * 3 + 2]!]));
      const after = normalOf(
        corners.map((c) => (c === a || c === b ? [p[0]!, p[1]!, p[2]!] : [positions[c * 3]!, positions[c * 3 + 1]!, positions[c * 3 + 2]!])),
      );
      const lb = Math.hypot(...before);
      const la = Math.hypot(...after);
      if (la === 0 || (before[0]! * after[0]! + before[1]! * after[1]! + before[2]! * after[2]!) / (lb * la) < 0.5) return true;
    }
  }
  return false;
}

function normalOf(p: number[][]): [number, number, number] {
  const [a, b, c] = p as [number[], number[], number[]];
  const ux = b[0]! - a[0]!;
  const uy = b[1]! - a[1]!;
  const uz = b[2]! - a[2]!;
  const vx = c[0]! - a[0]!;
  const vy = c[1]! - a[1]!;
  const vz = c[2]! - a[2]!;
  return [uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx];
}

/** Drops dead triangles and unused vertices, keeping triangle t + n/2 the mirror of t. */
function compact(
  positions: Float64Array,
  indices: Uint32Array,
  vertexMirror: Int32Array,
  alive: Uint8Array,
  vertexAlive: Uint8Array,
): SymmetricTriangleMesh {
  const vertexCount = positions.length / 3;
  const renumber = new Int32Array(vertexCount).fill(-1);
  let next = 0;
  for (let v = 0; v < vertexCount; v++) if (vertexAlive[v]) renumber[v] = next++;
  const newPositions = new Float64Array(next * 3);
  const newMirror = new Int32Array(next);
  for (let v = 0; v < vertexCount; v++) {
    const n = renumber[v]!;
    if (n < 0) continue;
    newPositions.set(positions.subarray(v * 3, v * 3 + 3), n * 3);
    newMirror[n] = renumber[vertexMirror[v]!]!;
  }
  const half = alive.length / 2;
  const kept: number[] = [];
  for (let t = 0; t < half; t++) if (alive[t]) kept.push(t);
  const newIndices = new Uint32Array(kept.length * 6);
  kept.forEach((t, i) => {
    for (let k = 0; k < 3; k++) {
      newIndices[i * 3 + k] = renumber[indices[t * 3 + k]!]!;
      newIndices[(kept.length + i) * 3 + k] = renumber[indices[(t + half) * 3 + k]!]!;
    }
  });
  return { positions: newPositions, indices: newIndices, vertexMirror: newMirror };
}
