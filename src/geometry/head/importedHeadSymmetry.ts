/**
 * Finding a head's mirror plane and its triangles' mirror images.
 *
 * A scan is never placed exactly: the plane it is symmetric about is found
 * by fitting (point-to-plane, as in ICP): each sample vertex is reflected,
 * the nearest vertex of the mesh to its image found, and the plane moved
 * and turned (up to 10° of yaw and roll) to bring images onto the surface.
 */

import { affine, type Affine } from './importedHeadPlacement';

function cellHash(ix: number, iy: number, iz: number): number {
  return (Math.imul(ix, 73856093) ^ Math.imul(iy, 19349663) ^ Math.imul(iz, 83492791)) >>> 0;
}

/** Points in a hash grid of `cell`-sized cells: the nearest point within one cell of a query. */
class PointGrid {
  private readonly head: Int32Array;
  private readonly next: Int32Array;
  private readonly mask: number;
  private readonly inverse: number;

  constructor(
    private readonly points: ArrayLike<number>,
    readonly cell: number,
  ) {
    const n = points.length / 3;
    let size = 1;
    while (size < n * 2) size *= 2;
    this.mask = size - 1;
    this.head = new Int32Array(size).fill(-1);
    this.next = new Int32Array(n).fill(-1);
    this.inverse = 1 / cell;
    for (let p = 0; p < n; p++) {
      const h = this.hashOf(points[p * 3]!, points[p * 3 + 1]!, points[p * 3 + 2]!, 0, 0, 0);
      this.next[p] = this.head[h]!;
      this.head[h] = p;
    }
  }

  private hashOf(x: number, y: number, z: number, dx: number, dy: number, dz: number): number {
    return (
      cellHash(Math.floor(x * this.inverse) + dx, Math.floor(y * this.inverse) + dy, Math.floor(z * this.inverse) + dz) & this.mask
    );
  }

  /** Index of the nearest point within `radius` (≤ cell) of (x, y, z), or −1. */
  nearest(x: number, y: number, z: number, radius: number): number {
    let best = -1;
    let bestD2 = radius * radius;
    const points = this.points;
    for (let dz = -1; dz <= 1; dz++) {
      for (let dy = -1; dy <= 1; dy++) {
        for (let dx = -1; dx <= 1; dx++) {
          for (let p = this.head[this.hashOf(x, y, z, dx, dy, dz)]!; p >= 0; p = this.next[p]!) {
            const ex = points[p * 3]! - x;
            const ey = points[p * 3 + 1]! - y;
            const ez = points[p * 3 + 2]! - z;
            const d2 = ex * ex + ey * ey + ez * ez;
            // Ties to the lower index, so the answer does not depend on the hash order.
            if (d2 < bestD2 || (d2 === bestD2 && best >= 0 && p < best)) {
              bestD2 = d2;
              best = p;
            }
          }
        }
      }
    }
    return best;
  }
}

export interface MirrorPlaneFit {
  /** Rigid motion taking the fitted plane to x = 0 (and the head with it); null where x = 0 is kept. */
  readonly matrix: Affine | null;
  /** Median distance of the reflected samples from the surface, metres. */
  readonly deviation: number;
  /** Fraction of samples whose reflection lies near the surface. */
  readonly inliers: number;
}

const MAX_TILT = Math.tan((10 * Math.PI) / 180);
const MAX_SHIFT = 0.03;
const MAX_SAMPLES = 4000;
const ITERATIONS = 10;

/**
 * Fits the mirror plane m·p = Δ (m near +x) of the vertices at or above
 * `minY`, starting from x = 0. Null when fewer than half the samples find
 * their reflection within `reach` of the surface: the mesh is too
 * lopsided for the fit to mean anything, and the start is kept.
 */
export function fitMirrorPlane(
  positions: ArrayLike<number>,
  normals: ArrayLike<number>,
  minY: number,
  reach: number,
): MirrorPlaneFit | null {
  const n = positions.length / 3;
  const candidates: number[] = [];
  for (let v = 0; v < n; v++) if (positions[v * 3 + 1]! >= minY) candidates.push(v);
  const stride = Math.max(1, Math.ceil(candidates.length / MAX_SAMPLES));
  const samples = candidates.filter((_, i) => i % stride === 0);
  if (samples.length < 10) return null;
  const grid = new PointGrid(positions, reach);

  let delta = 0;
  let b = 0;
  let c = 0;
  let residuals: number[] = [];
  let startDeviation = Infinity;
  for (let iteration = 0; iteration < ITERATIONS; iteration++) {
    const length = Math.hypot(1, b, c);
    const mx = 1 / length;
    const my = b / length;
    const mz = c / length;
    // ∂m/∂b = (e_y − m_y m) / L and ∂m/∂c = (e_z − m_z m) / L.
    const dbx = (-my * mx) / length;
    const dby = (1 - my * my) / length;
    const dbz = (-my * mz) / length;
    const dcx = (-mz * mx) / length;
    const dcy = (-mz * my) / length;
    const dcz = (1 - mz * mz) / length;
    // Normal equations of the linearised residuals, 3 × 3.
    const A = new Float64Array(9);
    const r = new Float64Array(3);
    residuals = [];
    // Looser at first, while the plane may still be off by a few millimetres.
    const cutoff = iteration < 3 ? reach : reach / 2;
    for (const v of samples) {
      const px = positions[v * 3]!;
      const py = positions[v * 3 + 1]!;
      const pz = positions[v * 3 + 2]!;
      const s = mx * px + my * py + mz * pz - delta;
      const ix = px - 2 * s * mx;
      const iy = py - 2 * s * my;
      const iz = pz - 2 * s * mz;
      const q = grid.nearest(ix, iy, iz, reach);
      if (q < 0) continue;
      const nx = normals[q * 3]!;
      const ny = normals[q * 3 + 1]!;
      const nz = normals[q * 3 + 2]!;
      const residual = (positions[q * 3]! - ix) * nx + (positions[q * 3 + 1]! - iy) * ny + (positions[q * 3 + 2]! - iz) * nz;
      if (Math.abs(residual) > cutoff) continue;
      residuals.push(Math.abs(residual));
      // ∂(image)/∂Δ = 2m; ∂(image)/∂b = −2((∂m/∂b·p) m + s ∂m/∂b); the same for c.
      const sb = dbx * px + dby * py + dbz * pz;
      const sc = dcx * px + dcy * py + dcz * pz;
      const j0 = 2 * (nx * mx + ny * my + nz * mz);
      const j1 = -2 * (sb * (nx * mx + ny * my + nz * mz) + s * (nx * dbx + ny * dby + nz * dbz));
      const j2 = -2 * (sc * (nx * mx + ny * my + nz * mz) + s * (nx * dcx + ny * dcy + nz * dcz));
      const j = [j0, j1, j2];
      for (let row = 0; row < 3; row++) {
        r[row] = r[row]! + j[row]! * residual;
        for (let col = 0; col < 3; col++) A[row * 3 + col] = A[row * 3 + col]! + j[row]! * j[col]!;
      }
    }
    if (residuals.length < samples.length / 2) return null;
    if (iteration === 0) startDeviation = median(residuals);
    // Damping: a direction the residuals hardly depend on (any tilt, for a
    // sphere) stays put instead of taking a wild step. Scaled so that 1 mm
    // of shift and 1/100 of tilt (1 mm at 10 cm) weigh alike.
    const damping = 1e-3 * residuals.length;
    A[0] = A[0]! + damping * 4;
    A[4] = A[4]! + damping * 0.04;
    A[8] = A[8]! + damping * 0.04;
    const step = solve3(A, r);
    if (step === null) break;
    delta = Math.max(-MAX_SHIFT, Math.min(MAX_SHIFT, delta + step[0]!));
    b = Math.max(-MAX_TILT, Math.min(MAX_TILT, b + step[1]!));
    c = Math.max(-MAX_TILT, Math.min(MAX_TILT, c + step[2]!));
    if (Math.abs(step[0]!) < 1e-6 && Math.abs(step[1]!) < 1e-5 && Math.abs(step[2]!) < 1e-5 && iteration >= 3) break;
  }
  const deviation = median(residuals);
  // Kept where it was unless the fit is clearly better: a mesh already
  // symmetric about x = 0 (or symmetric about many planes, as a ball) stays exactly as it is.
  if (!(deviation < 0.9 * startDeviation - 2e-5)) {
    return { matrix: null, deviation: startDeviation, inliers: residuals.length / samples.length };
  }

  // The rotation taking m to +x (about the axis m × x), after moving the plane through the origin.
  const length = Math.hypot(1, b, c);
  const mx = 1 / length;
  const my = b / length;
  const mz = c / length;
  const kx = 0;
  const ky = mz;
  const kz = -my;
  const f = 1 / (1 + mx);
  // R = I + [k]× + [k]×² / (1 + cos), row-major.
  const R = [
    1 - f * (ky * ky + kz * kz), -kz + f * kx * ky, ky + f * kx * kz,
    kz + f * kx * ky, 1 - f * (kx * kx + kz * kz), -kx + f * ky * kz,
    -ky + f * kx * kz, kx + f * ky * kz, 1 - f * (kx * kx + ky * ky),
  ];
  const t = [
    -(R[0]! * mx + R[1]! * my + R[2]! * mz) * delta,
    -(R[3]! * mx + R[4]! * my + R[5]! * mz) * delta,
    -(R[6]! * mx + R[7]! * my + R[8]! * mz) * delta,
  ];
  return { matrix: affine(R, t), deviation, inliers: residuals.length / samples.length };
}

function median(values: number[]): number {
  const sorted = [...values].sort((x, y) => x - y);
  return sorted[Math.floor(sorted.length / 2)] ?? 0;
}

function solve3(A: Float64Array, r: Float64Array): number[] | null {
  const a = A;
  const det =
    a[0]! * (a[4]! * a[8]! - a[5]! * a[7]!) - a[1]! * (a[3]! * a[8]! - a[5]! * a[6]!) + a[2]! * (a[3]! * a[7]! - a[4]! * a[6]!);
  if (!(Math.abs(det) > 1e-30)) return null;
  const column = (k: number): number => {
    const m = Array.from(a);
    for (let row = 0; row < 3; row++) m[row * 3 + k] = r[row]!;
    return m[0]! * (m[4]! * m[8]! - m[5]! * m[7]!) - m[1]! * (m[3]! * m[8]! - m[5]! * m[6]!) + m[2]! * (m[3]! * m[7]! - m[4]! * m[6]!);
  };
  return [column(0) / det, column(1) / det, column(2) / det];
}

/**
 * Per triangle, the triangle whose centroid is nearest its centroid's
 * mirror image (x → −x), if that lies within `tolerance` and the match is
 * mutual (its nearest is this one back); −1 otherwise. So mirror[mirror[t]]
 * = t wherever mirror[t] ≥ 0. A triangle across the plane may be its own
 * image.
 */
export function mirrorTriangles(centroids: Float64Array, tolerance: number): Int32Array {
  const triangles = centroids.length / 3;
  const grid = new PointGrid(centroids, tolerance);
  const nearest = new Int32Array(triangles);
  for (let t = 0; t < triangles; t++) {
    nearest[t] = grid.nearest(-centroids[t * 3]!, centroids[t * 3 + 1]!, centroids[t * 3 + 2]!, tolerance);
  }
  const mirror = new Int32Array(triangles).fill(-1);
  for (let t = 0; t < triangles; t++) {
    const m = nearest[t]!;
    if (m >= 0 && nearest[m] === t) mirror[t] = m;
  }
  return mirror;
}
