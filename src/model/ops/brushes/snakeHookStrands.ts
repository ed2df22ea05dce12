import type { HairStyle, Vec3 } from '../../HairStyle';
import type { StrokeDab } from './BrushDab';
import { settleStrand } from './settleKeyStrand';
import { arcFractions, editKeyStrands, rootFalloff, segmentLengths, strandsUnderBrush } from './strandsUnderBrush';

/** Arc fraction the hook holds a strand at, at least: one grabbed by its roots is held a third of the way out, not at the root that cannot move. */
const MIN_HOLD = 1 / 3;

/**
 * Snake hook: grabs the key strands under the brush where it was
 * (`previous`) and drags them to where it is. The strand is held where it
 * passes nearest the brush: that point and everything beyond it toward the
 * tip move by the stroke's step × the strand's radial weight × strength;
 * between the root and the hold the move fades by the root falloff. A key
 * strand has few control points, far apart, so the hook holds the spline
 * under the ring, not only control points that happen to lie there.
 * Follow-the-leader from the root then drags the rest along, lengths kept.
 */
export function snakeHookStrands(style: HairStyle, dab: StrokeDab): HairStyle {
  const delta: Vec3 = [dab.center[0] - dab.previous[0], dab.center[1] - dab.previous[1], dab.center[2] - dab.previous[2]];
  if (!(dab.strength > 0) || !(Math.hypot(delta[0], delta[1], delta[2]) > 1e-9)) return style;
  const was = { ...dab, center: dab.previous };
  return editKeyStrands(style, strandsUnderBrush(style, was), ({ wisp, samples, weight, nearest }) => {
    const old = wisp.keyStrand;
    const s = arcFractions(samples);
    const hold = Math.max(MIN_HOLD, nearest / (samples.count - 1));
    const moved = old.map((p, i): Vec3 => {
      const f = i === 0 ? 0 : weight * rootFalloff(dab.falloff, Math.min(1, s[i]! / hold)) * dab.strength;
      return f === 0 ? p : [p[0] + f * delta[0], p[1] + f * delta[1], p[2] + f * delta[2]];
    });
    if (moved.every((p, i) => p === old[i])) return null;
    return settleStrand(dab.head, moved, old, segmentLengths(old), 'follow', samples.length);
  });
}
