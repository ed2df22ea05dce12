import type { MemberStrand } from './MemberStrand';

/** m: the shortest a cut leaves a strand (a strand cannot vanish: its wisp's strand count is fixed by its roots). */
export const SHORTEST_CUT = 0.001;

/** Metres along the member's polyline, per point, into `lengths`; returns the whole length. */
function polylineLengths(member: MemberStrand, lengths: Float64Array): number {
  const p = member.points;
  const at0 = member.first;
  lengths[0] = 0;
  let total = 0;
  for (let j = 1; j < member.count; j++) {
    const o = at0 + j * 3;
    const dx = p[o]! - p[o - 3]!;
    const dy = p[o + 1]! - p[o - 2]!;
    const dz = p[o + 2]! - p[o - 1]!;
    total += Math.sqrt(dx * dx + dy * dy + dz * dz);
    lengths[j] = total;
  }
  return total;
}

/**
 * Shortens the member to `keep` metres along its polyline, if it is longer:
 * its points are spread evenly again over what is kept (the same number of
 * points, so the renderer's layout stays), and where each reads along the
 * key strand with them.
 */
function keepLength(member: MemberStrand, keep: number, lengths: Float64Array, scratch: Float64Array): void {
  const count = member.count;
  const p = member.points;
  const along = member.along;
  // scratch: the points as they were (3 per point), then where they read along the key strand.
  const before = count * 3;
  const at0 = member.first;
  for (let i = 0; i < before; i++) scratch[i] = p[at0 + i]!;
  for (let j = 0; j < count; j++) scratch[before + j] = along[j]!;
  let segment = 1;
  for (let k = 1; k < count; k++) {
    const target = (keep * k) / (count - 1);
    while (segment < count - 1 && lengths[segment]! < target) segment++;
    const l0 = lengths[segment - 1]!;
    const l1 = lengths[segment]!;
    const t = l1 > l0 ? Math.min(1, Math.max(0, (target - l0) / (l1 - l0))) : 0;
    const a = (segment - 1) * 3;
    for (let q = 0; q < 3; q++) p[at0 + k * 3 + q] = scratch[a + q]! + t * (scratch[a + 3 + q]! - scratch[a + q]!);
    along[k] = scratch[before + segment - 1]! + t * (scratch[before + segment]! - scratch[before + segment - 1]!);
  }
  member.relaid();
}

/**
 * Trims the member where it first crosses the plane through `origin` with
 * unit `normal` (the side the normal points to is cut away). A member whose
 * root is already beyond the plane keeps the shortest stub.
 */
export function cutAtPlane(
  member: MemberStrand,
  origin: readonly [number, number, number],
  normal: readonly [number, number, number],
  lengths: Float64Array,
  scratch: Float64Array,
): void {
  const p = member.points;
  const at0 = member.first;
  const side = (j: number): number =>
    (p[at0 + j * 3]! - origin[0]) * normal[0] + (p[at0 + j * 3 + 1]! - origin[1]) * normal[1] + (p[at0 + j * 3 + 2]! - origin[2]) * normal[2];
  let before = side(0);
  const total = polylineLengths(member, lengths);
  if (before > 0) {
    keepLength(member, Math.min(total, SHORTEST_CUT), lengths, scratch);
    return;
  }
  for (let j = 1; j < member.count; j++) {
    const now = side(j);
    if (now > 0) {
      const t = before / (before - now);
      const keep = lengths[j - 1]! + t * (lengths[j]! - lengths[j - 1]!);
      keepLength(member, Math.max(Math.min(total, SHORTEST_CUT), keep), lengths, scratch);
      return;
    }
    before = now;
  }
}
