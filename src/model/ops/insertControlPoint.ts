import { deepFreeze } from '../deepFreeze';
import type { HairStyle, Vec3, WispId } from '../HairStyle';
import { LIMITS } from '../limits';
import { OpError } from './OpError';
import { requireInteger, requirePoint, requireSpacing, requireWisp, withWisp } from './opChecks';

const OP = 'insertControlPoint';

export interface InsertControlPointArgs {
  readonly wispId: WispId;
  /** Where the new point goes: 1 … keyStrand.length (the end). Never 0: the root stays first. */
  readonly index: number;
  /** Head space, m. */
  readonly position: Vec3;
}

/** Inserts a control point so that it has `index` in the key strand; later points move up by one. */
export function insertControlPoint(style: HairStyle, { wispId, index, position }: InsertControlPointArgs): HairStyle {
  const w = requireWisp(OP, style, wispId);
  const wisp = style.wisps[w]!;
  if (index === 0) throw new OpError(OP, 'nothing can go before the root (control point 0)');
  requireInteger(OP, 'index', index, 1, wisp.keyStrand.length);
  if (wisp.keyStrand.length >= LIMITS.maxControlPoints) throw new OpError(OP, `a key strand holds at most ${LIMITS.maxControlPoints} control points`);
  const p = requirePoint(OP, 'position', position);
  const keyStrand = [...wisp.keyStrand.slice(0, index), p, ...wisp.keyStrand.slice(index)];
  requireSpacing(OP, keyStrand);
  return deepFreeze(withWisp(style, w, { ...wisp, keyStrand }));
}
