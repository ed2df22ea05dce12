import type { HeadMesh } from '../head/HeadMesh';
import { OrderedRootField } from './orderedRootField';
import { rootCounts } from './rootCount';

export { MIN_ROOT_DISTANCE_FACTOR, rootId } from './orderedRootField';
export { rootCounts } from './rootCount';

/**
 * Every hair root on the scalp for one density map and seed (the paper's
 * "distribute all hair strands over the scalp uniformly based on the hair
 * density specified for different scalp regions"): a view of the head's
 * ordered root field (orderedRootField.ts) that takes the first counts[t]
 * points of each triangle. A wisp takes the roots of its triangles, so
 * editing one wisp never reshuffles another, and a density edit changes only
 * the roots of the triangles it paints.
 */
export interface RootField {
  /** Roots of triangle t are [start[t], start[t] + counts[t]); one entry per head triangle, plus one. */
  readonly start: Uint32Array;
  /** Roots per head triangle (rootCount of its density; 0 off the scalp). */
  readonly counts: Uint32Array;
  /** xyz per point, metres, exactly on its triangle (the unused points too). */
  readonly positions: Float32Array;
  /** Unit scalp normal per point (the triangle's vertex normals interpolated). */
  readonly normals: Float32Array;
  /** Roots over all triangles: the sum of counts. */
  readonly count: number;
}

/** The roots `counts` asks for, out of a field that holds them (see OrderedRootField.cover). */
export function rootFieldView(field: OrderedRootField, counts: Uint32Array): RootField {
  let count = 0;
  const start = field.start;
  for (let t = 0; t < counts.length; t++) {
    if (counts[t]! > start[t + 1]! - start[t]!) throw new Error(`the root field holds too few points on triangle ${t}`);
    count += counts[t]!;
  }
  return { start, counts, positions: field.positions, normals: field.normals, count };
}

/**
 * The roots for one density per m² on every head triangle (0 off the
 * scalp) and seed, from a field of their own. The generator keeps its field
 * between density edits instead (HairGenerator).
 */
export function sampleRootField(head: HeadMesh, densityPerM2: ArrayLike<number>, seed: number): RootField {
  const field = new OrderedRootField(head, seed);
  const counts = rootCounts(head, densityPerM2);
  field.cover(head.scalpTriangles, counts, densityPerM2);
  return rootFieldView(field, counts);
}
