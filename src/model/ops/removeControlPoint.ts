import { deepFreeze } from '../deepFreeze';
import type { HairStyle, WispId } from '../HairStyle';
import { LIMITS } from '../limits';
import { OpError } from './OpError';
import { requireInteger, requireSpacing, requireWisp, withWisp } from './opChecks';

const OP = 'removeControlPoint';

/** Removes control point `index` (1 … length − 1) from a key strand; the root and at least two points always remain. */
export function removeControlPoint(style: HairStyle, { wispId, index }: { readonly wispId: WispId; readonly index: number }): HairStyle {
  const w = requireWisp(OP, style, wispId);
  const wisp = style.wisps[w]!;
  if (index === 0) throw new OpError(OP, 'the root (control point 0) cannot be removed');
  requireInteger(OP, 'index', index, 1, wisp.keyStrand.length - 1);
  if (wisp.keyStrand.length <= LIMITS.minControlPoints) throw new OpError(OP, `a key strand needs at least ${LIMITS.minControlPoints} control points`);
  const keyStrand = wisp.keyStrand.filter((_, i) => i !== index);
  // The neighbours of the removed point become consecutive and may be too close.
  requireSpacing(OP, keyStrand);
  return deepFreeze(withWisp(style, w, { ...wisp, keyStrand }));
}
