import { BrushTool } from './BrushTool';
import type { ToolContext } from './Tool';

/** What a selection stroke does to the triangles it passes over. */
type Selecting = 'add' | 'remove';

/**
 * Selecting scalp triangles: a click picks the front-most scalp triangle
 * under the cursor (and the brush around it); a drag paints. A plain stroke
 * replaces the selection, Shift adds to it, Alt removes from it. Selection
 * is view state, so a stroke makes no undo step.
 */
export function scalpTool(c: ToolContext): BrushTool<Selecting> {
  const paint = (how: Selecting, triangles: readonly number[]): void => {
    const selection = c.state.triangles;
    for (const t of triangles) {
      if (how === 'remove') selection.delete(t);
      else selection.add(t);
    }
    c.state.changed();
  };
  return new BrushTool<Selecting>(c, {
    label: null,
    target: 'scalp',
    spacing: 0,
    start(_hit, p) {
      if (!p.alt && !p.shift) c.state.triangles.clear();
      return p.alt ? 'remove' : 'add';
    },
    // The clicked triangle first: it anchors a wisp grown from the selection.
    dab: (how, hit, previous) => paint(how, previous ? hit.triangles : [hit.triangle, ...hit.triangles]),
  });
}
