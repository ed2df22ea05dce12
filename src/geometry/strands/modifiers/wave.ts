import type { KeyStrandSampling } from '../sampleKeyStrand';
import type { MemberStrand } from './MemberStrand';

/**
 * A planar wave: every point after the root moves amplitude[j] × sin(ω s + phase)
 * along one direction of the styling frame, `direction` radians from the
 * key strand's normal toward its binormal (s: metres along the key strand).
 * All members of a wisp wave in step, so the wisp waves as one.
 */
export function wave(member: MemberStrand, key: KeyStrandSampling, amplitude: Float64Array, omega: number, phase: number, direction: number): void {
  const normal = member.normal;
  const binormal = member.binormal;
  const along = member.along;
  const cd = Math.cos(direction);
  const sd = Math.sin(direction);
  const metresPerAlong = key.length / (key.fine - 1);
  const stepped = member.uniform && member.count > 1;
  const step = stepped ? omega * along[1]! * metresPerAlong : 0;
  const cs = Math.cos(step);
  const sn = Math.sin(step);
  // sin and cos of the angle at point j, stepped by rotation when the points are even.
  let s = Math.sin(phase + step);
  let c = Math.cos(phase + step);
  const count = member.count;
  for (let j = 1; j < count; j++) {
    if (!stepped) s = Math.sin(phase + omega * along[j]! * metresPerAlong);
    const a = amplitude[j]! * s;
    normal[j] = normal[j]! + a * cd;
    binormal[j] = binormal[j]! + a * sd;
    if (stepped) {
      const s2 = s * cs + c * sn;
      c = c * cs - s * sn;
      s = s2;
    }
  }
}
