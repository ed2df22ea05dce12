import type { HairStyle, WispId } from '../HairStyle';
import { isWispId, nextWispId } from '../ids';
import { LIMITS } from '../limits';
import { OpError } from './OpError';

/**
 * The id for a wisp an op is about to add (`id`, or nextWispId by default),
 * after checking the style has room for one more wisp and the id is well
 * formed and unused: createWisp's checks, for the ops that add wisps from
 * other wisps (duplicateWisp, mirrorWisp, reflectOntoTwin).
 */
export function requireNewWispId(op: string, style: HairStyle, id: WispId | undefined): WispId {
  if (style.wisps.length >= LIMITS.wisps) throw new OpError(op, `a style holds at most ${LIMITS.wisps} wisps`);
  const wispId = id ?? nextWispId(style);
  if (!isWispId(wispId)) throw new OpError(op, `"${String(wispId)}" is not a wisp id (letters, digits, "-", "_"; 1–${LIMITS.wispIdLength})`);
  if (style.wisps.some((w) => w.id === wispId)) throw new OpError(op, `the style already has a wisp "${wispId}"`);
  return wispId;
}
