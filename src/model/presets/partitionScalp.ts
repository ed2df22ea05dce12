import type { HeadMesh } from '../../geometry/head/HeadMesh';
import { partitionTriangles } from '../geodesicPartition';

/**
 * Splits the scalp into `count` patches of about equal area, each grown
 * from a seed triangle over triangle adjacency (a geodesic Voronoi
 * partition). Seeds are spread by farthest-point sampling; each patch lists
 * its seed first (the anchor of its key strand, near the patch's middle),
 * then its other triangles in ascending order.
 *
 * On a head with a mirror map the right half is split and the left half is
 * its mirror image, so no patch straddles the midline: a parting is clean.
 */
export function partitionScalp(head: HeadMesh, count: number): number[][] {
  const { centroids } = head.topology;
  const mirrored = head.scalpTriangles.every((t) => head.mirror[t]! >= 0);
  if (!mirrored) return partitionTriangles(head, Array.from(head.scalpTriangles), count);
  const right = Array.from(head.scalpTriangles).filter((t) => centroids[t * 3]! > 0);
  const rightPatches = partitionTriangles(head, right, Math.ceil(count / 2));
  const leftPatches = rightPatches.map(([seed, ...rest]) => [
    head.mirror[seed!]!,
    ...rest.map((t) => head.mirror[t]!).sort((a, b) => a - b),
  ]);
  return [...rightPatches, ...leftPatches];
}
