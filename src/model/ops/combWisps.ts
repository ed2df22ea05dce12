import type { HeadMesh } from '../../geometry/head/HeadMesh';
import { deepFreeze } from '../deepFreeze';
import type { HairStyle, Vec3, Wisp, WispId } from '../HairStyle';
import { controlPointsAlong, traceStrandPath } from '../presets/traceStrandPath';
import { anchorNormal } from '../scalpAnchor';
import { OpError } from './OpError';
import { requireSpacing } from './opChecks';

const OP = 'combWisps';

/** m: how high combed hair rests above the skin. */
export const COMB_LIFT = 0.004;

function strandLength(points: readonly Vec3[]): number {
  let length = 0;
  for (let i = 1; i < points.length; i++) {
    const a = points[i - 1]!;
    const b = points[i]!;
    length += Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
  }
  return length;
}

/**
 * A key strand combed in `direction`: it leaves the root along the scalp
 * normal, lies along the skin the way the comb went, and hangs under gravity
 * where the head curves away beneath it — as brushed hair does. Its length
 * and number of control points are kept.
 */
export function combKeyStrand(head: HeadMesh, wisp: Wisp, direction: Vec3): Vec3[] {
  const root = wisp.keyStrand[0]!;
  const length = Math.max(strandLength(wisp.keyStrand), 0.004 * wisp.keyStrand.length);
  const path = traceStrandPath(head.distance, root, anchorNormal(head, wisp.triangles[0]!), { length, lift: COMB_LIFT, comb: () => direction });
  const points = controlPointsAlong(path, wisp.keyStrand.length);
  return [root, ...points.slice(1)];
}

/**
 * Combs the given wisps' key strands in one direction (a stroke of the comb
 * tool over them). `direction` is in head space; only its direction along
 * the skin matters. Wisps not named keep their identity.
 */
export function combWisps(style: HairStyle, { head, wispIds, direction }: { readonly head: HeadMesh; readonly wispIds: readonly WispId[]; readonly direction: Vec3 }): HairStyle {
  const length = Math.hypot(direction[0], direction[1], direction[2]);
  if (!Number.isFinite(length) || length < 1e-9) throw new OpError(OP, 'the comb direction must be a non-zero vector');
  const d: Vec3 = [direction[0] / length, direction[1] / length, direction[2] / length];
  const ids = new Set(wispIds);
  let changed = false;
  const wisps = style.wisps.map((wisp) => {
    if (!ids.has(wisp.id)) return wisp;
    const keyStrand = combKeyStrand(head, wisp, d);
    requireSpacing(OP, keyStrand);
    changed = true;
    return { ...wisp, keyStrand };
  });
  for (const id of ids) if (!style.wisps.some((w) => w.id === id)) throw new OpError(OP, `there is no wisp ${id}`);
  return changed ? deepFreeze({ ...style, wisps }) : style;
}
