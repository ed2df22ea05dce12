import { deepFreeze } from '../deepFreeze';
import type { HairParams, HairStyle } from '../HairStyle';
import { LIMITS } from '../limits';
import { COLOUR_PATTERN } from '../styleSchema';
import { OpError } from './OpError';
import { requireInteger, requireNumber } from './opChecks';

const OP = 'setHairParams';

/**
 * Sets some of the style-wide hair parameters; the others keep their values.
 * It has no head, so it cannot check the strand budget: a larger densityScale
 * can push a style over LIMITS.totalStrands, which validateStyle then refuses.
 * The density UI must keep within expectedStrandCount (density.ts).
 */
export function setHairParams(style: HairStyle, { params }: { readonly params: Partial<HairParams> }): HairStyle {
  const old = style.hair;
  const next: HairParams = {
    colour: params.colour === undefined ? old.colour : requireColour(params.colour),
    strandWidth:
      params.strandWidth === undefined ? old.strandWidth : requireNumber(OP, 'strandWidth', params.strandWidth, LIMITS.minStrandWidth, LIMITS.maxStrandWidth),
    pointsPerStrand:
      params.pointsPerStrand === undefined
        ? old.pointsPerStrand
        : requireInteger(OP, 'pointsPerStrand', params.pointsPerStrand, LIMITS.minPointsPerStrand, LIMITS.maxPointsPerStrand),
    seed: params.seed === undefined ? old.seed : requireInteger(OP, 'seed', params.seed, 0, 0xffffffff),
    densityScale: params.densityScale === undefined ? old.densityScale : requireNumber(OP, 'densityScale', params.densityScale, 0, LIMITS.maxDensityScale),
  };
  if ((Object.keys(next) as (keyof HairParams)[]).every((key) => next[key] === old[key])) return style;
  return deepFreeze({ ...style, hair: next });
}

function requireColour(colour: unknown): string {
  if (typeof colour !== 'string' || !COLOUR_PATTERN.test(colour)) throw new OpError(OP, `colour must be "#rrggbb" (got ${String(colour)})`);
  return colour;
}
