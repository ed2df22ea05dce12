import type { MemberStrand } from './MemberStrand';

/**
 * Draws the member toward the key strand: each point moves `strength[j]` of
 * the way to the key strand's point at the same place along it (1 puts it
 * on the key strand; the root stays on the scalp). Measured from the key
 * strand, a point is its offset plus its displacement, so moving it that
 * share of the way scales both by 1 − strength.
 */
export function clump(member: MemberStrand, strength: Float64Array): void {
  const spread = member.spread;
  const normal = member.normal;
  const binormal = member.binormal;
  const count = member.count;
  for (let j = 1; j < count; j++) {
    const keep = 1 - strength[j]!;
    spread[j] = spread[j]! * keep;
    normal[j] = normal[j]! * keep;
    binormal[j] = binormal[j]! * keep;
  }
}
