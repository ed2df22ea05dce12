import type { HairStyle, Vec3 } from '../../HairStyle';
import { combKeyStrand } from '../combWisps';
import type { StrokeDab } from './BrushDab';
import { settleStrand } from './settleKeyStrand';
import { arcFractions, editKeyStrands, rootFalloff, segmentLengths, strandsUnderBrush } from './strandsUnderBrush';

/** m: a stroke step shorter than this has no direction worth combing in. */
const MIN_STEP = 1e-6;

/**
 * Comb: the comb of combWisps as a brush. Each key strand under the dab
 * moves toward the strand the comb would make of it (combKeyStrand, in
 * the stroke's direction) by strength × radial weight × root falloff, and
 * gets its old spline length back, so a stroke of light dabs lays hair
 * down little by little without stretching it. At full strength, no
 * falloff and the strand under the centre it is exactly combKeyStrand.
 */
export function combStrands(style: HairStyle, dab: StrokeDab): HairStyle {
  const step: Vec3 = [dab.center[0] - dab.previous[0], dab.center[1] - dab.previous[1], dab.center[2] - dab.previous[2]];
  const l = Math.hypot(step[0], step[1], step[2]);
  if (!(dab.strength > 0) || !(l >= MIN_STEP)) return style;
  const direction: Vec3 = [step[0] / l, step[1] / l, step[2] / l];
  return editKeyStrands(style, strandsUnderBrush(style, dab), ({ wisp, weight, samples }) => {
    const old = wisp.keyStrand;
    const target = combKeyStrand(dab.head, wisp, direction, samples.length);
    const s = arcFractions(samples);
    const blended: Vec3[] = [old[0]!];
    for (let i = 1; i < old.length; i++) {
      const f = dab.strength * weight * rootFalloff(dab.falloff, s[i]!);
      const span = blendSpan(sub(old[i]!, old[i - 1]!), sub(target[i]!, target[i - 1]!), f);
      const p = blended[i - 1]!;
      blended.push([p[0] + span[0], p[1] + span[1], p[2] + span[2]]);
    }
    return settleStrand(dab.head, blended, old, segmentLengths(blended), 'directions', samples.length);
  });
}

function sub(a: Vec3, b: Vec3): Vec3 {
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
}

/**
 * The span `f` of the way from `a` to `b`: turned along the great circle,
 * its length blended. Blending positions instead would average two strands
 * that lie along the skull into a chord through it, which the push out of
 * the head then lengthens (a comb across the way hair lies was 6 % long).
 */
function blendSpan(a: Vec3, b: Vec3, f: number): Vec3 {
  if (f <= 0) return a;
  if (f >= 1) return b;
  const la = Math.hypot(a[0], a[1], a[2]);
  const lb = Math.hypot(b[0], b[1], b[2]);
  const ua: Vec3 = [a[0] / la, a[1] / la, a[2] / la];
  const ub: Vec3 = [b[0] / lb, b[1] / lb, b[2] / lb];
  const cos = Math.min(1, Math.max(-1, ua[0] * ub[0] + ua[1] * ub[1] + ua[2] * ub[2]));
  const angle = Math.acos(cos);
  const sin = Math.sin(angle);
  const length = la + f * (lb - la);
  // Nearly parallel, or opposite (no one great circle): a straight blend, which there is as good.
  const [wa, wb] = sin > 1e-6 ? [Math.sin((1 - f) * angle) / sin, Math.sin(f * angle) / sin] : [1 - f, f];
  const d: Vec3 = [wa * ua[0] + wb * ub[0], wa * ua[1] + wb * ub[1], wa * ua[2] + wb * ub[2]];
  const ld = Math.hypot(d[0], d[1], d[2]);
  if (!(ld > 1e-9)) return a;
  return [(d[0] / ld) * length, (d[1] / ld) * length, (d[2] / ld) * length];
}
