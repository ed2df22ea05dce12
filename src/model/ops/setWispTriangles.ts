import type { HeadMesh } from '../../geometry/head/HeadMesh';
import { deepFreeze } from '../deepFreeze';
import type { HairStyle, Vec3, WispId } from '../HairStyle';
import { LIMITS } from '../limits';
import { triangleCentroid } from '../scalpAnchor';
import { OpError } from './OpError';
import { requireHead, requireStrandBudget, requireWisp, requireWispTriangles, withWisp } from './opChecks';

const OP = 'setWispTriangles';

export interface SetWispTrianglesArgs {
  readonly head: HeadMesh;
  readonly wispId: WispId;
  /** Scalp triangles free of other wisps; the first is the anchor. */
  readonly triangles: ArrayLike<number>;
}

/**
 * Gives a wisp new triangles (the paper's §3.2 resize). When the anchor (the
 * first triangle) changes, the whole key strand is translated so its root
 * sits on the new anchor's centroid: the shape travels with the wisp. The
 * translated points are not pushed out of the head; a tool that moves a
 * wisp far should reshape it.
 */
export function setWispTriangles(style: HairStyle, { head, wispId, triangles }: SetWispTrianglesArgs): HairStyle {
  requireHead(OP, style, head);
  const index = requireWisp(OP, style, wispId);
  const wisp = style.wisps[index]!;
  const own = requireWispTriangles(OP, style, head, triangles, wispId);
  if (own.length === wisp.triangles.length && own.every((t, i) => t === wisp.triangles[i])) return style;

  let keyStrand = wisp.keyStrand;
  if (own[0] !== wisp.triangles[0]) {
    const root = keyStrand[0]!;
    const to = triangleCentroid(head, own[0]!);
    const d: Vec3 = [to[0] - root[0], to[1] - root[1], to[2] - root[2]];
    keyStrand = keyStrand.map((p, i): Vec3 => (i === 0 ? to : [p[0] + d[0], p[1] + d[1], p[2] + d[2]]));
    const m = LIMITS.maxCoordinate;
    if (keyStrand.some((p) => p.some((x) => Math.abs(x) > m))) throw new OpError(OP, `moving the key strand would take a control point beyond ${m} m`);
  }
  const next = withWisp(style, index, { ...wisp, triangles: own, keyStrand });
  requireStrandBudget(OP, next, head);
  return deepFreeze(next);
}
