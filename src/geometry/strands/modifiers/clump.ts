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
  for (let j = 1; j < member.count; j++) {
    const c = strength[j]!;
    if (c === 0) continue;
    const at = member.along[j]!;
    let i = at | 0;
    if (i > last) i = last;
    const a = at - i;
    const i3 = i * 3;
    const o = j * 3;
    for (let q = 0; q < 3; q++) {
      const target = kp[i3 + q]! + a * (kp[i3 + 3 + q]! - kp[i3 + q]!);
      p[o + q] = p[o + q]! + c * (target - p[o + q]!);
    }
  }
}
