import type { HairStyle, Vec3 } from '../../HairStyle';
import type { BrushDab } from './BrushDab';
import { settleStrand } from './settleKeyStrand';
import { arcFractions, editKeyStrands, rootFalloff, segmentLengths, strandsUnderBrush } from './strandsUnderBrush';

/**
 * Smooth: relaxes the bends of the key strands under the dab. Each interior
 * control point moves toward its neighbours' average by strength × radial
 * weight × root falloff; the strand is then laid out again from the root
 * along the relaxed directions with its old span lengths (rescaled until
 * its spline is as long as it was), so smoothing straightens hair without
 * shortening it (a Laplacian step alone pulls the ends in every dab).
 */
export function smoothStrands(style: HairStyle, dab: BrushDab): HairStyle {
  if (!(dab.strength > 0)) return style;
  return editKeyStrands(style, strandsUnderBrush(style, dab), ({ wisp, weight, samples }) => {
    const old = wisp.keyStrand;
    if (old.length < 3) return null;
    const s = arcFractions(samples);
    // Jacobi: every point relaxes toward its neighbours as they were, so the result does not depend on the order.
    const moved = old.map((p, i): Vec3 => {
      if (i === 0 || i === old.length - 1) return p;
      const f = dab.strength * weight * rootFalloff(dab.falloff, s[i]!);
      const a = old[i - 1]!;
      const b = old[i + 1]!;
      return [p[0] + f * ((a[0] + b[0]) / 2 - p[0]), p[1] + f * ((a[1] + b[1]) / 2 - p[1]), p[2] + f * ((a[2] + b[2]) / 2 - p[2])];
    });
    return settleStrand(dab.head, moved, old, segmentLengths(old), 'directions', samples.length);
  });
}
