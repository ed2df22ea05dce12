import type { HairStyle } from '../../HairStyle';
import type { BrushDab } from './BrushDab';
import { controlPointsFor, keepOutOfHead, MIN_KEY_STRAND_LENGTH, trimKeyStrand } from './settleKeyStrand';
import { brushCylinder, editKeyStrands, radialWeight, strandsUnderBrush, type BrushCylinder, type StrandSamples } from './strandsUnderBrush';

/** Halvings that place the cut between two samples: 2⁻¹² of a millimetre-long step. */
const BISECTIONS = 12;
/** m: a cut that would take less than this off leaves the strand, so dabbing where a strand was just cut changes nothing. */
const LEAST_CUT = 1e-4;

/**
 * Cut: scissors. Each key strand under the dab is trimmed where its spline
 * first enters the brush's cylinder, searching out from the root (never
 * closer to it than MIN_KEY_STRAND_LENGTH), and its control points are
 * spread along what is left, so the new tip lies where the blades closed.
 * Scissors cut or do not: strength (above zero) and root falloff do not
 * change where.
 */
export function cutStrands(style: HairStyle, dab: BrushDab): HairStyle {
  if (!(dab.strength > 0)) return style;
  const c = brushCylinder(dab);
  return editKeyStrands(style, strandsUnderBrush(style, dab), ({ wisp, samples }) => {
    const at = entryLength(c, samples);
    if (at === null) return null;
    const old = wisp.keyStrand;
    return keepOutOfHead(dab.head, trimKeyStrand(old[0]!, samples, at, controlPointsFor(old.length, at)), null);
  });
}

/** Arc length (m) at which the sampled spline first enters the cylinder past the least length, or null where it does not before its tip. */
function entryLength(c: BrushCylinder, samples: StrandSamples): number | null {
  const p = samples.positions;
  const step = samples.length / (samples.count - 1);
  const inside = (k: number, u: number): boolean => {
    const o = k * 3;
    return radialWeight(c, p[o]! + u * (p[o + 3]! - p[o]!), p[o + 1]! + u * (p[o + 4]! - p[o + 1]!), p[o + 2]! + u * (p[o + 5]! - p[o + 2]!)) > 0;
  };
  const first = Math.ceil(MIN_KEY_STRAND_LENGTH / step);
  if (first >= samples.count - 1) return null;
  // Already inside where the search starts: the strand is cut as short as a brush may cut it.
  if (inside(first, 0)) return MIN_KEY_STRAND_LENGTH;
  for (let k = first; k < samples.count - 1; k++) {
    if (!inside(k, 1)) continue;
    let lo = 0;
    let hi = 1;
    for (let b = 0; b < BISECTIONS; b++) {
      const mid = (lo + hi) / 2;
      if (inside(k, mid)) hi = mid;
      else lo = mid;
    }
    const at = (k + hi) * step;
    return at < samples.length - LEAST_CUT ? at : null;
  }
  return null;
}
