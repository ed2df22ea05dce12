import type { KeyStrandSampling } from '../sampleKeyStrand';
import type { MemberStrand } from './MemberStrand';
import { frameIndex } from './periodic';

/**
 * A planar wave: every point after the root moves amplitude[j] × sin(ω s + phase)
 * along one direction of the styling frame, `direction` radians from the
 * key strand's normal toward its binormal (s: metres along the key strand).
 * All members of a wisp wave in step, so the wisp waves as one.
 */
export function wave(member: MemberStrand, key: KeyStrandSampling, amplitude: Float64Array, omega: number, phase: number, direction: number): void {
  const p = member.points;
  const at0 = member.first;
  const f = key.frames;
  const top = key.fine - 1;
  const cd = Math.cos(direction);
  const sd = Math.sin(direction);
  const metresPerAlong = key.length / (key.fine - 1);
  const stepped = member.uniform && member.count > 1;
  const step = stepped ? omega * member.along[1]! * metresPerAlong : 0;
  const cs = Math.cos(step);
  const sn = Math.sin(step);
  // sin and cos of the angle at point j, stepped by rotation when the points are even.
  let s = Math.sin(phase + step);
  let c = Math.cos(phase + step);
  const count = member.count;
  for (let j = 1; j < count; j++) {
    if (!stepped) s = Math.sin(phase + omega * member.along[j]! * metresPerAlong);
    const a = amplitude[j]! * s;
    const o = at0 + j * 3;
    const q = frameIndex(member.along[j]!, top);
    p[o] = p[o]! + a * (cd * f[q + 3]! + sd * f[q + 6]!);
    p[o + 1] = p[o + 1]! + a * (cd * f[q + 4]! + sd * f[q + 7]!);
    p[o + 2] = p[o + 2]! + a * (cd * f[q + 5]! + sd * f[q + 8]!);
    if (stepped) {
      const s2 = s * cs + c * sn;
      c = c * cs - s * sn;
      s = s2;
    }
  }
}
