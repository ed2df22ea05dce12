import { mirrorModifiers } from '../modifiers';
import { triangleCount, type HeadMesh } from '../../geometry/head/HeadMesh';
import { deepFreeze } from '../deepFreeze';
import type { HairStyle, Vec3, Wisp, WispId } from '../HairStyle';
import { requireNewWispId } from './newWispId';
import { OpError } from './OpError';
import { requireHead, requireStrandBudget, requireWisp, requireWispTriangles } from './opChecks';

const OP = 'mirrorWisp';

export interface MirrorWispArgs {
  readonly head: HeadMesh;
  /** The wisp to mirror across x = 0. */
  readonly wispId: WispId;
  /** Defaults to nextWispId(style). */
  readonly id?: WispId;
}

/**
 * The key strand reflected across x = 0, exactly: the mannequin's mirror
 * triangles have exactly reflected centroids, so the root lands on the
 * mirror anchor with no rounding and nothing needs pushing out (the head is
 * symmetric). `0 - x` rather than `-x` so a point on the plane stays +0:
 * -0 would not survive a JSON round trip unchanged.
 */
export function reflectKeyStrand(keyStrand: readonly Vec3[]): Vec3[] {
  return keyStrand.map((p): Vec3 => [0 - p[0], p[1], p[2]]);
}

/**
 * `source`'s triangles mapped through head.mirror, in the same order (so the
 * anchor maps to the anchor's mirror), refusing what cannot be a separate
 * wisp: a triangle with no mirror, a wisp whose image overlaps itself, or an
 * image on another wisp's triangles.
 */
function mirrorTriangles(op: string, style: HairStyle, head: HeadMesh, source: Wisp): number[] {
  const own = new Set(source.triangles);
  // owner[t]: 1 + index of the wisp using t, 0 if free (as requireWispTriangles, for a message that says "mirror").
  const owner = new Int32Array(triangleCount(head));
  style.wisps.forEach((wisp, w) => {
    if (wisp !== source) for (const t of wisp.triangles) owner[t] = w + 1;
  });
  const mirrored = source.triangles.map((t) => {
    const m = head.mirror[t]!;
    if (m < 0) throw new OpError(op, `triangle ${t} of wisp "${source.id}" has no mirror image on this head`, 'Part of its scalp has no mirror image on this head.');
    if (own.has(m)) {
      throw new OpError(
        op,
        `wisp "${source.id}" straddles the symmetry plane (x = 0): its triangle ${t} mirrors onto its own triangle ${m}`,
        'It lies across the middle of the head, so it is its own mirror image.',
      );
    }
    if (owner[m]! > 0) {
      throw new OpError(op, `the mirror image of wisp "${source.id}" would overlap wisp "${style.wisps[owner[m]! - 1]!.id}" (triangle ${m})`, 'Its mirror image would cover scalp another wisp grows on.');
    }
    return m;
  });
  // The rest (scalp, range) holds on a symmetric head; checked all the same, as for any new wisp.
  return requireWispTriangles(op, style, head, mirrored, null);
}

/** Appends the mirror image of `source` as a new wisp: mirrorWisp, and reflectOntoTwin when there is no twin yet. */
export function appendMirror(op: string, style: HairStyle, head: HeadMesh, source: Wisp, id: WispId | undefined): HairStyle {
  const newId = requireNewWispId(op, style, id);
  const triangles = mirrorTriangles(op, style, head, source);
  const wisp: Wisp = { id: newId, triangles, keyStrand: reflectKeyStrand(source.keyStrand), params: source.params, modifiers: mirrorModifiers(source.modifiers) };
  const next: HairStyle = { ...style, wisps: [...style.wisps, wisp] };
  requireStrandBudget(op, next, head);
  return deepFreeze(next);
}

/**
 * Adds the mirror image of a wisp across the head's symmetry plane (x = 0)
 * at the end of the wisp list: mirror triangles in the same order, the key
 * strand reflected exactly, the same parameters (shared).
 */
export function mirrorWisp(style: HairStyle, { head, wispId, id }: MirrorWispArgs): HairStyle {
  requireHead(OP, style, head);
  const source = style.wisps[requireWisp(OP, style, wispId)]!;
  return appendMirror(OP, style, head, source, id);
}
