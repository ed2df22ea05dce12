import type { HeadMesh } from '../head/HeadMesh';

/**
 * How many roots a triangle grows: density × area, rounded with a dither
 * that belongs to the triangle alone,
 *
 *   n_t(d) = floor(d · A_t + u_t),   u_t ∈ [0, 1),
 *
 * so a triangle's count depends on its own density and nothing else: a
 * density edit recounts the triangles it paints and no other (error
 * diffusion along the scalp, which rounds runs of triangles better, would
 * pass every edit's rounding on to all the triangles after it).
 *
 * Per triangle the count is ⌊d·A⌋ or ⌈d·A⌉; the dithers are spread evenly
 * over [0, 1), so over the scalp the counts add up to Σ d·A without bias.
 * n_t grows with d, which the ordered root field relies on (a triangle's
 * roots at a lower density are a prefix of those at a higher one). The
 * dither does not depend on the seed, so a new seed moves every root but
 * keeps every count (and with them the size of each wisp's hair buffers).
 *
 * u_t walks the golden-ratio sequence along the triangle index (a Hilbert
 * order on the heads we build), so neighbouring triangles round in
 * different directions and the rounding errors of a run of n triangles
 * mostly cancel: they add up like a random walk of about √(n/12) roots
 * (≈ 20 over 5,000 triangles), where independent random dithers give √(n/6).
 */
export function rootCount(densityPerM2: number, area: number, dither: number): number {
  return Math.floor(densityPerM2 * area + dither);
}

const GOLDEN = 0.6180339887498949; // 1/φ

/** Triangle t's dither u_t: the golden-ratio sequence from ½, along the triangle index. */
export function rootDither(t: number): number {
  return (0.5 + t * GOLDEN) % 1;
}

/** Every triangle's dither (see rootDither). */
export function rootDithers(triangleCount: number): Float64Array {
  const dithers = new Float64Array(triangleCount);
  for (let t = 0; t < triangleCount; t++) dithers[t] = rootDither(t);
  return dithers;
}

/** Roots per triangle for a density per m² on every head triangle (0 off the scalp). */
export function rootCounts(head: HeadMesh, densityPerM2: ArrayLike<number>): Uint32Array {
  const counts = new Uint32Array(head.indices.length / 3);
  const areas = head.topology.areas;
  for (const t of head.scalpTriangles) counts[t] = rootCount(densityPerM2[t]!, areas[t]!, rootDither(t));
  return counts;
}
