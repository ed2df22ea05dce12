import type { RowRange } from './RowRanges';

/** Clip-space x of a sliver's far corner: a power of two, exact in float32. */
const FAR = 2 ** 20;

/**
 * Writes the triangles that cover exactly the texels of `ranges` (point
 * indices [from, to), `width` texels a row, `rows` rows) into `out`, xyz
 * per corner in clip space; returns the corners written. `out` needs room
 * for 27 floats a range.
 *
 * Each is a sliver, not a pair of triangles: in software every 2x2 pixel
 * quad a shared diagonal crosses is shaded once for either side. Whole rows
 * are one triangle whose bottom edge runs along the first row and whose top
 * runs from the last row at the left edge to a point far off to the right:
 * the part on screen (x ≤ 1) is the band, its top edge off by under a
 * hundredth of a pixel over the 4096 texels. The part of a row a range
 * starts or ends in is one row high, so one triangle covers it too: pixel
 * centres lie only on the row's middle line, where a triangle twice as wide
 * at its base as the run is exactly as wide as the run. A wisp's strands
 * rarely start or end on a row's edge, and its preview strands are about a
 * row of points: rows rounded out would shade half as many texels again.
 */
export function frameSlivers(ranges: readonly RowRange[], width: number, rows: number, out: Float32Array): number {
  const x = (column: number): number => (column / width) * 2 - 1;
  const y = (row: number): number => (row / rows) * 2 - 1;
  let v = 0;
  const corner = (cx: number, cy: number): void => {
    out[v * 3] = cx;
    out[v * 3 + 1] = cy;
    out[v * 3 + 2] = 0;
    v++;
  };
  /** Columns [from, to) of one row. */
  const part = (row: number, from: number, to: number): void => {
    if (to <= from) return;
    const left = x(from);
    const right = to >= width ? FAR : left + 2 * (x(to) - left);
    corner(left, y(row));
    corner(right, y(row));
    corner(left, y(row + 1));
  };
  /** Whole rows [from, to). */
  const whole = (from: number, to: number): void => {
    if (to <= from) return;
    corner(-1, y(from));
    corner(FAR, y(from));
    corner(-1, y(to));
  };
  const limit = width * rows;
  for (const range of ranges) {
    const from = Math.max(0, range.from);
    const to = Math.min(limit, range.to);
    if (to <= from) continue;
    const firstRow = Math.floor(from / width);
    const lastRow = Math.floor((to - 1) / width);
    const startColumn = from - firstRow * width;
    const endColumn = to - lastRow * width;
    if (firstRow === lastRow) {
      if (startColumn === 0 && endColumn === width) whole(firstRow, firstRow + 1);
      else part(firstRow, startColumn, endColumn);
      continue;
    }
    const wholeFrom = startColumn === 0 ? firstRow : firstRow + 1;
    const wholeTo = endColumn === width ? lastRow + 1 : lastRow;
    if (startColumn !== 0) part(firstRow, startColumn, width);
    whole(wholeFrom, wholeTo);
    if (endColumn !== width) part(lastRow, 0, endColumn);
  }
  return v;
}
