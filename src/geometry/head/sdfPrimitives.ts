/**
 * Signed distance primitives for sculpting the mannequin (metres; negative
 * inside). Scalar arguments instead of vector objects: the head SDF is
 * evaluated about a million times per build, and allocation-free code is
 * what keeps the build under its time budget.
 *
 * Ellipsoid and round-cone distances are Inigo Quilez's bounds, exact
 * enough for meshing and Newton projection onto the zero set.
 */

export function sphere(x: number, y: number, z: number, cx: number, cy: number, cz: number, r: number): number {
  const dx = x - cx;
  const dy = y - cy;
  const dz = z - cz;
  return Math.sqrt(dx * dx + dy * dy + dz * dz) - r;
}

/** Axis-aligned ellipsoid with centre c and radii r. */
export function ellipsoid(
  x: number, y: number, z: number,
  cx: number, cy: number, cz: number,
  rx: number, ry: number, rz: number,
): number {
  const ix = 1 / rx;
  const iy = 1 / ry;
  const iz = 1 / rz;
  const px = (x - cx) * ix;
  const py = (y - cy) * iy;
  const pz = (z - cz) * iz;
  const k0 = Math.sqrt(px * px + py * py + pz * pz);
  const qx = px * ix;
  const qy = py * iy;
  const qz = pz * iz;
  const k1 = Math.sqrt(qx * qx + qy * qy + qz * qz);
  if (k1 === 0) return -Math.min(rx, ry, rz);
  return (k0 * (k0 - 1)) / k1;
}

/** Capsule from a to b whose radius goes linearly from ra to rb (a "round cone"). */
export function roundCone(
  x: number, y: number, z: number,
  ax: number, ay: number, az: number,
  bx: number, by: number, bz: number,
  ra: number, rb: number,
): number {
  const bax = bx - ax;
  const bay = by - ay;
  const baz = bz - az;
  const pax = x - ax;
  const pay = y - ay;
  const paz = z - az;
  const l2 = bax * bax + bay * bay + baz * baz;
  const rr = ra - rb;
  const a2 = l2 - rr * rr;
  const il2 = 1 / l2;
  const yy = pax * bax + pay * bay + paz * baz;
  const zz = yy - l2;
  const wx = pax * l2 - bax * yy;
  const wy = pay * l2 - bay * yy;
  const wz = paz * l2 - baz * yy;
  const x2 = wx * wx + wy * wy + wz * wz;
  const y2 = yy * yy * l2;
  const z2 = zz * zz * l2;
  const k = Math.sign(rr) * rr * rr * x2;
  if (Math.sign(zz) * a2 * z2 > k) return Math.sqrt(x2 + z2) * il2 - rb;
  if (Math.sign(yy) * a2 * y2 < k) return Math.sqrt(x2 + y2) * il2 - ra;
  return (Math.sqrt(x2 * a2 * il2) + yy * rr) * il2 - ra;
}

/** Vertical cylinder around the y axis through (cx, cz), from y0 up to y1, edges rounded by `round`. */
export function roundedCylinder(
  x: number, y: number, z: number,
  cx: number, cz: number,
  radius: number, y0: number, y1: number, round: number,
): number {
  const dx = x - cx;
  const dz = z - cz;
  const halfHeight = (y1 - y0) / 2;
  const dRadial = Math.sqrt(dx * dx + dz * dz) - radius + round;
  const dAxial = Math.abs(y - (y0 + y1) / 2) - halfHeight + round;
  const ox = Math.max(dRadial, 0);
  const oy = Math.max(dAxial, 0);
  return Math.min(Math.max(dRadial, dAxial), 0) + Math.sqrt(ox * ox + oy * oy) - round;
}

/** Polynomial smooth minimum: a union whose seam is blended over a width k. */
export function smoothUnion(a: number, b: number, k: number): number {
  const h = Math.max(k - Math.abs(a - b), 0) / k;
  return Math.min(a, b) - h * h * k * 0.25;
}

/** Smooth subtraction of b from a, blended over a width k. */
export function smoothSubtract(a: number, b: number, k: number): number {
  return -smoothUnion(-a, b, k);
}
