/**
 * The layout of Cem Yuksel's HAIR format (cyHairFile.h in cyCodeBase), shared
 * by readHair and writeHair. All little-endian: a 128-byte header, then the
 * arrays its flags name, in flag order, packed with no padding.
 */

export const HAIR_SIGNATURE = 'HAIR';
export const HAIR_HEADER_BYTES = 128;
/** Offset and size of the header's free text (NUL-padded). */
export const HAIR_TEXT_OFFSET = 40;
export const HAIR_TEXT_BYTES = 88;

/** Header byte offsets. */
export const HAIR_HEADER = Object.freeze({
  strandCount: 4,
  pointCount: 8,
  arrays: 12,
  defaultSegments: 16,
  defaultThickness: 20,
  defaultTransparency: 24,
  defaultColour: 28,
});

/** Bits of the header's array flags; the arrays follow the header in this order. */
export const HAIR_ARRAYS = Object.freeze({
  segments: 1,
  points: 2,
  thickness: 4,
  transparency: 8,
  colours: 16,
});
export const HAIR_KNOWN_ARRAYS = 31;

/** The reference writer's defaults (cyHairFile's constructor): what Bangs_100.hair carries too. */
export const HAIR_DEFAULTS = Object.freeze({
  segments: 0,
  thickness: 1,
  transparency: 0,
  colour: Object.freeze([1, 1, 1] as const),
});

/** Bytes of a file with these counts and arrays: exactly header + arrays, as the reference writes. Exact for any u32 counts. */
export function hairFileBytes(strandCount: number, pointCount: number, arrays: number): number {
  let bytes = HAIR_HEADER_BYTES;
  if (arrays & HAIR_ARRAYS.segments) bytes += 2 * strandCount;
  if (arrays & HAIR_ARRAYS.points) bytes += 12 * pointCount;
  if (arrays & HAIR_ARRAYS.thickness) bytes += 4 * pointCount;
  if (arrays & HAIR_ARRAYS.transparency) bytes += 4 * pointCount;
  if (arrays & HAIR_ARRAYS.colours) bytes += 12 * pointCount;
  return bytes;
}

/** "segments, points and colours" for the arrays a flag word names. */
export function hairArrayNames(arrays: number): string {
  const names = (Object.keys(HAIR_ARRAYS) as (keyof typeof HAIR_ARRAYS)[]).filter((k) => arrays & HAIR_ARRAYS[k]);
  if (names.length <= 1) return names.join('');
  return `${names.slice(0, -1).join(', ')} and ${names[names.length - 1]!}`;
}
