import type { HeadMesh } from '../../geometry/head/HeadMesh';
import { deepFreeze } from '../deepFreeze';
import { defaultKeyStrand } from '../defaultKeyStrand';
import { DEFAULT_WISP_PARAMS, type HairStyle, type Wisp, type WispId } from '../HairStyle';
import { isWispId, nextWispId } from '../ids';
import { keyStrandFromNeighbours } from '../keyStrandFromNeighbours';
import { LIMITS } from '../limits';
import { OpError } from './OpError';
import { requireHead, requireStrandBudget, requireWispTriangles } from './opChecks';

const OP = 'createWisp';

export interface CreateWispArgs {
  readonly head: HeadMesh;
  /** Free scalp triangles; the first anchors the key strand. */
  readonly triangles: ArrayLike<number>;
  /** Defaults to nextWispId(style). */
  readonly id?: WispId;
  /**
   * Where the key strand's shape comes from: 'combed' (the default) is
   * defaultKeyStrand; 'neighbours' continues the shapes of the nearest
   * existing wisps (keyStrandFromNeighbours; the combed one when there are none).
   */
  readonly shape?: 'combed' | 'neighbours';
}

/**
 * Adds a wisp on `triangles` with the default key strand (defaultKeyStrand:
 * root at the first triangle's centroid, out along the scalp normal, then
 * over and down, ~0.12 m) or one shaped like its neighbours', the default
 * wisp parameters and the style's default modifiers, at the end of the
 * wisp list.
 */
export function createWisp(style: HairStyle, { head, triangles, id, shape = 'combed' }: CreateWispArgs): HairStyle {
  requireHead(OP, style, head);
  if (style.wisps.length >= LIMITS.wisps) throw new OpError(OP, `a style holds at most ${LIMITS.wisps} wisps`);
  const wispId = id ?? nextWispId(style);
  if (!isWispId(wispId)) throw new OpError(OP, `"${String(wispId)}" is not a wisp id (letters, digits, "-", "_"; 1–${LIMITS.wispIdLength})`);
  if (style.wisps.some((w) => w.id === wispId)) throw new OpError(OP, `the style already has a wisp "${wispId}"`);
  const own = requireWispTriangles(OP, style, head, triangles, null);
  const wisp: Wisp = { id: wispId, triangles: own, keyStrand: shape === 'neighbours' ? keyStrandFromNeighbours(head, style.wisps, own[0]!) : defaultKeyStrand(head, own[0]!), params: DEFAULT_WISP_PARAMS, modifiers: style.defaultModifiers };
  const next: HairStyle = { ...style, wisps: [...style.wisps, wisp] };
  requireStrandBudget(OP, next, head);
  return deepFreeze(next);
}
