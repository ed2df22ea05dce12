import type { ScalpMask } from '../ScalpMask';
import { BrushTool } from './BrushTool';
import type { ToolContext } from './Tool';

/**
 * Painting where hair grows on an imported head: a drag over the head adds
 * scalp under the brush (or, erasing, takes it away). The mask is applied
 * by the app (it rebuilds the head), so a stroke makes no undo step.
 */
export function scalpPaintTool(c: ToolContext, mask: ScalpMask): BrushTool<true> {
  return new BrushTool<true>(c, {
    label: null,
    target: 'head',
    spacing: 0,
    ownRadius: () => mask.radius,
    start: () => true,
    dab: (_stroke, hit) => mask.paint(hit.at),
  });
}
