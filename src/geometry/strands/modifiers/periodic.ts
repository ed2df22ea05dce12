import type { KeyStrandSampling } from '../sampleKeyStrand';
import type { MemberStrand } from './MemberStrand';

/**
 * Adds radius[j] × (cos θ, sin θ) to every point's (normal, binormal)
 * displacement after the root (faded in from 0 over the first `fadeIn`
 * metres), θ = phase + ω × (metres along the key strand): a helix around
 * the member's path (curl). When the points are evenly spaced the angle is
 * stepped by one rotation per point instead of a sine and cosine each.
 */
export function helix(member: MemberStrand, key: KeyStrandSampling, radius: Float64Array, fadeIn: number, phase: number, omega: number): void {
  const normal = member.normal;
  const binormal = member.binormal;
  const metresPerAlong = key.length / (key.fine - 1);
  const along = member.along;
  const stepped = member.uniform && member.count > 1;
  const step = stepped ? omega * along[1]! * metresPerAlong : 0;
  const cs = Math.cos(step);
  const sn = Math.sin(step);
  let c = Math.cos(phase + step);
  let s = Math.sin(phase + step);
  const count = member.count;
  for (let j = 1; j < count; j++) {
    const metres = along[j]! * metresPerAlong;
    if (!stepped) {
      c = Math.cos(phase + omega * metres);
      s = Math.sin(phase + omega * metres);
    }
    // Faded in over the first points only: past fadeIn the radius is the profile's.
    const r = metres < fadeIn ? radius[j]! * ease(metres / fadeIn) : radius[j]!;
    normal[j] = normal[j]! + r * c;
    binormal[j] = binormal[j]! + r * s;
    if (stepped) {
      const c2 = c * cs - s * sn;
      s = s * cs + c * sn;
      c = c2;
    }
  }
}

/** Smoothstep: 0 at 0, 1 at 1, flat at both ends (how a curl fades in from the root). */
export function ease(x: number): number {
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  return x * x * (3 - 2 * x);
}
