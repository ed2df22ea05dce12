/**
 * The signed distance grid of a triangle mesh (for an imported head; the
 * mannequin samples its own field). Three steps, each linear in the mesh
 * or the grid:
 *
 * 1. Near the skin, exact: every triangle visits the grid points within
 *    √3 cells of it and offers its exact distance. Every point of a cell
 *    the skin passes through is then exact, so the zero level sits where
 *    the skin is.
 * 2. Farther out, propagated: each grid point takes the nearest of the
 *    triangles nearest to its six neighbours (wave-front order from the
 *    band). Within a small fraction of a cell of the true distance, and
 *    smooth, which is what hair pushed out of the head or lifted to a
 *    height above it needs.
 * 3. The sign, by winding numbers along grid lines in x, y and z: the
 *    crossings of each line with the triangles are counted (with a tie
 *    rule that counts a line through an edge or a corner exactly once), and
 *    a point is inside when at least two of its three lines say so. A hole
 *    in the mesh then only spoils lines through the hole in one direction,
 *    and the other two outvote it; overlapping closed parts (eyes, ears
 *    made separately) count as inside.
 */

import type { DistanceGrid } from './DistanceGrid';

export interface DistanceGridOptions {
  /** Finest cell, metres (default 3 mm). */
  readonly cell?: number;
  /** Room around the mesh, metres (default 2 cm). */
  readonly margin?: number;
  /** Most grid points; the cell grows to stay under it (default 2,000,000). */
  readonly maxPoints?: number;
}

/** Grid points within this many cells of a triangle get its exact distance. */
const BAND = 1.75;

export function meshDistanceGrid(positions: ArrayLike<number>, indices: ArrayLike<number>, options: DistanceGridOptions = {}): DistanceGrid {
  const margin = options.margin ?? 0.02;
  const maxPoints = options.maxPoints ?? 2_000_000;
  const vertexCount = positions.length / 3;
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (let v = 0; v < vertexCount; v++) {
    for (let k = 0; k < 3; k++) {
      min[k] = Math.min(min[k]!, positions[v * 3 + k]!);
      max[k] = Math.max(max[k]!, positions[v * 3 + k]!);
    }
  }
  const extent = [0, 1, 2].map((k) => max[k]! - min[k]! + 2 * margin);
  let cell = options.cell ?? 0.003;
  const pointsFor = (c: number): number => extent.reduce((p, e) => p * (Math.ceil(e / c) + 1), 1);
  if (pointsFor(cell) > maxPoints) cell = Math.cbrt((extent[0]! * extent[1]! * extent[2]!) / maxPoints);
  while (pointsFor(cell) > maxPoints) cell *= 1.01;
  const size = [0, 1, 2].map((k) => Math.ceil(extent[k]! / cell) + 1) as [number, number, number];
  // The mesh in the middle of the grid.
  const origin = [0, 1, 2].map((k) => (min[k]! + max[k]!) / 2 - ((size[k]! - 1) * cell) / 2) as [number, number, number];
  const [nx, ny, nz] = size;
  const points = nx * ny * nz;

  // Vertices in grid units (cell = 1, origin = 0): every later test runs on these.
  const g = new Float64Array(vertexCount * 3);
  for (let v = 0; v < vertexCount; v++) for (let k = 0; k < 3; k++) g[v * 3 + k] = (positions[v * 3 + k]! - origin[k]!) / cell;
  const triangles = indices.length / 3;

  // 1. The exact band.
  const best = new Float64Array(points).fill(Infinity);
  const owner = new Int32Array(points).fill(-1);
  for (let t = 0; t < triangles; t++) {
    const a = indices[t * 3]! * 3;
    const b = indices[t * 3 + 1]! * 3;
    const c = indices[t * 3 + 2]! * 3;
    const lo = [0, 1, 2].map((k) => Math.max(0, Math.ceil(Math.min(g[a + k]!, g[b + k]!, g[c + k]!) - BAND)));
    const hi = [0, 1, 2].map((k) => Math.min(size[k]! - 1, Math.floor(Math.max(g[a + k]!, g[b + k]!, g[c + k]!) + BAND)));
    for (let k = lo[2]!; k <= hi[2]!; k++) {
      for (let j = lo[1]!; j <= hi[1]!; j++) {
        let o = (k * ny + j) * nx + lo[0]!;
        for (let i = lo[0]!; i <= hi[0]!; i++, o++) {
          const d2 = pointTriangleDistance2(g, a, b, c, i, j, k);
          if (d2 < best[o]!) {
            best[o] = d2;
            owner[o] = t;
          }
        }
      }
    }
  }

  // 2. Propagation outward, one layer of neighbours at a time, each layer
  // in memory order (a plain queue hops about the grid and is ~3× slower).
  let layer = new Int32Array(points);
  let layerLength = 0;
  let nextLayer = new Int32Array(points);
  let nextLength = 0;
  const queued = new Uint8Array(points);
  const exact = BAND * BAND;
  for (let o = 0; o < points; o++) if (owner[o]! >= 0) layer[layerLength++] = o;
  const slab = nx * ny;
  // Offers triangle t (corners a, b, c) to grid point p = (pi, pj, pk).
  const relax = (p: number, pi: number, pj: number, pk: number, t: number, a: number, b: number, c: number): void => {
    if (owner[p] === t || best[p]! <= exact) return;
    const d2 = pointTriangleDistance2(g, a, b, c, pi, pj, pk);
    if (d2 >= best[p]!) return;
    best[p] = d2;
    owner[p] = t;
    if (queued[p]) return;
    queued[p] = 1;
    nextLayer[nextLength++] = p;
  };
  while (layerLength > 0) {
    for (let n = 0; n < layerLength; n++) {
      const o = layer[n]!;
      queued[o] = 0;
      const t = owner[o]!;
      const a = indices[t * 3]! * 3;
      const b = indices[t * 3 + 1]! * 3;
      const c = indices[t * 3 + 2]! * 3;
      const k = Math.floor(o / slab);
      const rest = o - k * slab;
      const j = Math.floor(rest / nx);
      const i = rest - j * nx;
      if (i + 1 < nx) relax(o + 1, i + 1, j, k, t, a, b, c);
      if (i > 0) relax(o - 1, i - 1, j, k, t, a, b, c);
      if (j + 1 < ny) relax(o + nx, i, j + 1, k, t, a, b, c);
      if (j > 0) relax(o - nx, i, j - 1, k, t, a, b, c);
      if (k + 1 < nz) relax(o + slab, i, j, k + 1, t, a, b, c);
      if (k > 0) relax(o - slab, i, j, k - 1, t, a, b, c);
    }
    const swap = layer;
    layer = nextLayer;
    nextLayer = swap;
    layerLength = nextLength;
    nextLength = 0;
    layer.subarray(0, layerLength).sort();
  }

  // 3. Signs: inside votes from lines along x, y and z.
  const votes = new Uint8Array(points);
  for (let axis = 0; axis < 3; axis++) windingVotes(g, indices, size, axis, votes);

  const values = new Float32Array(points);
  for (let o = 0; o < points; o++) values[o] = Math.sqrt(best[o]!) * cell * (votes[o]! >= 2 ? -1 : 1);
  return { origin, cell, inverseCell: 1 / cell, size, values };
}

/**
 * Adds 1 to votes[point] for each grid point inside the mesh by the winding
 * number along its grid line in direction `axis`. A line meets a triangle
 * where its (u, v) position lies in the triangle's projection, decided by
 * edge functions that are computed from the edge's lower-numbered corner
 * in both triangles sharing it, so they agree to the last bit, with a tie
 * rule (as if the line were nudged by (+ε, −ε²)) for lines through an edge
 * or a corner: every line crosses a closed surface a consistent number of
 * times.
 */
function windingVotes(g: Float64Array, indices: ArrayLike<number>, size: readonly number[], axis: number, votes: Uint8Array): void {
  const u = (axis + 1) % 3;
  const v = (axis + 2) % 3;
  const nu = size[u]!;
  const nv = size[v]!;
  const na = size[axis]!;
  const triangles = indices.length / 3;
  const rowCount = new Uint32Array(nu * nv + 1);
  let positions = new Float64Array(0);
  let signs = new Int8Array(0);
  const rowFill = new Uint32Array(nu * nv);

  // Edge function of the edge (p, q) at (su, sv): positive to the left of p → q.
  const edge = (p: number, q: number, su: number, sv: number): number => {
    if (p > q) return -edge(q, p, su, sv);
    const pu = g[p * 3 + u]!;
    const pv = g[p * 3 + v]!;
    return (g[q * 3 + u]! - pu) * (sv - pv) - (g[q * 3 + v]! - pv) * (su - pu);
  };
  // On an edge: counted by the triangle on the side the nudge (+ε, −ε²) goes.
  const takes = (du: number, dv: number): boolean => dv < 0 || (dv === 0 && du < 0);

  for (let pass = 0; pass < 2; pass++) {
    for (let t = 0; t < triangles; t++) {
      const a = indices[t * 3]!;
      const b = indices[t * 3 + 1]!;
      const c = indices[t * 3 + 2]!;
      const orientation = edge(a, b, g[c * 3 + u]!, g[c * 3 + v]!);
      if (orientation === 0 || !Number.isFinite(orientation)) continue;
      const s = orientation > 0 ? 1 : -1;
      const corners = [a, b, c];
      const iu0 = Math.max(0, Math.ceil(Math.min(g[a * 3 + u]!, g[b * 3 + u]!, g[c * 3 + u]!)));
      const iu1 = Math.min(nu - 1, Math.floor(Math.max(g[a * 3 + u]!, g[b * 3 + u]!, g[c * 3 + u]!)));
      const iv0 = Math.max(0, Math.ceil(Math.min(g[a * 3 + v]!, g[b * 3 + v]!, g[c * 3 + v]!)));
      const iv1 = Math.min(nv - 1, Math.floor(Math.max(g[a * 3 + v]!, g[b * 3 + v]!, g[c * 3 + v]!)));
      for (let iv = iv0; iv <= iv1; iv++) {
        for (let iu = iu0; iu <= iu1; iu++) {
          let inside = true;
          const w = [0, 0, 0];
          for (let e = 0; e < 3 && inside; e++) {
            const p = corners[e]!;
            const q = corners[(e + 1) % 3]!;
            const value = edge(p, q, iu, iv) * s;
            w[(e + 2) % 3] = value;
            if (value > 0) continue;
            if (value < 0) {
              inside = false;
              continue;
            }
            // Direction of the edge going counter-clockwise around the projection.
            const du = (g[q * 3 + u]! - g[p * 3 + u]!) * s;
            const dv = (g[q * 3 + v]! - g[p * 3 + v]!) * s;
            inside = takes(du, dv);
          }
          if (!inside) continue;
          const row = iv * nu + iu;
          if (pass === 0) {
            rowCount[row + 1]!++;
            continue;
          }
          const sum = w[0]! + w[1]! + w[2]!;
          const at = sum > 0 ? (w[0]! * g[a * 3 + axis]! + w[1]! * g[b * 3 + axis]! + w[2]! * g[c * 3 + axis]!) / sum : g[a * 3 + axis]!;
          const slot = rowCount[row]! + rowFill[row]!++;
          positions[slot] = at;
          // Leaving through a face whose normal points along +axis (s > 0) lowers the winding.
          signs[slot] = -s;
        }
      }
    }
    if (pass === 0) {
      for (let r = 0; r < nu * nv; r++) rowCount[r + 1]! += rowCount[r]!;
      positions = new Float64Array(rowCount[nu * nv]!);
      signs = new Int8Array(rowCount[nu * nv]!);
    }
  }

  const strideOf = [1, size[0]!, size[0]! * size[1]!];
  const su = strideOf[u]!;
  const sv = strideOf[v]!;
  const sa = strideOf[axis]!;
  const order: number[] = [];
  for (let iv = 0; iv < nv; iv++) {
    for (let iu = 0; iu < nu; iu++) {
      const row = iv * nu + iu;
      const start = rowCount[row]!;
      const end = rowCount[row + 1]!;
      if (start === end) continue;
      order.length = 0;
      for (let x = start; x < end; x++) order.push(x);
      order.sort((p, q) => positions[p]! - positions[q]!);
      let winding = 0;
      let next = 0;
      const base = iu * su + iv * sv;
      for (let ia = 0; ia < na; ia++) {
        while (next < order.length && positions[order[next]!]! < ia) winding += signs[order[next++]!]!;
        if (winding !== 0) votes[base + ia * sa]!++;
      }
    }
  }
}

/**
 * Squared distance from grid point (px, py, pz) to triangle (a, b, c), the
 * corners' offsets into g (Ericson, Real-Time Collision Detection, 5.1.5).
 */
function pointTriangleDistance2(g: Float64Array, a: number, b: number, c: number, px: number, py: number, pz: number): number {
  const ax = g[a]!;
  const ay = g[a + 1]!;
  const az = g[a + 2]!;
  const abx = g[b]! - ax;
  const aby = g[b + 1]! - ay;
  const abz = g[b + 2]! - az;
  const acx = g[c]! - ax;
  const acy = g[c + 1]! - ay;
  const acz = g[c + 2]! - az;
  const apx = px - ax;
  const apy = py - ay;
  const apz = pz - az;
  const d1 = abx * apx + aby * apy + abz * apz;
  const d2 = acx * apx + acy * apy + acz * apz;
  if (d1 <= 0 && d2 <= 0) return apx * apx + apy * apy + apz * apz;
  const bpx = px - g[b]!;
  const bpy = py - g[b + 1]!;
  const bpz = pz - g[b + 2]!;
  const d3 = abx * bpx + aby * bpy + abz * bpz;
  const d4 = acx * bpx + acy * bpy + acz * bpz;
  if (d3 >= 0 && d4 <= d3) return bpx * bpx + bpy * bpy + bpz * bpz;
  const vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const t = d1 / (d1 - d3);
    const ex = apx - t * abx;
    const ey = apy - t * aby;
    const ez = apz - t * abz;
    return ex * ex + ey * ey + ez * ez;
  }
  const cpx = px - g[c]!;
  const cpy = py - g[c + 1]!;
  const cpz = pz - g[c + 2]!;
  const d5 = abx * cpx + aby * cpy + abz * cpz;
  const d6 = acx * cpx + acy * cpy + acz * cpz;
  if (d6 >= 0 && d5 <= d6) return cpx * cpx + cpy * cpy + cpz * cpz;
  const vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const t = d2 / (d2 - d6);
    const ex = apx - t * acx;
    const ey = apy - t * acy;
    const ez = apz - t * acz;
    return ex * ex + ey * ey + ez * ez;
  }
  const va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    const t = (d4 - d3) / (d4 - d3 + (d5 - d6));
    const ex = bpx - t * (g[c]! - g[b]!);
    const ey = bpy - t * (g[c + 1]! - g[b + 1]!);
    const ez = bpz - t * (g[c + 2]! - g[b + 2]!);
    return ex * ex + ey * ey + ez * ez;
  }
  const denom = 1 / (va + vb + vc);
  const v = vb * denom;
  const w = vc * denom;
  const ex = apx - abx * v - acx * w;
  const ey = apy - aby * v - acy * w;
  const ez = apz - abz * v - acz * w;
  return ex * ex + ey * ey + ez * ez;
}
