import type { SampledField } from './symmetricSurfaceNets';

/**
 * Signed distance to the head's skin on a regular grid (metres, negative
 * inside), for keeping hair out of the head: trilinear lookups are a few
 * dozen flops, cheap enough for every generated point.
 */
export interface DistanceGrid {
  readonly origin: readonly [number, number, number];
  readonly cell: number;
  /** 1 / cell: lookups multiply rather than divide. */
  readonly inverseCell: number;
  readonly size: readonly [number, number, number];
  /** Value (i, j, k) at index (k·ny + j)·nx + i. */
  readonly values: Float32Array;
}


export function distanceGridFromSamples(samples: SampledField): DistanceGrid {
  return {
    origin: samples.origin,
    cell: samples.cell,
    inverseCell: 1 / samples.cell,
    size: samples.size,
    values: Float32Array.from(samples.values),
  };
}

/** Signed distance at (x, y, z), trilinear between grid samples. */
export function distanceAt(grid: DistanceGrid, x: number, y: number, z: number): number {
  const nx = grid.size[0];
  const ny = grid.size[1];
  const nz = grid.size[2];
  const inverse = grid.inverseCell;
  const fx = (x - grid.origin[0]) * inverse;
  const fy = (y - grid.origin[1]) * inverse;
  const fz = (z - grid.origin[2]) * inverse;
  if (!(fx >= 0 && fy >= 0 && fz >= 0 && fx < nx - 1 && fy < ny - 1 && fz < nz - 1)) return beyondGrid(grid, fx, fy, fz);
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
 * A one-read test that proves a point at least `margin` outside the skin:
 * a bit per cell, set where the lowest of its eight samples is at or above
 * the margin (the trilinear distance anywhere in a cell is a blend of its
 * corners, so never below the lowest). Points it cannot clear lie within
 * about a cell of the margin. Bits, so that the whole head's (tens of
 * kilobytes) stays in cache while every point of every strand reads it.
 */
export class SkinFloor {
  private readonly clear: Uint8Array;
  private readonly ox: number;
  private readonly oy: number;
  private readonly oz: number;
  private readonly inverse: number;
  private readonly nx: number;
  private readonly ny: number;
  private readonly mx: number;
  private readonly my: number;
  private readonly mz: number;

  constructor(
    grid: DistanceGrid,
    readonly margin: number,
  ) {
    const [nx, ny, nz] = grid.size;
    const values = grid.values;
    const clear = new Uint8Array((values.length + 7) >> 3);
    const corners = [0, 1, nx, nx + 1, nx * ny, nx * ny + 1, nx * ny + nx, nx * ny + nx + 1];
    for (let k = 0; k < nz - 1; k++) {
      for (let j = 0; j < ny - 1; j++) {
        for (let i = 0; i < nx - 1; i++) {
          const o = (k * ny + j) * nx + i;
          if (corners.every((c) => values[o + c]! >= margin)) clear[o >> 3]! |= 1 << (o & 7);
        }
      }
    }
    this.clear = clear;
    [this.ox, this.oy, this.oz] = grid.origin;
    this.inverse = grid.inverseCell;
    this.nx = nx;
    this.ny = ny;
    this.mx = nx - 1;
    this.my = ny - 1;
    this.mz = nz - 1;
  }

  /**
   * Of the `count` points from point `first` of `points` (xyz each), notes in
   * `near` (as 0 … count − 1) those not proved at least the margin out; returns how many.
   */
  nearPoints(points: Float32Array, first: number, count: number, near: Int32Array): number {
    const { ox, oy, oz, inverse, nx, ny, mx, my, mz, clear } = this;
    let found = 0;
    for (let p = 0; p < count; p++) {
      const o = (first + p) * 3;
      const fx = (points[o]! - ox) * inverse;
      const fy = (points[o + 1]! - oy) * inverse;
      const fz = (points[o + 2]! - oz) * inverse;
      // Beyond the grid, which encloses the head with room to spare, is clear.
      if (!(fx >= 0 && fy >= 0 && fz >= 0 && fx < mx && fy < my && fz < mz)) continue;
      const cell = ((fz | 0) * ny + (fy | 0)) * nx + (fx | 0);
      if ((clear[cell >> 3]! & (1 << (cell & 7))) === 0) near[found++] = p;
    }
    return found;
  }
}

const skinFloors = new WeakMap<DistanceGrid, SkinFloor>();

/** The grid's SkinFloor for `margin` (made once per grid and margin). */
export function skinFloor(grid: DistanceGrid, margin: number): SkinFloor {
  let floor = skinFloors.get(grid);
  if (!floor || floor.margin !== margin) {
    floor = new SkinFloor(grid, margin);
    skinFloors.set(grid, floor);
  }
  return floor;
}

/**
 * Outside the grid (which encloses the head with room to spare): the value
 * at the nearest point of the grid plus the way there. Continuous, with a
 * gradient pointing away from the head, so long hair hanging past the grid
 * still reads as outside and still knows which way is out.
 */
function beyondGrid(grid: DistanceGrid, fx: number, fy: number, fz: number): number {
  const cx = Math.min(grid.size[0] - 1.001, Math.max(0, fx));
  const cy = Math.min(grid.size[1] - 1.001, Math.max(0, fy));
  const cz = Math.min(grid.size[2] - 1.001, Math.max(0, fz));
  const away = Math.hypot(fx - cx, fy - cy, fz - cz) * grid.cell;
  return (
    distanceAt(grid, grid.origin[0] + cx * grid.cell, grid.origin[1] + cy * grid.cell, grid.origin[2] + cz * grid.cell) + away
  );
}

/**
 * Moves point `index` of `points` (xyz triples) out of the head to `margin`
 * metres outside the skin if it lies closer. Newton steps along the distance
 * gradient: points just under the skin (hair brushing the head) land on the
 * margin in one or two. Returns false, leaving the point where it was, if
 * that would move it farther than `maxMove` or leave it inside: deep inside
 * (in a crease behind the ear, near the medial axis) the gradient can lead
 * to some far side of the head.
 *
 * `gradient`: sampled around the point (six lookups a step: smooth across
 * cell faces; what the paper's strands have always been pushed by), or the
 * trilinear interpolant's own (one read of the cell a step: what modified
 * strands, which dip into the skin far more often, are pushed by).
 */
export function pushOutOfHead(
  grid: DistanceGrid,
  points: Float32Array | Float64Array,
  index: number,
  margin: number,
  maxMove = Infinity,
  gradient: 'sampled' | 'trilinear' = 'sampled',
): boolean {
  if (gradient === 'trilinear') return pushOutTrilinear(grid, points, index, margin, maxMove);
  const o = index * 3;
  let x = points[o]!;
  let y = points[o + 1]!;
  let z = points[o + 2]!;
  let d = distanceAt(grid, x, y, z);
  if (d >= margin) return true;
  const e = grid.cell * 0.25;
  for (let step = 0; step < 8 && d < margin; step++) {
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
  if (d < 0 || (x - points[o]!) ** 2 + (y - points[o + 1]!) ** 2 + (z - points[o + 2]!) ** 2 > maxMove * maxMove) return false;
  points[o] = x;
  points[o + 1] = y;
  points[o + 2] = z;
  return true;
}

/**
 * pushOutOfHead along the trilinear interpolant's own gradient, in one
 * function: each step reads the eight samples of the point's cell once,
 * for the distance and its gradient together (the hot path of modified
 * strands, which touch the skin at hundreds of thousands of points a head).
 * Beyond the grid, where nothing needs pushing, it leaves the point.
 */
function pushOutTrilinear(grid: DistanceGrid, points: Float32Array | Float64Array, index: number, margin: number, maxMove: number): boolean {
  const o = index * 3;
  const x0 = points[o]!;
  const y0 = points[o + 1]!;
  const z0 = points[o + 2]!;
  const nx = grid.size[0];
  const ny = grid.size[1];
  const nz = grid.size[2];
  const inverse = grid.inverseCell;
  const gx0 = grid.origin[0];
  const gy0 = grid.origin[1];
  const gz0 = grid.origin[2];
  const values = grid.values;
  const sy = nx;
  const sz = nx * ny;
  const target = margin * 1.05; // a little past the margin: float32 storage must not round the point back inside
  let x = x0;
  let y = y0;
  let z = z0;
  let d = 0;
  for (let step = 0; step <= 8; step++) {
    const fx = (x - gx0) * inverse;
    const fy = (y - gy0) * inverse;
    const fz = (z - gz0) * inverse;
    if (!(fx >= 0 && fy >= 0 && fz >= 0 && fx < nx - 1 && fy < ny - 1 && fz < nz - 1)) {
      if (step === 0) return true;
      // A step that left the grid: finish as the general version does.
      d = distanceAt(grid, x, y, z);
      break;
    }
    const i = fx | 0;
    const j = fy | 0;
    const k = fz | 0;
    const u = fx - i;
    const v = fy - j;
    const w = fz - k;
    const c = (k * ny + j) * nx + i;
    const v000 = values[c]!;
    const v100 = values[c + 1]!;
    const v010 = values[c + sy]!;
    const v110 = values[c + sy + 1]!;
    const v001 = values[c + sz]!;
    const v101 = values[c + sz + 1]!;
    const v011 = values[c + sz + sy]!;
    const v111 = values[c + sz + sy + 1]!;
    const c00 = v000 + u * (v100 - v000);
    const c10 = v010 + u * (v110 - v010);
    const c01 = v001 + u * (v101 - v001);
    const c11 = v011 + u * (v111 - v011);
    const c0 = c00 + v * (c10 - c00);
    const c1 = c01 + v * (c11 - c01);
    d = c0 + w * (c1 - c0);
    if (d >= margin) {
      if (step === 0) return true;
      break;
    }
    if (step === 8) break;
    const dx0 = v100 - v000 + v * (v110 - v010 - v100 + v000);
    const dx1 = v101 - v001 + v * (v111 - v011 - v101 + v001);
    const gx = (dx0 + w * (dx1 - dx0)) * inverse;
    const gy = (c10 - c00 + w * (c11 - c01 - c10 + c00)) * inverse;
    const gz = (c1 - c0) * inverse;
    const g2 = gx * gx + gy * gy + gz * gz;
    if (g2 < 1e-12) break;
    const s = (target - d) / g2;
    x += s * gx;
    y += s * gy;
    z += s * gz;
  }
  if (d < 0 || (x - x0) ** 2 + (y - y0) ** 2 + (z - z0) ** 2 > maxMove * maxMove) return false;
  points[o] = x;
  points[o + 1] = y;
  points[o + 2] = z;
  return true;
}
