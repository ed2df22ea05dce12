import { ellipsoid, roundCone, roundedCylinder, smoothSubtract, smoothUnion, sphere } from './sdfPrimitives';

/**
 * The mannequin's shape as a signed distance function (metres, y up, face
 * toward +z, negative inside). It is sculpted from smooth-unioned primitives
 * and depends on |x| only, so it is exactly symmetric about x = 0.
 *
 * Proportions follow an adult head: crown at y ≈ 0.12, chin at y ≈ −0.095,
 * eyes halfway between them, a short neck stub closed by a rounded cap.
 *
 * Facial features are small; each is skipped where a bounding sphere shows
 * it cannot change the result (farther than its blend width from the surface
 * built so far). That keeps the head's build inside its time budget.
 */

/** True when every point of a feature inside the sphere (c, r) lies farther than `limit` from p. */
function beyond(ax: number, y: number, z: number, cx: number, cy: number, cz: number, r: number, limit: number): boolean {
  const dx = ax - cx;
  const dy = y - cy;
  const dz = z - cz;
  const reach = limit + r;
  return reach < 0 ? true : dx * dx + dy * dy + dz * dz > reach * reach;
}

// Ear frame: the ear sits behind the jaw hinge, tilted back and flared out.
const EAR_CX = 0.072;
const EAR_CY = 0.002;
const EAR_CZ = -0.014;
const EAR_TILT = 0.26; // radians, top of the ear leans back
const EAR_FLARE = 0.42; // radians, the back rim stands away from the skull
const cosTilt = Math.cos(EAR_TILT);
const sinTilt = Math.sin(EAR_TILT);
const cosFlare = Math.cos(EAR_FLARE);
const sinFlare = Math.sin(EAR_FLARE);

/** The ear, in its own frame: u out of the head, v up, w forward. */
function ear(ax: number, y: number, z: number): number {
  const dx = ax - EAR_CX;
  const dy = y - EAR_CY;
  const dz = z - EAR_CZ;
  // Flare: rotate about y so the ear's plane opens toward the back.
  const fx = dx * cosFlare - dz * sinFlare;
  const fz = dx * sinFlare + dz * cosFlare;
  // Tilt: rotate about the ear's own u axis.
  const v = dy * cosTilt + fz * sinTilt;
  const w = -dy * sinTilt + fz * cosTilt;
  const u = fx;
  // Pinna: a flat oval, wider at the top, with a soft lobe below.
  const shell = ellipsoid(u, v, w, 0.004, 0.004, 0, 0.0085, 0.031, 0.018);
  const lobe = ellipsoid(u, v, w, 0.003, -0.02, 0.003, 0.0065, 0.011, 0.01);
  let d = smoothUnion(shell, lobe, 0.006);
  // Concha: the bowl that leads into the ear canal.
  const concha = ellipsoid(u, v, w, 0.0135, -0.002, 0.002, 0.0075, 0.016, 0.0095);
  d = smoothSubtract(d, concha, 0.004);
  // Root of the ear, where it grows from the side of the head.
  const root = ellipsoid(u, v, w, -0.004, -0.003, 0.006, 0.009, 0.018, 0.009);
  return smoothUnion(d, root, 0.006);
}

/** Signed distance from (x, y, z) to the mannequin's skin, in metres. */
export function mannequinSdf(x: number, y: number, z: number): number {
  const ax = Math.abs(x);

  // Cranium and forehead.
  let d = ellipsoid(ax, y, z, 0, 0.024, -0.012, 0.074, 0.09, 0.095);
  d = smoothUnion(d, ellipsoid(ax, y, z, 0, 0.056, -0.008, 0.07, 0.058, 0.086), 0.045);
  d = smoothUnion(d, ellipsoid(ax, y, z, 0, 0.042, 0.024, 0.064, 0.062, 0.07), 0.02);
  d = smoothUnion(d, ellipsoid(ax, y, z, 0, 0.052, 0.034, 0.056, 0.042, 0.058), 0.03);

  // Mid face and jaw: the maxilla block, the mandible from each hinge to the chin.
  d = smoothUnion(d, ellipsoid(ax, y, z, 0, -0.02, 0.032, 0.053, 0.06, 0.062), 0.025);
  if (!beyond(ax, y, z, 0.037, -0.055, 0.025, 0.066, d + 0.022)) {
    d = smoothUnion(d, roundCone(ax, y, z, 0.054, -0.034, -0.012, 0.02, -0.084, 0.068, 0.018, 0.014), 0.02);
  }
  if (!beyond(ax, y, z, 0, -0.081, 0.077, 0.017, d + 0.02)) {
    d = smoothUnion(d, sphere(ax, y, z, 0, -0.081, 0.077, 0.017), 0.02);
  }

  // Neck, from under the skull down to a rounded cut.
  if (y < 0.0) {
    d = smoothUnion(d, roundedCylinder(ax, y, z, 0, -0.024, 0.05, -0.118, -0.03, 0.012), 0.028);
  }

  // Everything below is on the face or the ears; most of the grid is far from both.
  if (z > 0 && !beyond(ax, y, z, 0, -0.01, 0.085, 0.085, d + 0.02)) {
    // Cheekbones.
    if (!beyond(ax, y, z, 0.046, 0.006, 0.06, 0.024, d + 0.016)) {
      d = smoothUnion(d, ellipsoid(ax, y, z, 0.046, 0.006, 0.06, 0.02, 0.013, 0.024), 0.016);
    }
    // Brow ridge, then the eye sockets under it, then the eyeballs in them.
    if (!beyond(ax, y, z, 0.028, 0.037, 0.08, 0.026, d + 0.016)) {
      d = smoothUnion(d, ellipsoid(ax, y, z, 0.028, 0.037, 0.08, 0.026, 0.009, 0.013), 0.016);
    }
    if (!beyond(ax, y, z, 0.031, 0.02, 0.093, 0.017, 0.012 - d)) {
      d = smoothSubtract(d, ellipsoid(ax, y, z, 0.031, 0.02, 0.093, 0.016, 0.012, 0.016), 0.012);
    }
    if (!beyond(ax, y, z, 0.031, 0.019, 0.072, 0.0125, d + 0.01)) {
      d = smoothUnion(d, sphere(ax, y, z, 0.031, 0.019, 0.072, 0.0125), 0.01);
    }
    // Nose: bridge, tip, wings.
    if (!beyond(ax, y, z, 0, 0.002, 0.099, 0.042, d + 0.008)) {
      d = smoothUnion(d, roundCone(ax, y, z, 0, 0.024, 0.088, 0, -0.02, 0.109, 0.0065, 0.0095), 0.008);
      d = smoothUnion(d, sphere(ax, y, z, 0, -0.022, 0.106, 0.011), 0.006);
      d = smoothUnion(d, ellipsoid(ax, y, z, 0.011, -0.027, 0.097, 0.0075, 0.0068, 0.008), 0.006);
    }
    // Lips, parted by a shallow groove.
    if (!beyond(ax, y, z, 0, -0.051, 0.093, 0.03, d + 0.008)) {
      d = smoothUnion(d, ellipsoid(ax, y, z, 0, -0.046, 0.091, 0.02, 0.0065, 0.0095), 0.008);
      d = smoothUnion(d, ellipsoid(ax, y, z, 0, -0.058, 0.089, 0.017, 0.0068, 0.0095), 0.008);
      d = smoothSubtract(d, roundCone(ax, y, z, 0, -0.052, 0.1, 0.019, -0.0525, 0.092, 0.0022, 0.0018), 0.004);
    }
  }

  // Ears.
  if (!beyond(ax, y, z, EAR_CX, EAR_CY, EAR_CZ, 0.04, d + 0.006)) {
    d = smoothUnion(d, ear(ax, y, z), 0.006);
  }
  return d;
}
