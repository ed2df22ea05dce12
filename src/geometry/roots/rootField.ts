import type { HeadMesh } from '../head/HeadMesh';
import { hash32, Random } from '../random';
import { PointHashGrid } from './PointHashGrid';

/**
 * Every hair root on the scalp, sampled once per head, density map and seed
 * (the paper's "distribute all hair strands over the scalp uniformly based
 * on the hair density specified for different scalp regions"). A wisp takes
 * the roots of its triangles, so editing one wisp never reshuffles another.
 */
export interface RootField {
  /** Roots of triangle t are [start[t], start[t + 1]); one entry per head triangle, plus one. */
  readonly start: Uint32Array;
  /** xyz per root, metres, exactly on its triangle. */
  readonly positions: Float32Array;
  /** Unit scalp normal per root (the triangle's vertex normals interpolated). */
  readonly normals: Float32Array;
  readonly count: number;
}

/**
 * No two roots closer than this fraction of the local mean spacing 1/√density.
 * Best-candidate sampling keeps typical neighbours near 0.8–1.0 of the mean
 * spacing; 0.3 leaves room for the packing along triangle borders.
 */
export const MIN_ROOT_DISTANCE_FACTOR = 0.3;
const CANDIDATES = 8;
const EXTRA_CANDIDATES = 48;

/** Strands per triangle: density × area, rounded so that any run of consecutive triangles sums to within one root. */
export function rootCounts(head: HeadMesh, densityPerM2: ArrayLike<number>): Uint32Array {
  const counts = new Uint32Array(head.indices.length / 3);
  let accumulated = 0;
  for (const t of head.scalpTriangles) {
    const expected = densityPerM2[t]! * head.topology.areas[t]!;
    counts[t] = Math.round(accumulated + expected) - Math.round(accumulated);
    accumulated += expected;
  }
  return counts;
}

/**
 * Samples the roots: per triangle exactly rootCounts(), placed by Mitchell's
 * best-candidate rule against every root already placed (on any triangle),
 * in rounds — the first root of every triangle, then the second … — so that
 * no triangle fills up while its neighbours are empty: no clumps or gaps at
 * triangle or wisp borders.
 *
 * @param densityPerM2 strands per m² for every head triangle (0 off the scalp)
 */
export function sampleRootField(head: HeadMesh, densityPerM2: ArrayLike<number>, seed: number): RootField {
  const triangleCount = head.indices.length / 3;
  const counts = rootCounts(head, densityPerM2);
  let total = 0;
  let maxCount = 0;
  const spacings: number[] = [];
  for (const t of head.scalpTriangles) {
    total += counts[t]!;
    maxCount = Math.max(maxCount, counts[t]!);
    if (densityPerM2[t]! > 0) spacings.push(1 / Math.sqrt(densityPerM2[t]!));
  }
  spacings.sort((a, b) => a - b);
  const cell = spacings.length ? spacings[spacings.length >> 1]! : 1;
  const grid = new PointHashGrid(cell, Math.max(total, 1));

  const { positions: vertices, normals: vertexNormals, indices } = head;
  const placed = new Float64Array(total * 3);
  const placedTriangle = new Uint32Array(total);
  const placedWeights = new Float64Array(total * 3);
  const random = new Random(0);
  let n = 0;
  for (let round = 0; round < maxCount; round++) {
    for (const t of head.scalpTriangles) {
      if (counts[t]! <= round) continue;
      const a = indices[t * 3]! * 3;
      const b = indices[t * 3 + 1]! * 3;
      const c = indices[t * 3 + 2]! * 3;
      const spacing = 1 / Math.sqrt(densityPerM2[t]!);
      const cap = Math.min(spacing, cell);
      const minDistance = MIN_ROOT_DISTANCE_FACTOR * spacing;
      random.reseed(hash32(seed, t, round));
      let bestScore = -1;
      let bx = 0;
      let by = 0;
      let bz = 0;
      let bu = 0;
      let bv = 0;
      for (let k = 0; k < CANDIDATES + EXTRA_CANDIDATES; k++) {
        // Uniform point in the triangle from two uniforms (square-root warp).
        const r1 = Math.sqrt(random.next());
        const r2 = random.next();
        const u = r1 * (1 - r2);
        const v = r1 * r2;
        const w = 1 - u - v;
        const x = w * vertices[a]! + u * vertices[b]! + v * vertices[c]!;
        const y = w * vertices[a + 1]! + u * vertices[b + 1]! + v * vertices[c + 1]!;
        const z = w * vertices[a + 2]! + u * vertices[b + 2]! + v * vertices[c + 2]!;
        const score = grid.nearestDistance(x, y, z, cap);
        if (score > bestScore) {
          bestScore = score;
          bx = x;
          by = y;
          bz = z;
          bu = u;
          bv = v;
        }
        // The usual eight candidates; more only while none keeps its distance.
        if (k >= CANDIDATES - 1 && bestScore >= minDistance) break;
      }
      grid.add(bx, by, bz);
      placed[n * 3] = bx;
      placed[n * 3 + 1] = by;
      placed[n * 3 + 2] = bz;
      placedWeights[n * 3] = 1 - bu - bv;
      placedWeights[n * 3 + 1] = bu;
      placedWeights[n * 3 + 2] = bv;
      placedTriangle[n] = t;
      n++;
    }
  }

  // Group the roots by triangle, in the order they were placed.
  const start = new Uint32Array(triangleCount + 1);
  for (let t = 0; t < triangleCount; t++) start[t + 1] = start[t]! + counts[t]!;
  const fill = start.slice(0, triangleCount);
  const positions = new Float32Array(total * 3);
  const normals = new Float32Array(total * 3);
  for (let i = 0; i < total; i++) {
    const t = placedTriangle[i]!;
    const slot = fill[t]!++;
    positions[slot * 3] = placed[i * 3]!;
    positions[slot * 3 + 1] = placed[i * 3 + 1]!;
    positions[slot * 3 + 2] = placed[i * 3 + 2]!;
    let nx = 0;
    let ny = 0;
    let nz = 0;
    for (let k = 0; k < 3; k++) {
      const v = indices[t * 3 + k]! * 3;
      const weight = placedWeights[i * 3 + k]!;
      nx += weight * vertexNormals[v]!;
      ny += weight * vertexNormals[v + 1]!;
      nz += weight * vertexNormals[v + 2]!;
    }
    const length = Math.hypot(nx, ny, nz) || 1;
    normals[slot * 3] = nx / length;
    normals[slot * 3 + 1] = ny / length;
    normals[slot * 3 + 2] = nz / length;
  }
  return { start, positions, normals, count: total };
}
