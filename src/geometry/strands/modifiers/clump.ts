import type { KeyStrandSampling } from '../sampleKeyStrand';
import type { MemberStrand } from './MemberStrand';

/**
 * Draws the member toward the key strand: each point moves `strength[j]` of
 * the way to the key strand's point at the same place along it (1 puts it
 * on the key strand; the root stays on the scalp).
 */
export function clump(member: MemberStrand, key: KeyStrandSampling, strength: Float64Array): void {
  const kp = key.positions;
  const last = key.fine - 2;
  const p = member.points;
  const at0 = member.first;
  const along = member.along;
  const count = member.count;
  for (let j = 1; j < count; j++) {
    const c = strength[j]!;
    if (c === 0) continue;
    const at = along[j]!;
    let i = at | 0;
    if (i > last) i = last;
    const a = at - i;
    const i3 = i * 3;
    const o = at0 + j * 3;
    const x = p[o]!;
    const y = p[o + 1]!;
    const z = p[o + 2]!;
    p[o] = x + c * (kp[i3]! + a * (kp[i3 + 3]! - kp[i3]!) - x);
    p[o + 1] = y + c * (kp[i3 + 1]! + a * (kp[i3 + 4]! - kp[i3 + 1]!) - y);
    p[o + 2] = z + c * (kp[i3 + 2]! + a * (kp[i3 + 5]! - kp[i3 + 2]!) - z);
  }
}
