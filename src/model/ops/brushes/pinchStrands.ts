import type { HairStyle, Vec3 } from '../../HairStyle';
import type { BrushDab } from './BrushDab';
import { settleStrand } from './settleKeyStrand';
import { arcFractions, brushCylinder, editKeyStrands, rootFalloff, segmentLengths, strandsUnderBrush } from './strandsUnderBrush';

/** Of the way to the brush line a full-strength dab draws a point right under the centre: a stroke gathers, a dab does not snap. */
export const PINCH_RATE = 0.3;

/**
 * Pinch: gathers the key strands under the dab toward the brush line (the
 * centre of the circle on screen). Each control point moves squarely
 * toward the line by strength × radial weight × root falloff × PINCH_RATE;
 * then the spans get their old lengths back from the root outward
 * (follow-the-leader) and the spline its old length, so pinched hair bends
 * toward the line rather than stretching to it.
 */
export function pinchStrands(style: HairStyle, dab: BrushDab): HairStyle {
  if (!(dab.strength > 0)) return style;
  const c = brushCylinder(dab);
  return editKeyStrands(style, strandsUnderBrush(style, dab), ({ wisp, weight, samples }) => {
    const old = wisp.keyStrand;
    const s = arcFractions(samples);
    const moved = old.map((p, i): Vec3 => {
      const f = i === 0 ? 0 : dab.strength * weight * rootFalloff(dab.falloff, s[i]!) * PINCH_RATE;
      if (f === 0) return p;
      const along = (p[0] - c.cx) * c.ax + (p[1] - c.cy) * c.ay + (p[2] - c.cz) * c.az;
      const foot: Vec3 = [c.cx + along * c.ax, c.cy + along * c.ay, c.cz + along * c.az];
      return [p[0] + f * (foot[0] - p[0]), p[1] + f * (foot[1] - p[1]), p[2] + f * (foot[2] - p[2])];
    });
    if (moved.every((p, i) => p === old[i])) return null;
    return settleStrand(dab.head, moved, old, segmentLengths(old), 'follow', samples.length);
  });
}
