import { deepFreeze } from '../deepFreeze';
import type { HairStyle, Vec3, WispId } from '../HairStyle';
import { OpError } from './OpError';
import { requireInteger, requirePoint, requireSpacing, requireWisp, withWisp } from './opChecks';

const OP = 'moveControlPoint';

export interface MoveControlPointArgs {
  readonly wispId: WispId;
  /** 1 … keyStrand.length − 1: the root (0) stays on its anchor. */
  readonly index: number;
  /** Head space, m. */
  readonly position: Vec3;
}

/** Moves one control point of a key strand. Tools pass start + delta from the gesture's snapshot, never accumulated steps. */
export function moveControlPoint(style: HairStyle, { wispId, index, position }: MoveControlPointArgs): HairStyle {
  const w = requireWisp(OP, style, wispId);
  const wisp = style.wisps[w]!;
  if (index === 0) throw new OpError(OP, 'the root (control point 0) is fixed to its anchor triangle; change the wisp\'s triangles to move it');
  requireInteger(OP, 'index', index, 1, wisp.keyStrand.length - 1);
  const p = requirePoint(OP, 'position', position);
  const old = wisp.keyStrand[index]!;
  if (old[0] === p[0] && old[1] === p[1] && old[2] === p[2]) return style;
  const keyStrand = wisp.keyStrand.slice();
  keyStrand[index] = p;
  requireSpacing(OP, keyStrand);
  return deepFreeze(withWisp(style, w, { ...wisp, keyStrand }));
}
