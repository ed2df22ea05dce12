import { anchorNormal } from '../../model/scalpAnchor';
import { setDensity } from '../../model/ops';
import type { PointerInfo } from '../ScreenSpace';
import { beginEdit, endEdit, type Tool, type ToolContext } from './Tool';

/** What a brush stroke does to the triangles it passes over. */
type Stroke = 'add' | 'remove';

/** The scalp triangles under the pointer's brush, or null off the scalp. */
export function brushAt(c: ToolContext, p: PointerInfo): { triangles: number[]; at: [number, number, number]; triangle: number } | null {
  const ndc = c.screen.ndc(p.x, p.y);
  const hit = c.picker.pickScalp(c.screen.camera, ndc.x, ndc.y, { width: c.screen.width, height: c.screen.height });
  if (!hit) return null;
  return { triangles: c.picker.brush(hit.triangle, hit.point, c.state.brushRadius), at: [hit.point.x, hit.point.y, hit.point.z], triangle: hit.triangle };
}

/** Shows the brush ring where the pointer is over the scalp. */
export type BrushCursor = (at: [number, number, number] | null, normal: [number, number, number] | null) => void;

/** The brush ring on the scalp under the pointer, facing out of it, or hidden off the scalp. */
export function showBrush(c: ToolContext, cursor: BrushCursor, brush: ReturnType<typeof brushAt>): void {
  if (!brush) cursor(null, null);
  else cursor(brush.at, anchorNormal(c.head, brush.triangle) as [number, number, number]);
}

/**
 * Selecting scalp triangles: a click picks the front-most scalp triangle
 * under the cursor (and the brush around it); a drag paints. A plain stroke
 * replaces the selection, Shift adds to it, Alt removes from it.
 */
export class ScalpTool implements Tool {
  private stroke: Stroke | null = null;

  constructor(
    private readonly c: ToolContext,
    private readonly cursor: BrushCursor,
  ) {}

  down(p: PointerInfo): boolean {
    const brush = brushAt(this.c, p);
    if (!brush) return false;
    this.stroke = p.alt ? 'remove' : 'add';
    const selection = this.c.state.triangles;
    if (!p.alt && !p.shift) selection.clear();
    // The clicked triangle first: it anchors a wisp grown from the selection.
    this.paint([brush.triangle, ...brush.triangles]);
    return true;
  }

  move(p: PointerInfo): void {
    const brush = brushAt(this.c, p);
    this.showCursor(brush);
    if (brush && this.stroke) this.paint(brush.triangles);
  }

  up(): void {
    this.stroke = null;
  }

  hover(p: PointerInfo | null): void {
    this.showCursor(p ? brushAt(this.c, p) : null);
  }

  cancel(): void {
    this.stroke = null;
  }

  private paint(triangles: readonly number[]): void {
    const selection = this.c.state.triangles;
    for (const t of triangles) {
      if (this.stroke === 'remove') selection.delete(t);
      else selection.add(t);
    }
    this.c.state.changed();
  }

  private showCursor(brush: ReturnType<typeof brushAt>): void {
    showBrush(this.c, this.cursor, brush);
  }
}

/**
 * Painting hair density onto the scalp ("hair density specified for
 * different scalp regions"): a stroke sets the brush's density on every
 * triangle it passes over, as one undo step.
 */
export class DensityTool implements Tool {
  private painted: Set<number> | null = null;

  constructor(
    private readonly c: ToolContext,
    private readonly cursor: BrushCursor,
  ) {}

  down(p: PointerInfo): boolean {
    const brush = brushAt(this.c, p);
    if (!brush) return false;
    this.painted = new Set();
    beginEdit(this.c, 'Paint density');
    this.paint(brush.triangles);
    return true;
  }

  move(p: PointerInfo): void {
    const brush = brushAt(this.c, p);
    showBrush(this.c, this.cursor, brush);
    if (brush && this.painted) this.paint(brush.triangles);
  }

  up(): void {
    if (!this.painted) return;
    this.painted = null;
    endEdit(this.c, true);
  }

  hover(p: PointerInfo | null): void {
    showBrush(this.c, this.cursor, p ? brushAt(this.c, p) : null);
  }

  cancel(): void {
    if (!this.painted) return;
    this.painted = null;
    endEdit(this.c, false);
  }

  private paint(triangles: readonly number[]): void {
    const painted = this.painted!;
    const before = painted.size;
    for (const t of triangles) painted.add(t);
    if (painted.size === before && before > 0) return;
    const density = this.c.state.brushDensity;
    const all = [...painted];
    // Applied to the document as the stroke found it, with every triangle painted so far.
    this.c.session.update((doc) => setDensity(doc, { head: this.c.head, triangles: all, density }));
  }
}
