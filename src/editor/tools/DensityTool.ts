import { setDensity } from '../../model/ops';
import { BrushTool, withMirrorTwins } from './BrushTool';
import type { ToolContext } from './Tool';

/**
 * Painting hair density onto the scalp ("hair density specified for
 * different scalp regions"): a stroke sets the brush's density on every
 * triangle it passes over (and their mirror images in symmetry mode), as
 * one undo step. Only the wisps growing there regrow.
 */
export function densityTool(c: ToolContext): BrushTool<Set<number>> {
  return new BrushTool<Set<number>>(c, {
    label: 'Paint density',
    target: 'scalp',
    spacing: 0,
    start: () => new Set<number>(),
    dab(painted, hit) {
      const before = painted.size;
      for (const t of withMirrorTwins(c, hit.triangles)) painted.add(t);
      if (painted.size === before && before > 0) return;
      const density = c.state.brushDensity;
      const triangles = [...painted];
      // Applied to the document as the stroke found it, with every triangle painted so far.
      c.session.update((doc) => setDensity(doc, { head: c.head, triangles, density }));
    },
  });
}
