import type { MemberStrand } from './MemberStrand';

/** m: the shortest a cut leaves a strand (a strand cannot vanish: its wisp's strand count is fixed by its roots). */
export const SHORTEST_CUT = 0.001;

/** Metres along the polyline `points` (xyz each, `count` of them), per point, into `lengths`; returns the whole length. */
function polylineLengths(points: Float32Array, count: number, lengths: Float64Array): number {
  lengths[0] = 0;
  let total = 0;
  for (let j = 1; j < count; j++) {
    const o = j * 3;
    const dx = points[o]! - points[o - 3]!;
    const dy = points[o + 1]! - points[o - 2]!;
    const dz = points[o + 2]! - points[o - 1]!;
    total += Math.sqrt(dx * dx + dy * dy + dz * dz);
    lengths[j] = total;
  }
  return total;
}

/**
 * Shortens the member to `keep` metres along its polyline (`lengths`), if
 * it is longer: its points are spread evenly again over what is kept (the
 * same number of points, so the renderer's layout stays), each taking
 * where it reads along the key strand, its spread and its displacement
 * from where it falls between two of the old points.
 */
function keepLength(member: MemberStrand, keep: number, lengths: Float64Array, scratch: Float64Array): void {
  const count = member.count;
  const fields = member.fields;
  // scratch: the fields as they were, one after another.
  fields.forEach((field, q) => scratch.set(field, q * count));
  let segment = 1;
  for (let k = 1; k < count; k++) {
    const target = (keep * k) / (count - 1);
    while (segment < count - 1 && lengths[segment]! < target) segment++;
    const l0 = lengths[segment - 1]!;
    const l1 = lengths[segment]!;
    const t = l1 > l0 ? Math.min(1, Math.max(0, (target - l0) / (l1 - l0))) : 0;
    for (let q = 0; q < 4; q++) {
      const a = q * count + segment - 1;
      fields[q]![k] = scratch[a]! + t * (scratch[a + 1]! - scratch[a]!);
    }
  }
  member.relaid();
}

/**
 * Trims the member where it first crosses the plane through `origin` with
 * unit `normal` (the side the normal points to is cut away). `points` is
 * where the member's points are now (xyz each). A member whose root is
 * already beyond the plane keeps the shortest stub.
 */
export function cutAtPlane(
  member: MemberStrand,
  points: Float32Array,
  origin: readonly [number, number, number],
  normal: readonly [number, number, number],
  lengths: Float64Array,
  scratch: Float64Array,
): void {
  const side = (j: number): number =>
    (points[j * 3]! - origin[0]) * normal[0] + (points[j * 3 + 1]! - origin[1]) * normal[1] + (points[j * 3 + 2]! - origin[2]) * normal[2];
  let before = side(0);
  const total = polylineLengths(points, member.count, lengths);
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
