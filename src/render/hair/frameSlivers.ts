import type { RowRange } from './RowRanges';

/** Clip-space x of a sliver's far corner: a power of two, exact in float32. */
const FAR = 2 ** 20;

/**
 * Writes the triangles that cover exactly the frame texels of `ranges`
 * (point indices [from, to)) into `out`, xyz per corner in clip space;
 * returns the corners written. The frames are kept in pairs of points one
 * above the other (hair_frame_texel in hair_frame.glsl): `width` pairs a
 * band two rows high, `rows` rows in all (even). A range covers the pairs
 * its points are in, so the point beside it in a pair, which is worked
 * out again from the same points and maps, may be too. `out` needs room
 * for 27 floats a range.
 *
 * Each is a sliver, not a pair of triangles: in software every 2x2 pixel
 * quad a shared diagonal crosses is shaded once for either side.
 * - Whole bands are one triangle whose bottom edge runs along the first
 *   row and whose top runs from the last row at the left edge to a point
 *   far off to the right: the part on screen (x ≤ 1) is the bands, its top
 *   edge off by under a hundredth of a pixel over the 4096 texels.
 * - Part of a band is one triangle with a vertical left edge from a row
 *   below the band to a row above it, and its third corner to the right at
 *   the band's middle, placed so that on both of the band's rows the right
 *   edge crosses the pixel centres' line where the run ends. Its depth is
 *   the height over the band's middle in rows, so the near and far planes
 *   cut it to the band's two rows, and the cut polygon is shaded whole.
 */
export function frameSlivers(ranges: readonly RowRange[], width: number, rows: number, out: Float32Array): number {
  const x = (column: number): number => (column / width) * 2 - 1;
  const y = (row: number): number => (row / rows) * 2 - 1;
  let v = 0;
  const corner = (cx: number, cy: number, cz: number): void => {
    out[v * 3] = cx;
    out[v * 3 + 1] = cy;
    out[v * 3 + 2] = cz;
    v++;
  };
  /** Columns [from, to) of band `band` (rows 2 band and 2 band + 1). */
  const part = (band: number, from: number, to: number): void => {
    if (to <= from) return;
    const middle = 2 * band + 1;
    // At a quarter of the way from the middle to either end, a row's centre line, the right edge is at `to`.
    const reach = from + ((to - from) * 4) / 3;
    corner(x(from), y(middle - 2), -2);
    corner(x(reach), y(middle), 0);
    corner(x(from), y(middle + 2), 2);
  };
  /** Whole bands [from, to). */
  const whole = (from: number, to: number): void => {
    if (to <= from) return;
    corner(-1, y(2 * from), 0);
    corner(FAR, y(2 * from), 0);
    corner(-1, y(2 * to), 0);
  };
  const limit = width * (rows >> 1);
  for (const range of ranges) {
    const from = Math.max(0, range.from >> 1);
    const to = Math.min(limit, (range.to + 1) >> 1);
    if (to <= from) continue;
    const firstBand = Math.floor(from / width);
    const lastBand = Math.floor((to - 1) / width);
    const startColumn = from - firstBand * width;
    const endColumn = to - lastBand * width;
    if (firstBand === lastBand) {
      if (startColumn === 0 && endColumn === width) whole(firstBand, firstBand + 1);
      else part(firstBand, startColumn, endColumn);
      continue;
    }
    const wholeFrom = startColumn === 0 ? firstBand : firstBand + 1;
    const wholeTo = endColumn === width ? lastBand + 1 : lastBand;
    if (startColumn !== 0) part(firstBand, startColumn, width);
    whole(wholeFrom, wholeTo);
    if (endColumn !== width) part(lastBand, 0, endColumn);
  }
  return v;
}

/** Texel (row × `width` + column) where point `index`'s frame is kept: hair_frame_texel in hair_frame.glsl, for the tests that read frames back. */
export function frameTexel(index: number, width: number): number {
  const pair = index >> 1;
  return (2 * Math.floor(pair / width) + (index & 1)) * width + (pair % width);
}
