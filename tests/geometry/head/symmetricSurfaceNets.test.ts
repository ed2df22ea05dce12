import { describe, expect, it } from 'vitest';
import { collapseShortEdges } from '../../../src/geometry/head/collapseShortEdges';
import { projectOntoSurface, relaxOnSurface } from '../../../src/geometry/head/relaxOnSurface';
import { symmetricSurfaceNets, type ScalarField } from '../../../src/geometry/head/symmetricSurfaceNets';
import { checkManifold } from '../../../src/geometry/mesh/triangleTopology';

const R = 0.05;
const sphere: ScalarField = (x, y, z) => Math.hypot(x, y - 0.01, z) - R;
// Two spheres apart from the plane x = 0: the mesher must handle shapes that never cross it.
const pair: ScalarField = (x, y, z) => Math.hypot(Math.abs(x) - 0.04, y, z) - 0.025;
const grid = { halfWidthX: 0.08, minY: -0.07, maxY: 0.08, minZ: -0.07, maxZ: 0.07, cell: 0.005 };

function triangulate(quads: Uint32Array): Uint32Array {
  const t = new Uint32Array((quads.length / 4) * 6);
  for (let q = 0; q < quads.length / 4; q++) {
    const [a, b, c, d] = quads.subarray(q * 4, q * 4 + 4);
    t.set([a!, b!, c!, a!, c!, d!], q * 6);
  }
  return t;
}

describe('symmetric surface nets', () => {
  it('meshes a sphere as a closed manifold with vertices near the surface', () => {
    const net = symmetricSurfaceNets(sphere, grid);
    const report = checkManifold(net.positions.length / 3, triangulate(net.quads));
    expect(report).toMatchObject({ badEdges: 0, flippedEdges: 0, pinchedVertices: 0, eulerCharacteristic: 2 });
    for (let v = 0; v < net.positions.length / 3; v++) {
      expect(Math.abs(sphere(net.positions[v * 3]!, net.positions[v * 3 + 1]!, net.positions[v * 3 + 2]!))).toBeLessThan(grid.cell);
    }
    // Quads cover about the sphere's area at a cell edge each.
    const expected = (4 * Math.PI * R * R) / (grid.cell * grid.cell);
    expect(net.quadCount).toBeGreaterThan(expected);
    expect(net.quadCount).toBeLessThan(expected * 1.8);
  });

  it('mirrors every vertex and every quad exactly', () => {
    const net = symmetricSurfaceNets(sphere, grid);
    const { positions, vertexMirror, quads } = net;
    for (let v = 0; v < positions.length / 3; v++) {
      const m = vertexMirror[v]!;
      expect(vertexMirror[m]).toBe(v);
      expect(positions[m * 3] === -positions[v * 3]!).toBe(true);
      expect(positions[m * 3 + 1]).toBe(positions[v * 3 + 1]);
      expect(positions[m * 3 + 2]).toBe(positions[v * 3 + 2]);
      if (m === v) expect(positions[v * 3]).toBe(0);
    }
    const half = net.quadCount / 2;
    for (let q = 0; q < half; q++) {
      const right = Array.from(quads.subarray(q * 4, q * 4 + 4), (v) => vertexMirror[v]!);
      const left = Array.from(quads.subarray((q + half) * 4, (q + half) * 4 + 4));
      expect(new Set(left)).toEqual(new Set(right));
    }
  });

  it('meshes shapes that lie off the plane', () => {
    const net = symmetricSurfaceNets(pair, grid);
    const report = checkManifold(net.positions.length / 3, triangulate(net.quads));
    expect(report.badEdges).toBe(0);
    expect(report.eulerCharacteristic).toBe(4); // two spheres
    expect(Array.from(net.vertexMirror).every((m, v) => m !== v)).toBe(true);
  });
});

describe('relaxation on the surface', () => {
  it('keeps vertices on the surface and the mesh symmetric', () => {
    const net = symmetricSurfaceNets(sphere, grid);
    relaxOnSurface(net.positions, net.quads, 4, net.vertexMirror, sphere, { iterations: 4, step: 0.8 });
    for (let v = 0; v < net.positions.length / 3; v++) {
      const [x, y, z] = [net.positions[v * 3]!, net.positions[v * 3 + 1]!, net.positions[v * 3 + 2]!];
      expect(Math.abs(sphere(x, y, z))).toBeLessThan(1e-5);
      const m = net.vertexMirror[v]!;
      expect(net.positions[m * 3] === -x).toBe(true);
    }
  });

  it('evens out quad sizes', () => {
    const spread = (positions: Float64Array, quads: Uint32Array): number => {
      const areas: number[] = [];
      for (let q = 0; q < quads.length; q += 4) {
        const p = (k: number) => Array.from(positions.subarray(quads[q + k]! * 3, quads[q + k]! * 3 + 3));
        const [a, b, c, d] = [p(0), p(1), p(2), p(3)];
        const e1 = c.map((v, i) => v - a[i]!);
        const e2 = d.map((v, i) => v - b[i]!);
        areas.push(Math.hypot(e1[1]! * e2[2]! - e1[2]! * e2[1]!, e1[2]! * e2[0]! - e1[0]! * e2[2]!, e1[0]! * e2[1]! - e1[1]! * e2[0]!));
      }
      areas.sort((x, y) => x - y);
      return areas[Math.floor(areas.length * 0.99)]! / areas[Math.floor(areas.length * 0.01)]!;
    };
    const net = symmetricSurfaceNets(sphere, grid);
    const before = spread(net.positions, net.quads);
    relaxOnSurface(net.positions, net.quads, 4, net.vertexMirror, sphere, { iterations: 4, step: 0.8 });
    expect(spread(net.positions, net.quads)).toBeLessThan(before);
  });

  it('projects points onto the surface', () => {
    const p = new Float64Array([0.03, 0.05, -0.02]);
    projectOntoSurface(sphere, p);
    expect(Math.abs(sphere(p[0]!, p[1]!, p[2]!))).toBeLessThan(1e-9);
  });
});

describe('short edge collapse', () => {
  it('removes short edges and keeps the mesh closed, manifold and mirrored', () => {
    const net = symmetricSurfaceNets(sphere, grid);
    const half = net.quadCount / 2;
    const indices = new Uint32Array(half * 12);
    indices.set(triangulate(net.quads.subarray(0, half * 4)));
    // Left triangles: mirrors of the right ones, reversed winding.
    for (let t = 0; t < half * 2; t++) {
      const o = (half * 2 + t) * 3;
      indices[o] = net.vertexMirror[indices[t * 3]!]!;
      indices[o + 1] = net.vertexMirror[indices[t * 3 + 2]!]!;
      indices[o + 2] = net.vertexMirror[indices[t * 3 + 1]!]!;
    }
    const edgeLengths = (positions: Float64Array, idx: Uint32Array, right: boolean, mirror: Int32Array): number[] => {
      const lengths: number[] = [];
      for (let t = 0; t < idx.length / 3; t++)
        for (let k = 0; k < 3; k++) {
          const a = idx[t * 3 + k]!;
          const b = idx[t * 3 + ((k + 1) % 3)]!;
          if (right && (mirror[a] === a || mirror[b] === b || positions[a * 3]! < 0)) continue;
          lengths.push(Math.hypot(positions[a * 3]! - positions[b * 3]!, positions[a * 3 + 1]! - positions[b * 3 + 1]!, positions[a * 3 + 2]! - positions[b * 3 + 2]!));
        }
      return lengths;
    };
    const minLength = 0.6 * grid.cell;
    const short = edgeLengths(net.positions, indices, true, net.vertexMirror).filter((l) => l < minLength).length;
    expect(short).toBeGreaterThan(0);
    const mesh = collapseShortEdges({ positions: net.positions, indices, vertexMirror: net.vertexMirror }, minLength, (p) => projectOntoSurface(sphere, p));
    const left = edgeLengths(mesh.positions, mesh.indices, true, mesh.vertexMirror).filter((l) => l < minLength).length;
    expect(left).toBeLessThan(short);
    const report = checkManifold(mesh.positions.length / 3, mesh.indices);
    expect(report).toMatchObject({ badEdges: 0, flippedEdges: 0, pinchedVertices: 0, eulerCharacteristic: 2 });
    const n = mesh.indices.length / 6;
    for (let t = 0; t < n; t++) {
      const mirrored = Array.from(mesh.indices.subarray(t * 3, t * 3 + 3), (v) => mesh.vertexMirror[v]!);
      expect(new Set(Array.from(mesh.indices.subarray((t + n) * 3, (t + n) * 3 + 3)))).toEqual(new Set(mirrored));
    }
  });
});
