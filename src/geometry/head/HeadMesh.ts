import type { TriangleTopology } from '../mesh/triangleTopology';
import type { DistanceGrid } from './DistanceGrid';

/**
 * A head that hair grows on. Styles refer to its triangles by index, so a
 * head is named by an id and a version: any change to the mesh that moves
 * or renumbers triangles is a new version.
 */
export interface HeadMesh {
  /** Stable name of the head, e.g. "mannequin". */
  readonly id: string;
  /** Bumped whenever triangle numbering or geometry changes. */
  readonly version: number;
  /** xyz per vertex, metres; y up, face toward +z. */
  readonly positions: Float32Array;
  /** Unit outward normal per vertex. */
  readonly normals: Float32Array;
  /** Three vertex indices per triangle, counter-clockwise seen from outside. */
  readonly indices: Uint32Array;
  readonly topology: TriangleTopology;
  /** 1 for triangles hair grows on, else 0; one entry per triangle. */
  readonly scalpMask: Uint8Array;
  /** Indices of the scalp triangles, ascending. */
  readonly scalpTriangles: Uint32Array;
  /** Per triangle, its mirror image across x = 0, or −1 where the head has none. */
  readonly mirror: Int32Array;
  /** Signed distance to the skin, for keeping hair and control points outside. */
  readonly distance: DistanceGrid;
}

/** The name a style records for the head it was made on, e.g. "mannequin-1". */
export function headKey(head: Pick<HeadMesh, 'id' | 'version'>): string {
  return `${head.id}-${head.version}`;
}

export function triangleCount(head: HeadMesh): number {
  return head.indices.length / 3;
}
