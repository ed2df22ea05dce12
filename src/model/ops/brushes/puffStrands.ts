import type { HairStyle, Vec3 } from '../../HairStyle';
import { anchorNormal } from '../../scalpAnchor';
import type { BrushDab } from './BrushDab';
import { settleStrand } from './settleKeyStrand';
import { arcFractions, editKeyStrands, segmentLengths, strandsUnderBrush } from './strandsUnderBrush';

/**
 * Puff: stands the key strands under the dab up from the scalp, as
 * back-combing the roots does. Each span turns toward the scalp normal at
 * the root by strength × radial weight × (1 − s)² (s: its start's arc
 * fraction), so the lift is strongest at the root and the tip mostly
 * follows; the strand is laid out again from the root with its span
 * lengths. Puff acts at the root by nature, so the dab's root falloff,
 * which holds the root, does not apply.
 */
export function puffStrands(style: HairStyle, dab: BrushDab): HairStyle {
  if (!(dab.strength > 0)) return style;
  return editKeyStrands(style, strandsUnderBrush(style, dab), ({ wisp, weight, samples }) => {
    const old = wisp.keyStrand;
    const n = anchorNormal(dab.head, wisp.triangles[0]!);
    const s = arcFractions(samples);
    // A direction per span, written as a strand whose spans point that way (the 'directions' relay reads only those).
    const directions: Vec3[] = [old[0]!];
    for (let i = 1; i < old.length; i++) {
      const a = old[i - 1]!;
      const b = old[i]!;
      const l = Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]) || 1;
      const d: Vec3 = [(b[0] - a[0]) / l, (b[1] - a[1]) / l, (b[2] - a[2]) / l];
      const f = dab.strength * weight * (1 - s[i - 1]!) ** 2;
      const last = directions[i - 1]!;
      directions.push([last[0] + d[0] + f * (n[0] - d[0]), last[1] + d[1] + f * (n[1] - d[1]), last[2] + d[2] + f * (n[2] - d[2])]);
    }
    return settleStrand(dab.head, directions, old, segmentLengths(old), 'directions', null);
  });
}
