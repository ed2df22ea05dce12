import type { SampledField } from './symmetricSurfaceNets';

/**
 * Signed distance to the head's skin on a regular grid (metres, negative
 * inside), for keeping hair out of the head: trilinear lookups are a few
 * dozen flops, cheap enough for every generated point.
 */
export interface DistanceGrid {
  readonly origin: readonly [number, number, number];
  readonly cell: number;
  readonly size: readonly [number, number, number];
  /** Value (i, j, k) at index (k·ny + j)·nx + i. */
  readonly values: Float32Array;
}

/** Where the grid has no data the head is far: report this much. */
const OUTSIDE = 1;

export function distanceGridFromSamples(samples: SampledField): DistanceGrid {
  return { origin: samples.origin, cell: samples.cell, size: samples.size, values: Float32Array.from(samples.values) };
}

/** Signed distance at (x, y, z), trilinear between grid samples. */
export function distanceAt(grid: DistanceGrid, x: number, y: number, z: number): number {
  const [nx, ny, nz] = grid.size;
  const fx = (x - grid.origin[0]) / grid.cell;
  const fy = (y - grid.origin[1]) / grid.cell;
  const fz = (z - grid.origin[2]) / grid.cell;
  if (!(fx >= 0 && fy >= 0 && fz >= 0 && fx < nx - 1 && fy < ny - 1 && fz < nz - 1)) return OUTSIDE;
  const i = fx | 0;
  const j = fy | 0;
  const k = fz | 0;
  const u = fx - i;
  const v = fy - j;
  const w = fz - k;
  const values = grid.values;
  const o = (k * ny + j) * nx + i;
  const sx = 1;
  const sy = nx;
  const sz = nx * ny;
  const c00 = values[o]! + u * (values[o + sx]! - values[o]!);
  const c10 = values[o + sy]! + u * (values[o + sy + sx]! - values[o + sy]!);
  const c01 = values[o + sz]! + u * (values[o + sz + sx]! - values[o + sz]!);
  const c11 = values[o + sz + sy]! + u * (values[o + sz + sy + sx]! - values[o + sz + sy]!);
  const c0 = c00 + v * (c10 - c00);
  const c1 = c01 + v * (c11 - c01);
  return c0 + w * (c1 - c0);
}

/**
 * Moves point `index` of `points` (xyz triples) out of the head to `margin`
 * metres outside the skin if it lies closer; returns whether it moved.
 * Newton steps along the distance gradient: the skin is smooth on the scale
 * of a cell, so two steps land within a few micrometres.
 */
export function pushOutOfHead(grid: DistanceGrid, points: Float32Array | Float64Array, index: number, margin: number): boolean {
  const o = index * 3;
  let x = points[o]!;
  let y = points[o + 1]!;
  let z = points[o + 2]!;
  let d = distanceAt(grid, x, y, z);
  if (d >= margin) return false;
  const e = grid.cell * 0.25;
  for (let step = 0; step < 3 && d < margin; step++) {
    const gx = (distanceAt(grid, x + e, y, z) - distanceAt(grid, x - e, y, z)) / (2 * e);
    const gy = (distanceAt(grid, x, y + e, z) - distanceAt(grid, x, y - e, z)) / (2 * e);
    const gz = (distanceAt(grid, x, y, z + e) - distanceAt(grid, x, y, z - e)) / (2 * e);
    const g2 = gx * gx + gy * gy + gz * gz;
    if (g2 < 1e-12) break;
    // A little past the margin: float32 storage must not round the point back inside.
    const s = (margin * 1.05 - d) / g2;
    x += s * gx;
    y += s * gy;
    z += s * gz;
    d = distanceAt(grid, x, y, z);
  }
  points[o] = x;
  points[o + 1] = y;
  points[o + 2] = z;
  return true;
}
