/**
 * How wide to draw an imported groom so it covers the scalp like real hair.
 * A film groom holds 100k+ strands; files often hold a tenth of that (an
 * 11,400-strand groom stands for a full head), and drawn at a real hair's
 * 80 µm such a groom reads as a thin veil with the scalp showing. Coverage
 * grows with strands × width, so a groom of density d draws 150/d times as
 * wide as a real head's 150 strands per cm² would.
 */

/** Strands per cm² of a real scalp. */
export const REAL_SCALP_DENSITY = 150;
/** The widest a groom is drawn, as a multiple of the style's strand width: past this, a sparse groom (guides alone) wants members grown, not wider strands. */
export const MAX_WIDTH_SCALE = 20;
/** The drawn width a user may choose, as a multiple of the style's strand width: least and most. */
export const DRAWN_WIDTH_SCALE = [0.05, 100] as const;
/** Cell sides tried for the root area, metres: the first whose occupied cells hold enough roots each to outline the area. */
const CELLS = [0.005, 0.01, 0.02, 0.04] as const;
/** Roots an occupied cell holds on average before its area is trusted: fewer, and the cells trace the roots rather than the patch they grow from. */
const ROOTS_PER_CELL = 4;
/** Cubes a surface cuts per cell² of its area, on average over orientations (|nx| + |ny| + |nz| averages 1.5). */
const CUBES_PER_AREA = 1.5;

/** Strands per cm² over the scalp the roots (xyz per strand, head metres) grow from, or 0 for no roots. */
export function rootDensity(roots: Float32Array): number {
  const count = Math.floor(roots.length / 3);
  if (count === 0) return 0;
  let occupied = 0;
  let side: number = CELLS[CELLS.length - 1];
  for (const cell of CELLS) {
    const cells = new Set<number>();
    for (let i = 0; i < count; i++) {
      // Cells indexed within ±2.6 m of the origin at 5 mm (1024 a side), which holds any head.
      const x = Math.floor(roots[i * 3]! / cell) & 1023;
      const y = Math.floor(roots[i * 3 + 1]! / cell) & 1023;
      const z = Math.floor(roots[i * 3 + 2]! / cell) & 1023;
      cells.add((x << 20) | (y << 10) | z);
    }
    occupied = cells.size;
    side = cell;
    if (count / occupied >= ROOTS_PER_CELL) break;
  }
  const areaCm2 = (occupied * side * side * 1e4) / CUBES_PER_AREA;
  return count / areaCm2;
}

/** The multiple of the style's strand width that makes strands of this density (per cm²) cover like a real scalp: 1 for a real head's or denser. */
export function coveringWidthScale(density: number): number {
  if (!(density > 0)) return 1;
  return Math.min(MAX_WIDTH_SCALE, Math.max(1, REAL_SCALP_DENSITY / density));
}
