import type { HeadMesh } from '../../geometry/head/HeadMesh';
import { deepFreeze } from '../deepFreeze';
import type { HairStyle, Wisp, WispId } from '../HairStyle';
import { copyKeyStrand, placeKeyStrand } from './copyKeyStrand';
import { requireNewWispId } from './newWispId';
import { requireHead, requireStrandBudget, requireWisp, requireWispTriangles } from './opChecks';

const OP = 'duplicateWisp';

export interface DuplicateWispArgs {
  readonly head: HeadMesh;
  /** The wisp to copy. */
  readonly wispId: WispId;
  /** Free scalp triangles for the copy; the first anchors its key strand. */
  readonly triangles: ArrayLike<number>;
  /** Defaults to nextWispId(style). */
  readonly id?: WispId;
}

/**
 * Adds a copy of a wisp on other triangles, at the end of the wisp list: the
 * same parameters (shared) and the same key strand shape, carried into the
 * new anchor's root frame as pasteKeyStrand would, so the copy combs the
 * way the original does relative to its own patch of scalp.
 */
export function duplicateWisp(style: HairStyle, { head, wispId, triangles, id }: DuplicateWispArgs): HairStyle {
  requireHead(OP, style, head);
  const source = style.wisps[requireWisp(OP, style, wispId)]!;
  const newId = requireNewWispId(OP, style, id);
  const own = requireWispTriangles(OP, style, head, triangles, null);
  const keyStrand = placeKeyStrand(OP, head, copyKeyStrand(style, head, wispId), own[0]!, newId);
  const wisp: Wisp = { id: newId, triangles: own, keyStrand, params: source.params, modifiers: source.modifiers };
  const next: HairStyle = { ...style, wisps: [...style.wisps, wisp] };
  requireStrandBudget(OP, next, head);
  return deepFreeze(next);
}
