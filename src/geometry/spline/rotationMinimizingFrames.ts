/**
 * Rotation-minimising frames along a sampled strand: the frame a strand's
 * cross-section and its child hairs ride on. Unlike the Frenet frame it is
 * defined on straight stretches and never flips at inflections, and it
 * twists only as much as the curve's torsion forces.
 *
 * Double reflection (Wang, Jüttler, Zheng, Liu 2008, "Computation of
 * rotation minimizing frames", ACM TOG 27(1)): reflect the frame in
 * the bisector plane of the chord to the next sample, then in the plane
 * that maps the reflected tangent onto the next tangent. Two reflections
 * make a rotation; the global error is O(h⁴).
 */

/** Its two arrays are views of one ArrayBuffer. */
export interface StrandFrames {
  /** Unit normal per sample, perpendicular to the tangent. */
  readonly normals: Float64Array;
  /** Unit binormal per sample: tangent × normal. */
  readonly binormals: Float64Array;
}

// Below this (relative to |firstNormal|) a projected first normal is taken as parallel to the tangent.
const PARALLEL_TOLERANCE = 1e-6;

/**
 * Frames at `count` samples given xyz positions (metres) and unit tangents;
 * the first normal is `firstNormal` made perpendicular to the first tangent.
 */
export function rotationMinimizingFrames(
  positions: Float64Array,
  tangents: Float64Array,
  count: number,
  firstNormal?: ArrayLike<number>,
): StrandFrames {
  // One backing store for both: off-heap typed-array allocations are the dear part of short strands.
  const size = Math.max(count, 0) * 3;
  const buffer = new ArrayBuffer(size * 2 * Float64Array.BYTES_PER_ELEMENT);
  const normals = new Float64Array(buffer, 0, size);
  const binormals = new Float64Array(buffer, size * Float64Array.BYTES_PER_ELEMENT, size);
  if (count < 1) return { normals, binormals };
  writeFirstNormal(tangents, firstNormal, normals);
  writeBinormal(tangents, normals, binormals, 0);

  for (let i = 0; i + 1 < count; i++) {
    const o = i * 3;
    let rx = normals[o]!;
    let ry = normals[o + 1]!;
    let rz = normals[o + 2]!;
    let tx = tangents[o]!;
    let ty = tangents[o + 1]!;
    let tz = tangents[o + 2]!;
    // First reflection, in the plane bisecting the chord xᵢ → xᵢ₊₁.
    const v1x = positions[o + 3]! - positions[o]!;
    const v1y = positions[o + 4]! - positions[o + 1]!;
    const v1z = positions[o + 5]! - positions[o + 2]!;
    const c1 = v1x * v1x + v1y * v1y + v1z * v1z;
    if (c1 > 0) {
      const fr = (2 / c1) * (v1x * rx + v1y * ry + v1z * rz);
      const ft = (2 / c1) * (v1x * tx + v1y * ty + v1z * tz);
      rx -= fr * v1x;
      ry -= fr * v1y;
      rz -= fr * v1z;
      tx -= ft * v1x;
      ty -= ft * v1y;
      tz -= ft * v1z;
    }
    // Second reflection, taking the reflected tangent onto tᵢ₊₁.
    const nx = tangents[o + 3]!;
    const ny = tangents[o + 4]!;
    const nz = tangents[o + 5]!;
    const v2x = nx - tx;
    const v2y = ny - ty;
    const v2z = nz - tz;
    const c2 = v2x * v2x + v2y * v2y + v2z * v2z;
    if (c2 > 0) {
      const fr = (2 / c2) * (v2x * rx + v2y * ry + v2z * rz);
      rx -= fr * v2x;
      ry -= fr * v2y;
      rz -= fr * v2z;
    }
    // Re-orthonormalise against drift (and tangents that are not quite unit).
    const tn = 1 / Math.sqrt(nx * nx + ny * ny + nz * nz);
    const ux = nx * tn;
    const uy = ny * tn;
    const uz = nz * tn;
    const d = rx * ux + ry * uy + rz * uz;
    rx -= d * ux;
    ry -= d * uy;
    rz -= d * uz;
    const rn = Math.sqrt(rx * rx + ry * ry + rz * rz);
    if (rn > 0) {
      normals[o + 3] = rx / rn;
      normals[o + 4] = ry / rn;
      normals[o + 5] = rz / rn;
    } else {
      // Only where the tangent reverses outright (a cusp): start afresh.
      writePerpendicular(ux, uy, uz, normals, o + 3);
    }
    writeBinormal(tangents, normals, binormals, i + 1);
  }
  return { normals, binormals };
}

function writeFirstNormal(tangents: Float64Array, firstNormal: ArrayLike<number> | undefined, normals: Float64Array): void {
  const l = Math.sqrt(tangents[0]! * tangents[0]! + tangents[1]! * tangents[1]! + tangents[2]! * tangents[2]!);
  const tx = tangents[0]! / l;
  const ty = tangents[1]! / l;
  const tz = tangents[2]! / l;
  if (firstNormal) {
    const fx = firstNormal[0]!;
    const fy = firstNormal[1]!;
    const fz = firstNormal[2]!;
    const d = fx * tx + fy * ty + fz * tz;
    const rx = fx - d * tx;
    const ry = fy - d * ty;
    const rz = fz - d * tz;
    const rn = Math.sqrt(rx * rx + ry * ry + rz * rz);
    if (rn > PARALLEL_TOLERANCE * Math.sqrt(fx * fx + fy * fy + fz * fz)) {
      normals[0] = rx / rn;
      normals[1] = ry / rn;
      normals[2] = rz / rn;
      return;
    }
  }
  writePerpendicular(tx, ty, tz, normals, 0);
}

/** A unit vector perpendicular to unit t: the axis t is least aligned with, made perpendicular (deterministic). */
function writePerpendicular(tx: number, ty: number, tz: number, out: Float64Array, o: number): void {
  const ax = Math.abs(tx);
  const ay = Math.abs(ty);
  const az = Math.abs(tz);
  let ex = 0;
  let ey = 0;
  let ez = 0;
  if (ax <= ay && ax <= az) ex = 1;
  else if (ay <= az) ey = 1;
  else ez = 1;
  const d = ex * tx + ey * ty + ez * tz;
  const rx = ex - d * tx;
  const ry = ey - d * ty;
  const rz = ez - d * tz;
  const rn = Math.sqrt(rx * rx + ry * ry + rz * rz); // ≥ √(2/3): the least-aligned axis is never near t
  out[o] = rx / rn;
  out[o + 1] = ry / rn;
  out[o + 2] = rz / rn;
}

/** binormal = tangent × normal at sample i, with the tangent normalised. */
function writeBinormal(tangents: Float64Array, normals: Float64Array, binormals: Float64Array, i: number): void {
  const o = i * 3;
  const l = Math.sqrt(tangents[o]! * tangents[o]! + tangents[o + 1]! * tangents[o + 1]! + tangents[o + 2]! * tangents[o + 2]!);
  const tx = tangents[o]! / l;
  const ty = tangents[o + 1]! / l;
  const tz = tangents[o + 2]! / l;
  const nx = normals[o]!;
  const ny = normals[o + 1]!;
  const nz = normals[o + 2]!;
  binormals[o] = ty * nz - tz * ny;
  binormals[o + 1] = tz * nx - tx * nz;
  binormals[o + 2] = tx * ny - ty * nx;
}
