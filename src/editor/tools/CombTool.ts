import type { HairStyle, Vec3, WispId } from '../../model/HairStyle';
import { triangleOwners } from '../ownership';
import { combWisps } from '../../model/ops';
import type { PointerInfo } from '../ScreenSpace';
import { brushAt, showBrush, type BrushCursor } from './ScalpTool';
import { beginEdit, endEdit, type Tool, type ToolContext } from './Tool';

/** m the pointer must travel over the scalp before its direction counts (a shorter step is mostly noise). */
const MIN_STEP = 0.003;

/**
 * Combing: drag over the head and the wisps whose scalp is under the brush
 * lie down along the skin the way the stroke goes, then hang under gravity —
 * how a smooth style is laid in one stroke per region instead of one control
 * point at a time. A whole stroke is one undo step.
 */
export class CombTool implements Tool {
  /** Where the stroke was last sampled, or null when no stroke is under way. */
  private last: Vec3 | null = null;
  private strokeStart: HairStyle | null = null;

  constructor(
    private readonly c: ToolContext,
    private readonly cursor: BrushCursor,
  ) {}

  down(p: PointerInfo): boolean {
    const brush = brushAt(this.c, p);
    if (!brush) return false;
    this.last = brush.at;
    this.strokeStart = this.c.session.current;
    beginEdit(this.c, 'Comb');
    return true;
  }

  move(p: PointerInfo): void {
    const brush = brushAt(this.c, p);
    showBrush(this.c, this.cursor, brush);
    if (!brush || !this.last) return;
    const d: Vec3 = [brush.at[0] - this.last[0], brush.at[1] - this.last[1], brush.at[2] - this.last[2]];
    if (Math.hypot(...d) < MIN_STEP) return;
    this.last = brush.at;
    const wispIds = this.wispsUnder(brush.triangles);
    if (wispIds.length === 0) return;
    // Each step combs what is under the brush now, on top of what the stroke has done so far.
    this.c.session.accumulate((doc) => combWisps(doc, { head: this.c.head, wispIds, direction: d }), wispIds);
  }

  up(): void {
    if (!this.last) return;
    this.last = null;
    this.strokeStart = null;
    endEdit(this.c, true);
  }

  hover(p: PointerInfo | null): void {
    showBrush(this.c, this.cursor, p ? brushAt(this.c, p) : null);
  }

  cancel(): void {
    if (!this.last) return;
    this.last = null;
    this.strokeStart = null;
    endEdit(this.c, false);
  }

  /** Wisps growing on the scalp under the brush (combing changes no triangles, so the stroke's first document tells who owns what). */
  private wispsUnder(triangles: readonly number[]): WispId[] {
    const doc = this.c.session.current;
    const owner = triangleOwners(this.strokeStart ?? doc, this.c.head);
    const found = new Set<number>();
    for (const t of triangles) if (owner[t]! >= 0) found.add(owner[t]!);
    return [...found].map((w) => doc.wisps[w]!.id);
  }
}
