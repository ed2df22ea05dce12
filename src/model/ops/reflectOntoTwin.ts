import { mirrorModifiers, sameStack } from '../modifiers';
import { triangleCount, type HeadMesh } from '../../geometry/head/HeadMesh';
import { deepFreeze } from '../deepFreeze';
import type { HairStyle, Vec3, Wisp, WispId, WispParams } from '../HairStyle';
import { appendMirror, reflectKeyStrand } from './mirrorWisp';
import { requireHead, requireStrandBudget, requireWisp, withWisp } from './opChecks';

/** Index of the other wisp anchored on the mirror of `source`'s anchor, or −1. */
function twinIndex(style: HairStyle, head: HeadMesh, source: Wisp): number {
  const m = head.mirror[source.triangles[0]!]!;
  return m < 0 ? -1 : style.wisps.findIndex((w) => w !== source && w.triangles[0] === m);
}

/**
 * The wisp symmetry mode keeps in step with `wispId`: the other wisp whose
 * anchor (first triangle) is the mirror of its anchor, or null. Anchors
 * alone decide, so a twin stays a twin while either side is resized; the
 * relation is symmetric because the mirror map is its own inverse.
 */
export function mirrorTwin(style: HairStyle, head: HeadMesh, wispId: WispId): WispId | null {
  requireHead('mirrorTwin', style, head);
  const source = style.wisps[requireWisp('mirrorTwin', style, wispId)]!;
  const t = twinIndex(style, head, source);
  return t < 0 ? null : style.wisps[t]!.id;
}

/**
 * Whether the wisp sits on the parting with no twin: some of its triangles
 * mirror onto others of its own, so it is its own mirror image and symmetry
 * mode has nothing to keep in step with it.
 */
export function onSymmetryPlane(style: HairStyle, head: HeadMesh, wispId: WispId): boolean {
  const i = style.wisps.findIndex((w) => w.id === wispId);
  if (i < 0 || twinIndex(style, head, style.wisps[i]!) >= 0) return false;
  const own = new Set(style.wisps[i]!.triangles);
  return style.wisps[i]!.triangles.some((t) => own.has(head.mirror[t]!));
}

const OP = 'reflectOntoTwin';

export interface ReflectOntoTwinArgs {
  readonly head: HeadMesh;
  /** The wisp just edited; its twin is made to match it. */
  readonly wispId: WispId;
}

const sameStrand = (a: readonly Vec3[], b: readonly Vec3[]): boolean =>
  a.length === b.length && a.every((p, i) => p[0] === b[i]![0] && p[1] === b[i]![1] && p[2] === b[i]![2]);

const sameParams = (a: WispParams, b: WispParams): boolean => {
  const keys = Object.keys(a) as (keyof WispParams)[];
  return keys.length === Object.keys(b).length && keys.every((k) => a[k] === b[k]);
};

/**
 * Symmetry mode, after an edit of `wispId`: makes its twin the reflection of
 * it (mirror triangles, key strand reflected exactly, parameters copied), or
 * adds the twin as mirrorWisp would when there is none. The twin keeps its
 * id and place in the list; of the mirror triangles it takes only those
 * free of other wisps (the source's own included, where the source reaches
 * across x = 0), in the source's order, so its anchor stays first. Returns
 * the same style when the twin already is the reflection, so a tool may
 * call this after every edit.
 */
export function reflectOntoTwin(style: HairStyle, { head, wispId }: ReflectOntoTwinArgs): HairStyle {
  requireHead(OP, style, head);
  const source = style.wisps[requireWisp(OP, style, wispId)]!;
  const t = twinIndex(style, head, source);
  if (t < 0) return appendMirror(OP, style, head, source, undefined);
  const twin = style.wisps[t]!;

  const taken = new Uint8Array(triangleCount(head));
  for (const wisp of style.wisps) if (wisp !== twin) for (const x of wisp.triangles) taken[x] = 1;
  const triangles: number[] = [];
  for (const x of source.triangles) {
    const m = head.mirror[x]!;
    // The anchor's mirror is the twin's anchor, free by definition, so the list is never empty.
    if (m >= 0 && head.scalpMask[m] === 1 && taken[m] === 0) triangles.push(m);
  }
  const keyStrand = reflectKeyStrand(source.keyStrand);
  const params = sameParams(twin.params, source.params) ? twin.params : source.params;
  const mirrored = mirrorModifiers(source.modifiers);
  const sameTriangles = triangles.length === twin.triangles.length && triangles.every((x, i) => x === twin.triangles[i]);
  if (sameTriangles && params === twin.params && sameStrand(keyStrand, twin.keyStrand) && sameStack(mirrored, twin.modifiers)) return style;

  // Unchanged parts stay shared, so a renderer keyed on them redoes less.
  const next = withWisp(style, t, {
    id: twin.id,
    triangles: sameTriangles ? twin.triangles : triangles,
    keyStrand: sameStrand(keyStrand, twin.keyStrand) ? twin.keyStrand : keyStrand,
    params,
    modifiers: sameStack(mirrored, twin.modifiers) ? twin.modifiers : mirrored,
  });
  requireStrandBudget(OP, next, head);
  return deepFreeze(next);
}
