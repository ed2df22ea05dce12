import { triangleCount, type HeadMesh } from '../geometry/head/HeadMesh';
import { expectedStrandCount } from './density';
import type { HairStyle, Vec3, Wisp } from './HairStyle';
import { LIMITS } from './limits';
import { triangleCentroid } from './scalpAnchor';
import { formatPath, type StyleError } from './StyleError';

/**
 * The rules a structurally valid style must also meet on the head it is
 * loaded with: the same head, triangles that exist and grow hair, each used
 * by one wisp at most, roots on their anchors, and a strand count the
 * renderer can hold. Returns the first broken rule, or null.
 */
export function checkStyleOnHead(style: HairStyle, head: HeadMesh): StyleError | null {
  if (style.head.id !== head.id || style.head.version !== head.version) {
    return {
      path: 'head',
      message: `head: this style was made on head "${style.head.id}" version ${style.head.version}, but the loaded head is "${head.id}" version ${head.version}; its triangle numbers would not fit`,
    };
  }
  return checkDensity(style, head) ?? checkWisps(style, head) ?? checkStrandCount(style, head);
}

function checkTriangle(t: number, head: HeadMesh, at: string): StyleError | null {
  const count = triangleCount(head);
  if (t >= count) return { path: at, message: `${at} is triangle ${t}, but the head has only ${count} triangles` };
  if (head.scalpMask[t] !== 1) return { path: at, message: `${at} is triangle ${t}, which is not on the scalp (no hair grows there)` };
  return null;
}

function checkDensity(style: HairStyle, head: HeadMesh): StyleError | null {
  const { overrides } = style.density;
  for (let i = 0; i < overrides.length; i++) {
    const at = `density.overrides[${i}][0]`;
    const t = overrides[i]![0];
    if (i > 0 && t <= overrides[i - 1]![0]) {
      return { path: at, message: `${at} is triangle ${t}: overrides must be sorted by triangle, each triangle once (the one before is ${overrides[i - 1]![0]})` };
    }
    const bad = checkTriangle(t, head, at);
    if (bad) return bad;
  }
  return null;
}

function checkWisps(style: HairStyle, head: HeadMesh): StyleError | null {
  // owner[t]: 1 + the index of the wisp using triangle t, 0 if none. Sized by the head, which is trusted.
  const owner = new Int32Array(triangleCount(head));
  const ids = new Map<string, number>();
  for (let w = 0; w < style.wisps.length; w++) {
    const wisp = style.wisps[w]!;
    const previous = ids.get(wisp.id);
    if (previous !== undefined) {
      return { path: `wisps[${w}].id`, message: `wisps[${w}].id "${wisp.id}" is already the id of wisps[${previous}]` };
    }
    ids.set(wisp.id, w);
    for (let i = 0; i < wisp.triangles.length; i++) {
      const at = `wisps[${w}].triangles[${i}]`;
      const t = wisp.triangles[i]!;
      const bad = checkTriangle(t, head, at);
      if (bad) return bad;
      const used = owner[t]! - 1;
      if (used === w) return { path: at, message: `${at} is triangle ${t}, which this wisp already lists` };
      if (used >= 0) return { path: at, message: `${at} is triangle ${t}, which wisps[${used}] already uses` };
      owner[t] = w + 1;
    }
    const bad = checkKeyStrand(wisp, w, head);
    if (bad) return bad;
  }
  return null;
}

function distance(a: Vec3, b: Vec3): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

const mm = (metres: number): string => `${(metres * 1000).toPrecision(3)} mm`;

function checkKeyStrand(wisp: Wisp, w: number, head: HeadMesh): StyleError | null {
  const anchor = wisp.triangles[0]!;
  const centroid = triangleCentroid(head, anchor);
  const root = wisp.keyStrand[0]!;
  const off = distance(root, centroid);
  if (!(off <= LIMITS.rootTolerance)) {
    const at = formatPath(['wisps', w, 'keyStrand', 0]);
    return {
      path: at,
      message: `${at} (the root) must lie within ${mm(LIMITS.rootTolerance)} of the centroid of the anchor triangle ${anchor} (it is ${mm(off)} away)`,
    };
  }
  for (let i = 1; i < wisp.keyStrand.length; i++) {
    const gap = distance(wisp.keyStrand[i]!, wisp.keyStrand[i - 1]!);
    if (!(gap >= LIMITS.minControlPointSpacing)) {
      const at = formatPath(['wisps', w, 'keyStrand', i]);
      return {
        path: at,
        message: `${at} must be at least ${mm(LIMITS.minControlPointSpacing)} from the control point before it (it is ${mm(gap)} away)`,
      };
    }
  }
  return null;
}

function checkStrandCount(style: HairStyle, head: HeadMesh): StyleError | null {
  const count = expectedStrandCount(style, head);
  if (count <= LIMITS.totalStrands) return null;
  const n = (x: number): string => Math.round(x).toLocaleString('en-US');
  return {
    path: 'wisps',
    message: `wisps would grow about ${n(count)} strands, more than the ${n(LIMITS.totalStrands)} a style may have (lower the density or densityScale, or use fewer triangles)`,
  };
}
