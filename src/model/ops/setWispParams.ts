import { deepFreeze } from '../deepFreeze';
import type { HairStyle, WispId, WispParams } from '../HairStyle';
import { LIMITS } from '../limits';
import { OpError } from './OpError';
import { requireNumber, requireWisp, withWisp } from './opChecks';

const OP = 'setWispParams';

/** Sets some of a wisp's generation parameters; the others keep their values. */
export function setWispParams(style: HairStyle, { wispId, params }: { readonly wispId: WispId; readonly params: Partial<WispParams> }): HairStyle {
  const w = requireWisp(OP, style, wispId);
  const wisp = style.wisps[w]!;
  const old = wisp.params;
  // Field by field, so an unknown key from a caller never reaches the document.
  const next: WispParams = {
    maxOffset: params.maxOffset === undefined ? old.maxOffset : requireNumber(OP, 'maxOffset', params.maxOffset, 0, LIMITS.maxOffset),
    offsetGrowth: params.offsetGrowth === undefined ? old.offsetGrowth : requireNumber(OP, 'offsetGrowth', params.offsetGrowth, 0, LIMITS.maxOffsetGrowth),
    lengthVariation:
      params.lengthVariation === undefined ? old.lengthVariation : requireNumber(OP, 'lengthVariation', params.lengthVariation, 0, LIMITS.maxLengthVariation),
    distribution: params.distribution === undefined ? old.distribution : requireDistribution(params.distribution),
  };
  if (
    next.maxOffset === old.maxOffset &&
    next.offsetGrowth === old.offsetGrowth &&
    next.lengthVariation === old.lengthVariation &&
    next.distribution === old.distribution
  ) {
    return style;
  }
  return deepFreeze(withWisp(style, w, { ...wisp, params: next }));
}

function requireDistribution(d: unknown): WispParams['distribution'] {
  if (d !== 'linear-offset' && d !== 'choe-ko') throw new OpError(OP, `distribution must be "linear-offset" or "choe-ko" (got ${String(d)})`);
  return d;
}
