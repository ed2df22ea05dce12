import type { Vec3, WispId } from '../../model/HairStyle';
import { combWisps } from '../../model/ops';
import { triangleOwners } from '../ownership';
import { BrushTool, type BrushHit } from './BrushTool';
import type { ToolContext } from './Tool';

/** m the pointer must travel over the scalp before its direction counts (a shorter step is mostly noise). */
const MIN_STEP = 0.003;

/**
 * Combing: drag over the head and the wisps whose scalp is under the brush
 * lie down along the skin the way the stroke goes, then hang under gravity —
 * how a smooth style is laid in one stroke per region instead of one control
 * point at a time. A whole stroke is one undo step.
 */
export function combTool(c: ToolContext): BrushTool<Int32Array> {
  return new BrushTool<Int32Array>(c, {
    label: 'Comb',
    target: 'scalp',
    spacing: MIN_STEP,
    radius: () => c.state.brushRadius,
    // Which wisp owns each triangle: combing changes no triangles, so the first document tells for the whole stroke.
    start: () => triangleOwners(c.session.current, c.head),
    dab(owners, hit, previous) {
      if (!previous) return;
      const direction: Vec3 = [hit.at[0] - previous.at[0], hit.at[1] - previous.at[1], hit.at[2] - previous.at[2]];
      const wispIds = wispsUnder(c, owners, hit);
      if (wispIds.length === 0) return;
      // Each step combs what is under the brush now, on top of what the stroke has done so far.
      c.session.accumulate((doc) => combWisps(doc, { head: c.head, wispIds, direction }), wispIds);
    },
  });
}

/** Wisps growing on the scalp under the brush. */
function wispsUnder(c: ToolContext, owners: Int32Array, hit: BrushHit): WispId[] {
  const wisps = c.session.current.wisps;
  const found = new Set<number>();
  for (const t of hit.triangles) if (owners[t]! >= 0) found.add(owners[t]!);
  return [...found].map((w) => wisps[w]!.id);
}
