import type { Vec3, WispId } from '../../model/HairStyle';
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
  /**
   * The stroke under way: where it was last sampled, and which wisp owns each
   * triangle (combing changes no triangles, so the first document tells).
   */
  private stroke: { last: Vec3; owners: Int32Array } | null = null;

  constructor(
    private readonly c: ToolContext,
    private readonly cursor: BrushCursor,
  ) {}

  down(p: PointerInfo): boolean {
    const brush = brushAt(this.c, p);
    if (!brush) return false;
    this.stroke = { last: brush.at, owners: triangleOwners(this.c.session.current, this.c.head) };
    beginEdit(this.c, 'Comb');
    return true;
  }

  move(p: PointerInfo): void {
    const brush = brushAt(this.c, p);
    showBrush(this.c, this.cursor, brush);
    const stroke = this.stroke;
    if (!brush || !stroke) return;
    const d: Vec3 = [brush.at[0] - stroke.last[0], brush.at[1] - stroke.last[1], brush.at[2] - stroke.last[2]];
    if (Math.hypot(...d) < MIN_STEP) return;
    stroke.last = brush.at;
    const wispIds = this.wispsUnder(stroke.owners, brush.triangles);
    if (wispIds.length === 0) return;
    // Each step combs what is under the brush now, on top of what the stroke has done so far.
    this.c.session.accumulate((doc) => combWisps(doc, { head: this.c.head, wispIds, direction: d }), wispIds);
  }

  up(): void {
    if (!this.stroke) return;
    this.stroke = null;
    endEdit(this.c, true);
  }

  hover(p: PointerInfo | null): void {
    showBrush(this.c, this.cursor, p ? brushAt(this.c, p) : null);
  }

  cancel(): void {
    if (!this.stroke) return;
    this.stroke = null;
    endEdit(this.c, false);
  }

  /** Wisps growing on the scalp under the brush. */
  private wispsUnder(owners: Int32Array, triangles: readonly number[]): WispId[] {
    const wisps = this.c.session.current.wisps;
    const found = new Set<number>();
    for (const t of triangles) if (owners[t]! >= 0) found.add(owners[t]!);
    return [...found].map((w) => wisps[w]!.id);
  }
}
