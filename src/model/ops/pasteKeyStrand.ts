import type { HeadMesh } from '../../geometry/head/HeadMesh';
import { deepFreeze } from '../deepFreeze';
import type { HairStyle, Vec3, Wisp, WispId } from '../HairStyle';
import { placeKeyStrand, type KeyStrandShape } from './copyKeyStrand';
import { requireHead, requireWisp } from './opChecks';

const OP = 'pasteKeyStrand';

export interface PasteKeyStrandArgs {
  readonly head: HeadMesh;
  /** From copyKeyStrand: control points in the source's root frame. */
  readonly shape: KeyStrandShape;
  /** The wisps whose key strands take the shape; listing one twice is the same as once. */
  readonly targets: readonly WispId[];
}

const sameStrand = (a: readonly Vec3[], b: readonly Vec3[]): boolean =>
  a.length === b.length && a.every((p, i) => p[0] === b[i]![0] && p[1] === b[i]![1] && p[2] === b[i]![2]);

/**
 * Gives every target the copied shape, turned into its own root frame
 * (root on its anchor's centroid, "downhill" where the source's was), so a
 * strand styled on one wisp can be reused anywhere: points that would come
 * within KEY_STRAND_CLEARANCE of the skin are pushed out (placeKeyStrand).
 * All targets are checked before anything changes; untargeted wisps are
 * shared, and the same style comes back when no strand changes.
 */
export function pasteKeyStrand(style: HairStyle, { head, shape, targets }: PasteKeyStrandArgs): HairStyle {
  requireHead(OP, style, head);
  let wisps: Wisp[] | null = null;
  for (const target of new Set(targets)) {
    const index = requireWisp(OP, style, target);
    const wisp = style.wisps[index]!;
    const keyStrand = placeKeyStrand(OP, head, shape, wisp.triangles[0]!, wisp.id);
    if (sameStrand(keyStrand, wisp.keyStrand)) continue;
    wisps ??= style.wisps.slice();
    wisps[index] = { ...wisp, keyStrand };
  }
  return wisps ? deepFreeze({ ...style, wisps }) : style;
}
