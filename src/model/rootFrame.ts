import type { HeadMesh } from '../geometry/head/HeadMesh';
import type { Vec3 } from './HairStyle';
import { combDirection } from './defaultKeyStrand';
import { anchorNormal } from './scalpAnchor';

/**
 * An orthonormal frame at a wisp's root, so a key strand's shape can be
 * described independently of where on the head it grows (copy/paste,
 * duplicate). Right-handed: along × across = normal.
 */
export interface RootFrame {
  /** Out of the scalp: anchorNormal of the anchor triangle. */
  readonly normal: Vec3;
  /**
   * The way hair is combed along the scalp there (combDirection: gravity
   * plus a pull to the back, strongest at the hairline): down on the sides
   * and the back, back over the crown, so a shape pasted anywhere on the
   * scalp lies the way hair does.
   */
  readonly along: Vec3;
  /** normal × along: sideways along the scalp. */
  readonly across: Vec3;
}

/**
 * Below this tangent length the projection of gravity carries no direction
 * (the normal is within ~1e-6 rad of vertical). The mannequin's flattest
 * scalp triangle, at the crown, still projects to 0.013, so this only
 * guards against a head whose normal is exactly ±y somewhere.
 */
const DEGENERATE = 1e-6;

/** v minus its component along unit n, or null where that is (nearly) nothing. */
function tangent(v: Vec3, n: Vec3): Vec3 | null {
  const d = v[0] * n[0] + v[1] * n[1] + v[2] * n[2];
  const t: Vec3 = [v[0] - d * n[0], v[1] - d * n[1], v[2] - d * n[2]];
  const length = Math.hypot(t[0], t[1], t[2]);
  return length < DEGENERATE ? null : [t[0] / length, t[1] / length, t[2] / length];
}

/** The frame at the root of a wisp anchored on triangle `anchorTriangle`. */
export function rootFrame(head: HeadMesh, anchorTriangle: number): RootFrame {
  const normal = anchorNormal(head, anchorTriangle);
  // Plain gravity has no direction at the crown, where the normal is vertical;
  // the comb direction's pull to the back keeps one there.
  const along = tangent(combDirection(normal), normal) ?? tangent([0, -1, 0], normal) ?? tangent([0, 0, -1], normal)!;
  const across: Vec3 = [
    normal[1] * along[2] - normal[2] * along[1],
    normal[2] * along[0] - normal[0] * along[2],
    normal[0] * along[1] - normal[1] * along[0],
  ];
  return { normal, along, across };
}

/** Head-space point p as [along, across, normal] coordinates relative to `root`. */
export function toRootFrame(frame: RootFrame, root: Vec3, p: Vec3): Vec3 {
  const d0 = p[0] - root[0];
  const d1 = p[1] - root[1];
  const d2 = p[2] - root[2];
  // + 0 turns −0 into 0, so a point on an axis reads back exactly as written.
  const dot = (v: Vec3): number => d0 * v[0] + d1 * v[1] + d2 * v[2] + 0;
  return [dot(frame.along), dot(frame.across), dot(frame.normal)];
}

/** The inverse of toRootFrame: [along, across, normal] coordinates back to head space. */
export function fromRootFrame(frame: RootFrame, root: Vec3, local: Vec3): Vec3 {
  const { along: a, across: c, normal: n } = frame;
  return [
    root[0] + local[0] * a[0] + local[1] * c[0] + local[2] * n[0],
    root[1] + local[0] * a[1] + local[1] * c[1] + local[2] * n[1],
    root[2] + local[0] * a[2] + local[1] * c[2] + local[2] * n[2],
  ];
}
