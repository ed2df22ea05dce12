import { describe, expect, it } from 'vitest';
import { checkManifold, computeTriangleTopology } from '../../../src/geometry/mesh/triangleTopology';

// A tetrahedron wound outward, unit legs along the axes.
const tetraPositions = [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1];
const tetraIndices = [0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3];

describe('triangle topology', () => {
  it('finds the neighbour across every edge of a closed mesh', () => {
    const { adjacency } = computeTriangleTopology(tetraPositions, tetraIndices);
    // Triangle 0 (0 2 1): across (0,2) is 2 (0 3 2), across (2,1) is 3 (1 2 3), across (1,0) is 1 (0 1 3).
    expect(Array.from(adjacency.subarray(0, 3))).toEqual([2, 3, 1]);
    expect(Array.from(adjacency).every((t) => t >= 0)).toBe(true);
  });

  it('computes areas and centroids', () => {
    const { areas, centroids } = computeTriangleTopology(tetraPositions, tetraIndices);
    expect(areas[0]).toBeCloseTo(0.5, 12);
    expect(areas[3]).toBeCloseTo(Math.sqrt(3) / 2, 12);
    expect(Array.from(centroids.subarray(9, 12))).toEqual([1 / 3, 1 / 3, 1 / 3]);
  });

  it('marks open edges and edges shared by three triangles as having no neighbour', () => {
    const open = computeTriangleTopology(tetraPositions, tetraIndices.slice(0, 9));
    expect(Array.from(open.adjacency).filter((t) => t < 0)).toHaveLength(3);
    // A fin: a third triangle on edge (0, 1).
    const finPositions = [...tetraPositions, 0.5, -1, 0];
    const fin = computeTriangleTopology(finPositions, [...tetraIndices, 0, 1, 4]);
    expect(fin.adjacency[12]).toBe(-1);
    expect(fin.adjacency[2]).toBe(-1); // triangle 0's edge (1, 0) now has two candidates
  });

  it('accepts a closed tetrahedron as a genus-0 manifold', () => {
    expect(checkManifold(4, tetraIndices)).toMatchObject({
      badEdges: 0,
      flippedEdges: 0,
      pinchedVertices: 0,
      eulerCharacteristic: 2,
    });
  });

  it('reports holes, flipped triangles and pinched vertices', () => {
    expect(checkManifold(4, tetraIndices.slice(0, 9)).badEdges).toBe(3);
    const flipped = [...tetraIndices];
    [flipped[1], flipped[2]] = [flipped[2]!, flipped[1]!];
    expect(checkManifold(4, flipped).flippedEdges).toBeGreaterThan(0);
    // Two tetrahedra touching at one vertex (0): closed edges, but a pinched vertex.
    const second = tetraIndices.map((v) => (v === 0 ? 0 : v + 3));
    expect(checkManifold(7, [...tetraIndices, ...second])).toMatchObject({ badEdges: 0, pinchedVertices: 1 });
  });
});
