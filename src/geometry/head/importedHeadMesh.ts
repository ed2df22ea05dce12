import { triangleCross } from '../mesh/triangleTopology';
/**
 * Cleaning a mesh read from a file into one hair can grow on: coincident
 * vertices joined, flat and repeated triangles dropped, unused vertices
 * removed, and every triangle wound like its neighbours and outward.
 * Pure typed-array code, linear or n log n in the mesh size.
 */

import { computeTriangleTopology } from '../mesh/triangleTopology';

export interface WeldedMesh {
  /** xyz per vertex. */
  readonly positions: Float64Array;
  readonly indices: Uint32Array;
  /** Input vertices joined into another within the tolerance. */
  readonly weldedVertices: number;
  /** Triangles dropped: a repeated corner, no area, or the same corners as an earlier one. */
  readonly droppedTriangles: number;
}

/** Hash of integer cell coordinates, for open hashing into a power-of-two table. */
function cellHash(ix: number, iy: number, iz: number): number {
  return (Math.imul(ix, 73856093) ^ Math.imul(iy, 19349663) ^ Math.imul(iz, 83492791)) >>> 0;
}

/**
 * Joins vertices closer than `tolerance` (each to the first vertex within
 * it, in input order), drops triangles left without area (repeated corner,
 * or area below `minArea`) and repeats of a triangle (same three corners,
 * either winding), and removes vertices no triangle uses. A hash grid of
 * `tolerance`-sized cells: each vertex looks in the 27 cells around it.
 */
export function weldMesh(positions: ArrayLike<number>, indices: ArrayLike<number>, tolerance: number, minArea: number): WeldedMesh {
  const n = positions.length / 3;
  let minX = Infinity;
  let minY = Infinity;
  let minZ = Infinity;
  for (let v = 0; v < n; v++) {
    minX = Math.min(minX, positions[v * 3]!);
    minY = Math.min(minY, positions[v * 3 + 1]!);
    minZ = Math.min(minZ, positions[v * 3 + 2]!);
  }
  const cell = tolerance > 0 ? tolerance : 1;
  const inverse = 1 / cell;
  let size = 1;
  while (size < n * 2) size *= 2;
  const mask = size - 1;
  const head = new Int32Array(size).fill(-1);
  const next = new Int32Array(n).fill(-1);
  const rep = new Uint32Array(n);
  const t2 = tolerance * tolerance;
  let welded = 0;
  for (let v = 0; v < n; v++) {
    const x = positions[v * 3]!;
    const y = positions[v * 3 + 1]!;
    const z = positions[v * 3 + 2]!;
    const ix = Math.floor((x - minX) * inverse);
    const iy = Math.floor((y - minY) * inverse);
    const iz = Math.floor((z - minZ) * inverse);
    let found = -1;
    search: for (let dz = -1; dz <= 1; dz++) {
      for (let dy = -1; dy <= 1; dy++) {
        for (let dx = -1; dx <= 1; dx++) {
          for (let r = head[cellHash(ix + dx, iy + dy, iz + dz) & mask]!; r >= 0; r = next[r]!) {
            const ex = positions[r * 3]! - x;
            const ey = positions[r * 3 + 1]! - y;
            const ez = positions[r * 3 + 2]! - z;
            if (ex * ex + ey * ey + ez * ez <= t2) {
              found = r;
              break search;
            }
          }
        }
      }
    }
    if (found >= 0) {
      rep[v] = found;
      welded++;
    } else {
      rep[v] = v;
      const h = cellHash(ix, iy, iz) & mask;
      next[v] = head[h]!;
      head[h] = v;
    }
  }

  // Triangles with three distinct corners and some area.
  const triangles = indices.length / 3;
  const kept = new Uint32Array(indices.length);
  let keptCount = 0;
  for (let t = 0; t < triangles; t++) {
    const a = rep[indices[t * 3]!]!;
    const b = rep[indices[t * 3 + 1]!]!;
    const c = rep[indices[t * 3 + 2]!]!;
    if (a === b || b === c || a === c) continue;
    const abx = positions[b * 3]! - positions[a * 3]!;
    const aby = positions[b * 3 + 1]! - positions[a * 3 + 1]!;
    const abz = positions[b * 3 + 2]! - positions[a * 3 + 2]!;
    const acx = positions[c * 3]! - positions[a * 3]!;
    const acy = positions[c * 3 + 1]! - positions[a * 3 + 1]!;
    const acz = positions[c * 3 + 2]! - positions[a * 3 + 2]!;
    const area = 0.5 * Math.hypot(aby * acz - abz * acy, abz * acx - abx * acz, abx * acy - aby * acx);
    if (!(area > minArea)) continue;
    kept[keptCount * 3] = a;
    kept[keptCount * 3 + 1] = b;
    kept[keptCount * 3 + 2] = c;
    keptCount++;
  }
  const unique = dropRepeatedTriangles(kept.subarray(0, keptCount * 3), n);

  // Compact: vertices in order of first use.
  const newIndex = new Int32Array(n).fill(-1);
  let used = 0;
  for (let i = 0; i < unique.length; i++) {
    const v = unique[i]!;
    if (newIndex[v]! < 0) newIndex[v] = used++;
    unique[i] = newIndex[v]!;
  }
  const out = new Float64Array(used * 3);
  for (let v = 0; v < n; v++) {
    const w = newIndex[v]!;
    if (w < 0) continue;
    out[w * 3] = positions[v * 3]!;
    out[w * 3 + 1] = positions[v * 3 + 1]!;
    out[w * 3 + 2] = positions[v * 3 + 2]!;
  }
  return { positions: out, indices: unique, weldedVertices: welded, droppedTriangles: triangles - unique.length / 3 };
}

/** The triangles in order, less any with the same three corners as an earlier one. */
function dropRepeatedTriangles(indices: Uint32Array, vertexCount: number): Uint32Array {
  const triangles = indices.length / 3;
  // Triangles by their lowest corner.
  const lowest = (t: number): number => Math.min(indices[t * 3]!, indices[t * 3 + 1]!, indices[t * 3 + 2]!);
  const start = new Uint32Array(vertexCount + 1);
  for (let t = 0; t < triangles; t++) start[lowest(t) + 1]!++;
  for (let v = 0; v < vertexCount; v++) start[v + 1]! += start[v]!;
  const fill = start.slice(0, vertexCount);
  const around = new Uint32Array(triangles);
  for (let t = 0; t < triangles; t++) around[fill[lowest(t)]!++] = t;
  const keep = new Uint8Array(triangles).fill(1);
  let kept = triangles;
  const high = (t: number): number => Math.max(indices[t * 3]!, indices[t * 3 + 1]!, indices[t * 3 + 2]!);
  const sum = (t: number): number => indices[t * 3]! + indices[t * 3 + 1]! + indices[t * 3 + 2]!;
  for (let v = 0; v < vertexCount; v++) {
    for (let i = start[v]!; i < start[v + 1]!; i++) {
      const t = around[i]!;
      if (!keep[t]) continue;
      for (let j = i + 1; j < start[v + 1]!; j++) {
        const u = around[j]!;
        // Same lowest, highest and sum: the same three corners.
        if (keep[u] && high(u) === high(t) && sum(u) === sum(t)) {
          keep[u] = 0;
          kept--;
        }
      }
    }
  }
  if (kept === triangles) return Uint32Array.from(indices);
  const out = new Uint32Array(kept * 3);
  let o = 0;
  for (let t = 0; t < triangles; t++) {
    if (!keep[t]) continue;
    out[o++] = indices[t * 3]!;
    out[o++] = indices[t * 3 + 1]!;
    out[o++] = indices[t * 3 + 2]!;
  }
  return out;
}

/**
 * Winds every triangle like its neighbours (walking each connected piece
 * across its manifold edges), then turns each piece whose signed volume is
 * negative (inside out) over. Returns how many triangles were turned.
 */
export function orientOutward(positions: Float64Array, indices: Uint32Array): number {
  const triangles = indices.length / 3;
  const { adjacency } = computeTriangleTopology(positions, indices);
  const piece = new Int32Array(triangles).fill(-1);
  const flip = new Uint8Array(triangles);
  const stack: number[] = [];
  const has = (u: number, a: number, b: number): boolean => {
    for (let f = 0; f < 3; f++) if (indices[u * 3 + f] === a && indices[u * 3 + ((f + 1) % 3)] === b) return true;
    return false;
  };
  let pieces = 0;
  const members: number[][] = [];
  for (let seed = 0; seed < triangles; seed++) {
    if (piece[seed]! >= 0) continue;
    const id = pieces++;
    const list: number[] = [];
    piece[seed] = id;
    stack.push(seed);
    while (stack.length > 0) {
      const t = stack.pop()!;
      list.push(t);
      for (let e = 0; e < 3; e++) {
        const u = adjacency[t * 3 + e]!;
        if (u < 0 || piece[u]! >= 0) continue;
        const a = indices[t * 3 + e]!;
        const b = indices[t * 3 + ((e + 1) % 3)]!;
        // Neighbours agree when they run along the shared edge in opposite directions.
        flip[u] = flip[t]! ^ (has(u, a, b) ? 1 : 0);
        piece[u] = id;
        stack.push(u);
      }
    }
    members.push(list);
  }
  let turned = 0;
  for (const list of members) {
    // Signed volume about the piece's first corner: positive when wound outward.
    const o = indices[list[0]! * 3]! * 3;
    let volume = 0;
    for (const t of list) {
      const a = indices[t * 3]! * 3;
      const b = indices[t * 3 + (flip[t] ? 2 : 1)]! * 3;
      const c = indices[t * 3 + (flip[t] ? 1 : 2)]! * 3;
      const ax = positions[a]! - positions[o]!;
      const ay = positions[a + 1]! - positions[o + 1]!;
      const az = positions[a + 2]! - positions[o + 2]!;
      const bx = positions[b]! - positions[o]!;
      const by = positions[b + 1]! - positions[o + 1]!;
      const bz = positions[b + 2]! - positions[o + 2]!;
      const cx = positions[c]! - positions[o]!;
      const cy = positions[c + 1]! - positions[o + 1]!;
      const cz = positions[c + 2]! - positions[o + 2]!;
      volume += ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx);
    }
    const inverted = volume < 0 ? 1 : 0;
    for (const t of list) {
      if ((flip[t]! ^ inverted) === 0) continue;
      const b = indices[t * 3 + 1]!;
      indices[t * 3 + 1] = indices[t * 3 + 2]!;
      indices[t * 3 + 2] = b;
      turned++;
    }
  }
  return turned;
}

/** Area-weighted vertex normals, unit length (a vertex whose triangles cancel out gets the direction from the centre). */
export function vertexNormals(positions: ArrayLike<number>, indices: ArrayLike<number>): Float64Array {
  const n = positions.length / 3;
  const normals = new Float64Array(n * 3);
  const cross = new Float64Array(3);
  for (let t = 0; t < indices.length / 3; t++) {
    const a = indices[t * 3]! * 3;
    const b = indices[t * 3 + 1]! * 3;
    const c = indices[t * 3 + 2]! * 3;
    // The cross product's length is twice the area: an area-weighted sum.
    triangleCross(positions, indices, t, cross);
    const nx = cross[0]!;
    const ny = cross[1]!;
    const nz = cross[2]!;
    for (const v of [a, b, c]) {
      normals[v] = normals[v]! + nx;
      normals[v + 1] = normals[v + 1]! + ny;
      normals[v + 2] = normals[v + 2]! + nz;
    }
  }
  let cx = 0;
  let cy = 0;
  let cz = 0;
  for (let v = 0; v < n; v++) {
    cx += positions[v * 3]! / n;
    cy += positions[v * 3 + 1]! / n;
    cz += positions[v * 3 + 2]! / n;
  }
  for (let v = 0; v < n; v++) {
    let x = normals[v * 3]!;
    let y = normals[v * 3 + 1]!;
    let z = normals[v * 3 + 2]!;
    let length = Math.hypot(x, y, z);
    if (!(length > 0)) {
      x = positions[v * 3]! - cx;
      y = positions[v * 3 + 1]! - cy;
      z = positions[v * 3 + 2]! - cz;
      length = Math.hypot(x, y, z);
      if (!(length > 0)) {
        x = 0;
        y = 1;
        z = 0;
        length = 1;
      }
    }
    normals[v * 3] = x / length;
    normals[v * 3 + 1] = y / length;
    normals[v * 3 + 2] = z / length;
  }
  return normals;
}

/** Mean length of the triangles' edges (each shared edge counted from both sides). */
export function meanEdgeLength(positions: ArrayLike<number>, indices: ArrayLike<number>): number {
  let sum = 0;
  for (let i = 0; i < indices.length; i++) {
    const a = indices[i]! * 3;
    const b = indices[i % 3 === 2 ? i - 2 : i + 1]! * 3;
    sum += Math.hypot(positions[b]! - positions[a]!, positions[b + 1]! - positions[a + 1]!, positions[b + 2]! - positions[a + 2]!);
  }
  return indices.length > 0 ? sum / indices.length : 0;
}
