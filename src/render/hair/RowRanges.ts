/** Rows [from, to) of a texture (or, where said, points: texels in row order). */
export interface RowRange {
  readonly from: number;
  readonly to: number;
}

/**
 * The rows of a texture written since its last upload, as few disjoint
 * ranges as they make (touching ranges merge). A density dab regrows a few
 * wisps whose rows may lie far apart in the strand texture: each range is
 * sent, and its frames worked out, on its own, never the span between them.
 */
export class RowRanges {
  private ranges: RowRange[] = [];

  /** Marks rows [from, to) written. */
  add(from: number, to: number): void {
    if (to <= from) return;
    const kept: RowRange[] = [];
    let lo = from;
    let hi = to;
    for (const r of this.ranges) {
      if (r.to < lo || r.from > hi) kept.push(r);
      else {
        lo = Math.min(lo, r.from);
        hi = Math.max(hi, r.to);
      }
    }
    kept.push({ from: lo, to: hi });
    kept.sort((a, b) => a.from - b.from);
    this.ranges = kept;
  }

  /** The ranges marked so far, in row order, and forgets them. */
  take(): RowRange[] {
    const ranges = this.ranges;
    this.ranges = [];
    return ranges;
  }
}
