import { existsSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { BufferAttribute, BufferGeometry, Vector3 } from 'three';
import { MeshBVH } from 'three-mesh-bvh';
import { beforeAll, describe, expect, it } from 'vitest';
import { distanceAt } from '../../../src/geometry/head/DistanceGrid';
import { headFingerprint } from '../../../src/geometry/head/headFingerprint';
import type { HeadMesh } from '../../../src/geometry/head/HeadMesh';
import { buildImportedHead, SYMMETRY_THRESHOLD, type ImportedHead } from '../../../src/geometry/head/importedHead';
import { MANNEQUIN_CRANIUM, measureCranium } from '../../../src/geometry/head/importedHeadPlacement';
import { buildMannequinHead } from '../../../src/geometry/head/mannequin';
import { checkManifold } from '../../../src/geometry/mesh/triangleTopology';
import { HeadFileError } from '../../../src/geometry/head/HeadFileError';
import { readHeadFile } from '../../../src/io/head/readHeadFile';
import { displaced, icosphere, splitAtSeam, turnedInsideOut, type TestMesh } from '../../io/head/meshFixtures';

type Vec3 = [number, number, number];

const centroid = (head: HeadMesh, t: number): Vec3 => [
  head.topology.centroids[t * 3]!,
  head.topology.centroids[t * 3 + 1]!,
  head.topology.centroids[t * 3 + 2]!,
];
const triangles = (head: HeadMesh): number => head.indices.length / 3;

/** Exact unsigned distance to the head's triangles (three-mesh-bvh), metres. */
function exactDistance(head: HeadMesh): (p: Vec3) => number {
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new BufferAttribute(head.positions, 3));
  geometry.setIndex(new BufferAttribute(head.indices, 1));
  const bvh = new MeshBVH(geometry, { indirect: true });
  const point = new Vector3();
  return (p) => bvh.closestPointToPoint(point.set(p[0], p[1], p[2]))!.distance;
}

/** Deterministic points in a box. */
function* boxPoints(min: Vec3, max: Vec3, count: number): Generator<Vec3> {
  let s = 12345;
  const next = (): number => {
    s = (Math.imul(s, 1103515245) + 12345) >>> 0;
    return s / 2 ** 32;
  };
  for (let i = 0; i < count; i++) yield [0, 1, 2].map((k) => min[k]! + next() * (max[k]! - min[k]!)) as Vec3;
}

function signedVolume(head: HeadMesh): number {
  const p = head.positions;
  let volume = 0;
  for (let t = 0; t < triangles(head); t++) {
    const [a, b, c] = [0, 1, 2].map((k) => head.indices[t * 3 + k]! * 3) as Vec3;
    volume +=
      p[a]! * (p[b + 1]! * p[c + 2]! - p[b + 2]! * p[c + 1]!) -
      p[a + 1]! * (p[b]! * p[c + 2]! - p[b + 2]! * p[c]!) +
      p[a + 2]! * (p[b]! * p[c + 1]! - p[b + 1]! * p[c]!);
  }
  return volume / 6;
}

const build = (mesh: TestMesh, id = 'ball'): ImportedHead => buildImportedHead({ positions: mesh.positions, indices: mesh.indices }, { id });

describe('an imported ball (icosphere, symmetric triangle for triangle)', () => {
  const mesh = icosphere(4, 3, [1, -2, 0.5]);
  let ball: ImportedHead;
  beforeAll(() => {
    ball = build(mesh);
  });

  it('is the head id, version 1, with every part a HeadMesh has', () => {
    const { head } = ball;
    expect(head.id).toBe('ball');
    expect(head.version).toBe(1);
    expect(head.positions.length).toBe(head.normals.length);
    expect(head.scalpMask.length).toBe(triangles(head));
    expect(head.mirror.length).toBe(triangles(head));
    expect(head.topology.adjacency.length).toBe(head.indices.length);
    expect(triangles(head)).toBe(5120);
  });

  it('is placed where the mannequin’s cranium is: scaled to its width, top at its top, middle at x = 0', () => {
    const { head, report } = ball;
    const cranium = measureCranium(head.positions);
    expect(cranium.width).toBeCloseTo(MANNEQUIN_CRANIUM.width, 6);
    expect(cranium.top).toBeCloseTo(MANNEQUIN_CRANIUM.top, 6);
    expect(cranium.midZ).toBeCloseTo(MANNEQUIN_CRANIUM.midZ, 6);
    // The band of a ball is its upper half: its width is the diameter.
    expect(report.scale * 3 * 2).toBeGreaterThan(MANNEQUIN_CRANIUM.width);
    expect(report.scale * 3 * 2).toBeLessThan(MANNEQUIN_CRANIUM.width * 1.01);
    expect(cranium.minX).toBeCloseTo(-cranium.maxX, 6);
    // The report's matrix takes the file's vertices to the head's.
    const m = report.matrix;
    const [x, y, z] = [mesh.positions[0]!, mesh.positions[1]!, mesh.positions[2]!];
    const placed = [m[0]! * x + m[4]! * y + m[8]! * z + m[12]!, m[1]! * x + m[5]! * y + m[9]! * z + m[13]!, m[2]! * x + m[6]! * y + m[10]! * z + m[14]!];
    let nearest = Infinity;
    for (let v = 0; v < head.positions.length / 3; v++) {
      nearest = Math.min(nearest, Math.hypot(head.positions[v * 3]! - placed[0]!, head.positions[v * 3 + 1]! - placed[1]!, head.positions[v * 3 + 2]! - placed[2]!));
    }
    expect(nearest).toBeLessThan(1e-6);
  });

  it('is symmetric: every triangle has a mirror image, whose mirror image is the triangle', () => {
    const { head, report } = ball;
    expect(report.symmetric).toBe(true);
    expect(report.symmetryMessage).toBeUndefined();
    expect(report.mirroredFraction).toBe(1);
    for (let t = 0; t < triangles(head); t++) {
      const m = head.mirror[t]!;
      expect(m).toBeGreaterThanOrEqual(0);
      expect(head.mirror[m]).toBe(t);
      const [x, y, z] = centroid(head, t);
      const [mx, my, mz] = centroid(head, m);
      expect(Math.hypot(x + mx, y - my, z - mz)).toBeLessThan(1e-6);
    }
  });

  it('has outward unit normals, a closed manifold topology and Hilbert-ordered triangles', () => {
    const { head, report } = ball;
    expect(report.openEdges).toBe(0);
    expect(head.topology.adjacency.every((t) => t >= 0)).toBe(true);
    const manifold = checkManifold(head.positions.length / 3, head.indices);
    expect([manifold.badEdges, manifold.flippedEdges, manifold.pinchedVertices, manifold.eulerCharacteristic]).toEqual([0, 0, 0, 2]);
    expect(signedVolume(head)).toBeGreaterThan(0);
    const m = report.matrix;
    const centre = [0, 1, 2].map((k) => m[k]! * 1 + m[4 + k]! * -2 + m[8 + k]! * 0.5 + m[12 + k]!);
    for (let v = 0; v < head.positions.length / 3; v++) {
      const n = [head.normals[v * 3]!, head.normals[v * 3 + 1]!, head.normals[v * 3 + 2]!];
      const out = [0, 1, 2].map((k) => head.positions[v * 3 + k]! - centre[k]!);
      expect(Math.hypot(n[0]!, n[1]!, n[2]!)).toBeCloseTo(1, 5);
      expect((n[0]! * out[0]! + n[1]! * out[1]! + n[2]! * out[2]!) / Math.hypot(out[0]!, out[1]!, out[2]!)).toBeGreaterThan(0.99);
    }
    // Consecutive triangles lie close together (a Hilbert curve), unlike the mesher's order.
    let step = 0;
    for (let t = 1; t < triangles(head); t++) {
      const [a, b] = [centroid(head, t - 1), centroid(head, t)];
      step += Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
    }
    expect(step / (triangles(head) - 1)).toBeLessThan(0.01);
  });

  it('has a signed distance grid: negative inside, positive outside, matching the exact distance', () => {
    const { head, report } = ball;
    const radius = 3 * report.scale;
    const m = report.matrix;
    const centre = [0, 1, 2].map((k) => m[k]! * 1 + m[4 + k]! * -2 + m[8 + k]! * 0.5 + m[12 + k]!) as Vec3;
    const grid = head.distance;
    // Within a cell: at the centre the distance peaks, and trilinear interpolation rounds the peak off.
    expect(Math.abs(distanceAt(grid, ...centre) + radius)).toBeLessThan(grid.cell);
    expect(distanceAt(grid, centre[0], MANNEQUIN_CRANIUM.top + 0.01, centre[2])).toBeCloseTo(0.01, 3);
    const exact = exactDistance(head);
    const errors: number[] = [];
    const lo = [0, 1, 2].map((k) => centre[k]! - radius - 0.03) as Vec3;
    const hi = [0, 1, 2].map((k) => centre[k]! + radius + 0.03) as Vec3;
    for (const p of boxPoints(lo, hi, 3000)) {
      const r = Math.hypot(p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]);
      const d = distanceAt(grid, ...p);
      // The sign is right wherever the ball's skin is more than a hair away.
      if (r < radius - 5e-4) expect(d).toBeLessThan(0);
      if (r > radius + 5e-4) expect(d).toBeGreaterThan(0);
      const e = exact(p);
      const error = Math.abs(Math.abs(d) - e);
      // Everywhere within a cell (the most is at the centre, where the distance peaks and interpolation rounds it off) …
      expect(error).toBeLessThan(grid.cell);
      // … and close near the skin.
      if (e < 0.02) errors.push(error);
    }
    errors.sort((a, b) => a - b);
    const at = (q: number): number => errors[Math.floor(q * (errors.length - 1))]!;
    console.log(`ball distance grid: cell ${(grid.cell * 1000).toFixed(2)} mm, size ${grid.size.join('×')}; |grid − exact| within 2 cm of the skin: median ${(at(0.5) * 1e3).toFixed(3)} mm, 99 % ${(at(0.99) * 1e3).toFixed(3)} mm, max ${(at(1) * 1e3).toFixed(3)} mm`);
    expect(at(0.99)).toBeLessThan(3e-4);
  });

  it('guesses a scalp: the upper part, facing out, symmetric', () => {
    const { head } = ball;
    expect(head.scalpTriangles.length).toBeGreaterThan(0);
    expect(Array.from(head.scalpTriangles)).toEqual(Array.from({ length: triangles(head) }, (_, t) => t).filter((t) => head.scalpMask[t]));
    // The topmost triangle is scalp, nothing below the mannequin's nape line is.
    let top = 0;
    for (let t = 0; t < triangles(head); t++) if (centroid(head, t)[1] > centroid(head, top)[1]) top = t;
    expect(head.scalpMask[top]).toBe(1);
    for (const t of head.scalpTriangles) expect(centroid(head, t)[1]).toBeGreaterThan(-0.08);
    for (const t of head.scalpTriangles) expect(head.scalpMask[head.mirror[t]!]).toBe(1);
  });

  it('numbers triangles the same way every time (styles index them)', () => {
    const again = build(mesh);
    expect(headFingerprint(again.head)).toBe(headFingerprint(ball.head));
    expect(Array.from(again.head.mirror)).toEqual(Array.from(ball.head.mirror));
  });

  it('takes a scalp mask of the right length as it is, and refuses another', () => {
    const mask = new Uint8Array(5120);
    mask[7] = 1;
    mask[4000] = 1;
    const { head } = buildImportedHead(mesh, { id: 'ball', scalpMask: mask });
    expect(Array.from(head.scalpTriangles)).toEqual([7, 4000]);
    expect(() => buildImportedHead(mesh, { id: 'ball', scalpMask: new Uint8Array(10) })).toThrow(
      new HeadFileError('The scalp mask has 10 entries; this head has 5,120 triangles.'),
    );
    expect(() => buildImportedHead(mesh, { id: 'ball', scalpMask: new Uint8Array(5120).fill(2) })).toThrow(HeadFileError);
  });
});

describe('cleaning what a file gives', () => {
  const ball = icosphere(3);

  it('joins a mesh split at a seam, so a closed ball has a neighbour across every edge', () => {
    const { mesh, duplicates } = splitAtSeam(ball);
    expect(duplicates).toBeGreaterThan(50);
    const split = checkManifold(mesh.positions.length / 3, mesh.indices);
    expect(split.badEdges).toBeGreaterThan(0);
    const { head, report } = build(mesh);
    expect(report.weldedVertices).toBe(duplicates);
    expect(report.openEdges).toBe(0);
    expect(head.topology.adjacency.every((t) => t >= 0)).toBe(true);
    expect(head.positions.length / 3).toBe(ball.positions.length / 3);
  });

  it('turns an inside-out mesh, and triangles wound against their neighbours, outward', () => {
    const inside = build(turnedInsideOut(ball));
    expect(inside.report.flippedTriangles).toBe(1280);
    expect(signedVolume(inside.head)).toBeGreaterThan(0);
    const mixed = turnedInsideOut(ball);
    for (let t = 0; t < 1280; t += 2) {
      mixed.indices.set(ball.indices.subarray(t * 3, t * 3 + 3), t * 3);
    }
    const fixed = build(mixed);
    expect(checkManifold(fixed.head.positions.length / 3, fixed.head.indices).flippedEdges).toBe(0);
    expect(signedVolume(fixed.head)).toBeGreaterThan(0);
    expect(fixed.report.symmetric).toBe(true);
  });

  it('drops triangles with a repeated corner, no area, or the corners of another', () => {
    const extra = Array.from(ball.indices);
    extra.push(0, 0, 1); // repeated corner
    extra.push(ball.indices[0]!, ball.indices[2]!, ball.indices[1]!); // a repeat, wound the other way
    extra.push(...ball.indices.subarray(30, 33)); // a repeat
    const positions = Float32Array.from([...ball.positions, 0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1]);
    const n = ball.positions.length / 3;
    extra.push(n, n + 1, n + 2); // collinear: no area
    const { report, head } = buildImportedHead({ positions, indices: Uint32Array.from(extra) }, { id: 'x' });
    expect(report.droppedTriangles).toBe(4);
    expect(triangles(head)).toBe(1280);
    expect(head.positions.length / 3).toBe(n);
  });

  it('refuses a mesh with no size, or with nothing left once cleaned', () => {
    const point = { positions: new Float32Array(12).fill(2), indices: Uint32Array.of(0, 1, 2, 0, 2, 3, 0, 3, 1, 1, 3, 2) };
    expect(() => buildImportedHead(point, { id: 'x' })).toThrow(new HeadFileError('The mesh has no size: all its vertices are at one point.'));
    const flat = { positions: Float32Array.of(0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0), indices: Uint32Array.of(0, 1, 2, 1, 2, 3, 0, 1, 3, 0, 2, 3) };
    expect(() => buildImportedHead(flat, { id: 'x' })).toThrow(
      new HeadFileError('Once coincident vertices are joined and flat triangles dropped, the mesh has 0 triangles left; a head needs at least 4.'),
    );
  });
});

describe('the sign of the distance on imperfect meshes', () => {
  /** Points in the cube around the ball of the head placed from a ball of radius 1 at the origin, with their distance from its centre in radii. */
  function* around(report: ImportedHead['report'], count: number): Generator<{ p: Vec3; r: number; y: number }> {
    const m = report.matrix;
    const c = [m[12]!, m[13]!, m[14]!] as Vec3;
    for (const p of boxPoints([c[0] - 0.11, c[1] - 0.11, c[2] - 0.11], [c[0] + 0.11, c[1] + 0.11, c[2] + 0.11], count)) {
      yield { p, r: Math.hypot(p[0] - c[0], p[1] - c[1], p[2] - c[2]) / report.scale, y: (p[1] - c[1]) / report.scale };
    }
  }

  it('is right away from a hole in the mesh (a bowl: a ball with its bottom cut off)', () => {
    const ball = icosphere(4);
    const kept: number[] = [];
    for (let t = 0; t < ball.indices.length / 3; t++) {
      let y = 0;
      for (let k = 0; k < 3; k++) y += ball.positions[ball.indices[t * 3 + k]! * 3 + 1]! / 3;
      if (y > -0.6) kept.push(...ball.indices.subarray(t * 3, t * 3 + 3));
    }
    const { head, report } = buildImportedHead({ positions: ball.positions, indices: Uint32Array.from(kept) }, { id: 'bowl' });
    expect(report.openEdges).toBeGreaterThan(0);
    let checked = 0;
    for (const { p, r, y } of around(report, 5000)) {
      if (y < -0.5 || Math.abs(r - 1) < 0.01) continue;
      expect(distanceAt(head.distance, ...p) < 0).toBe(r < 1);
      checked++;
    }
    expect(checked).toBeGreaterThan(2000);
  });

  it('counts a closed part inside another (an eye in a head) as inside', () => {
    const outer = icosphere(3);
    const inner = icosphere(2, 0.3, [0.2, 0.1, 0.3]);
    const n = outer.positions.length / 3;
    const mesh = {
      positions: Float32Array.from([...outer.positions, ...inner.positions]),
      indices: Uint32Array.from([...outer.indices, ...Array.from(inner.indices, (i) => i + n)]),
    };
    const { head, report } = buildImportedHead(mesh, { id: 'eye' });
    for (const { p, r } of around(report, 3000)) {
      if (Math.abs(r - 1) < 0.02) continue;
      expect(distanceAt(head.distance, ...p) < 0).toBe(r < 1);
    }
  });
});

describe('symmetry', () => {
  const ball = icosphere(4);
  // After placement 1 raw unit is about 8 cm: raw offsets are given in metres through this.
  const metre = 1 / (MANNEQUIN_CRANIUM.width / 2);

  it('turns Mirror off, and says why, on a lopsided head', () => {
    const lopsided = displaced(ball, (x, y, z) => {
      const bulge = x > 0.2 ? 1 + 0.25 * (x - 0.2) : 1;
      return [x * bulge, y * bulge, z * bulge];
    });
    const { head, report } = build(lopsided);
    expect(report.symmetric).toBe(false);
    expect(report.mirroredFraction).toBeLessThan(SYMMETRY_THRESHOLD);
    expect(report.symmetryMessage).toMatch(
      /^Only \d+ % of the scalp triangles have a mirror image across the head’s middle, so Mirror is turned off on this head\./,
    );
    expect(head.mirror.every((m) => m === -1)).toBe(true);
  });

  it('keeps Mirror on a head symmetric to within 2 mm (each vertex moved up to 1 mm, independently)', () => {
    let s = 99;
    const jitter = (): number => {
      s = (Math.imul(s, 1103515245) + 12345) >>> 0;
      return (s / 2 ** 32 - 0.5) * 2 * 0.001 * metre;
    };
    const rough = displaced(ball, (x, y, z) => [x + jitter(), y + jitter(), z + jitter()]);
    const { head, report } = build(rough);
    console.log(`ball with 1 mm jitter: ${(report.mirroredFraction * 100).toFixed(1)} % mirrored, deviation ${(report.symmetryDeviation * 1000).toFixed(2)} mm`);
    expect(report.symmetric).toBe(true);
    for (let t = 0; t < triangles(head); t++) {
      const m = head.mirror[t]!;
      if (m >= 0) expect(head.mirror[m]).toBe(t);
    }
  });

  it('finds the mirror plane of a head placed off centre and turned a few degrees', () => {
    // An egg (not a ball: a ball is symmetric about every plane through its centre), moved and turned.
    const egg = displaced(ball, (x, y, z) => {
      const p = [x * 0.8, y, z * (z > 0 ? 1.25 : 1)];
      const yaw = (4 * Math.PI) / 180;
      const roll = (3 * Math.PI) / 180;
      const rx = p[0]! * Math.cos(yaw) + p[2]! * Math.sin(yaw);
      const rz = -p[0]! * Math.sin(yaw) + p[2]! * Math.cos(yaw);
      return [rx * Math.cos(roll) - p[1]! * Math.sin(roll) + 0.3, rx * Math.sin(roll) + p[1]! * Math.cos(roll), rz];
    });
    const { report } = build(egg);
    console.log(`turned egg: ${(report.mirroredFraction * 100).toFixed(1)} % mirrored, deviation ${(report.symmetryDeviation * 1000).toFixed(3)} mm`);
    expect(report.symmetric).toBe(true);
    expect(report.mirroredFraction).toBeGreaterThan(0.99);
  });
});

describe('the mannequin, imported as if from a file', () => {
  let mannequin: HeadMesh;
  let imported: ImportedHead;
  beforeAll(() => {
    mannequin = buildMannequinHead();
    imported = buildImportedHead({ positions: mannequin.positions, indices: mannequin.indices }, { id: 'copy' });
  });

  it('measures as MANNEQUIN_CRANIUM says (the constants placement aims at)', () => {
    const cranium = measureCranium(mannequin.positions);
    expect(cranium.top).toBeCloseTo(MANNEQUIN_CRANIUM.top, 4);
    expect(cranium.width).toBeCloseTo(MANNEQUIN_CRANIUM.width, 4);
    expect(cranium.midZ).toBeCloseTo(MANNEQUIN_CRANIUM.midZ, 4);
  });

  it('comes back where it was, at its size, symmetric', () => {
    const { head, report } = imported;
    expect(Math.abs(report.scale - 1)).toBeLessThan(5e-4);
    expect(report.symmetric).toBe(true);
    expect(report.mirroredFraction).toBeGreaterThan(0.99);
    expect(report.openEdges).toBe(0);
    expect(triangles(head)).toBe(triangles(mannequin));
    const m = report.matrix;
    expect(Math.hypot(m[12]!, m[13]!, m[14]!)).toBeLessThan(2e-4);
  });

  it('has a distance grid that is the exact distance near the skin, with the sign of the mannequin’s own', () => {
    // The mannequin's own grid samples its sculpted field, which is not a true distance away from the skin.
    const exact = exactDistance(mannequin);
    const errors: number[] = [];
    for (const p of boxPoints([-0.1, -0.12, -0.12], [0.1, 0.13, 0.13], 4000)) {
      const e = exact(p);
      if (e > 0.02) continue;
      const own = distanceAt(mannequin.distance, ...p);
      const d = distanceAt(imported.head.distance, ...p);
      if (Math.abs(own) > 1e-3) expect(Math.sign(d)).toBe(Math.sign(own));
      errors.push(Math.abs(Math.abs(d) - e));
    }
    errors.sort((a, b) => a - b);
    const at = (q: number): number => errors[Math.floor(q * (errors.length - 1))]!;
    console.log(`mannequin imported: |grid − exact distance| within 2 cm of the skin: median ${(at(0.5) * 1e3).toFixed(3)} mm, 99 % ${(at(0.99) * 1e3).toFixed(3)} mm, max ${(at(1) * 1e3).toFixed(3)} mm (${errors.length} points)`);
    expect(at(0.99)).toBeLessThan(5e-4);
  });

  it('guesses a scalp that is mostly the mannequin’s', () => {
    const { head } = imported;
    let shared = 0;
    let guessed = 0;
    let own = 0;
    // By area, matching each triangle to the mannequin's triangle with the nearest centroid.
    const cells = new Map<string, number[]>();
    const cellOf = (c: Vec3, d = [0, 0, 0]): string => c.map((x, k) => Math.floor(x / 0.004) + d[k]!).join(',');
    for (let t = 0; t < triangles(mannequin); t++) {
      const k = cellOf(centroid(mannequin, t));
      (cells.get(k) ?? cells.set(k, []).get(k)!).push(t);
    }
    const nearest = (c: Vec3): number => {
      let best = -1;
      let bestDistance = Infinity;
      for (let dx = -1; dx <= 1; dx++)
        for (let dy = -1; dy <= 1; dy++)
          for (let dz = -1; dz <= 1; dz++) {
            for (const t of cells.get(cellOf(c, [dx, dy, dz])) ?? []) {
              const o = centroid(mannequin, t);
              const d = Math.hypot(o[0] - c[0], o[1] - c[1], o[2] - c[2]);
              if (d < bestDistance) [best, bestDistance] = [t, d];
            }
          }
      return best;
    };
    for (const t of mannequin.scalpTriangles) own += mannequin.topology.areas[t]!;
    for (const t of head.scalpTriangles) {
      guessed += head.topology.areas[t]!;
      if (mannequin.scalpMask[nearest(centroid(head, t))]) shared += head.topology.areas[t]!;
    }
    console.log(`mannequin imported: guessed scalp ${(guessed * 1e4).toFixed(0)} cm², its own ${(own * 1e4).toFixed(0)} cm², shared ${(shared * 1e4).toFixed(0)} cm²`);
    expect(shared / own).toBeGreaterThan(0.9);
    expect(shared / guessed).toBeGreaterThan(0.9);
  });
});

const dataDir = path.resolve(process.cwd(), '../shared/data');
const haveData = existsSync(dataDir);
if (!haveData) console.log(`importedHead: the LeePerrySmith tests skip: ${dataDir} (real test material) is absent.`);

describe.skipIf(!haveData)('a real scanned head imported (LeePerrySmith.glb)', () => {
  let imported: ImportedHead;
  let milliseconds = 0;
  beforeAll(async () => {
    const raw = await readHeadFile(new Uint8Array(readFileSync(path.join(dataDir, 'heads/LeePerrySmith.glb'))), 'LeePerrySmith.glb');
    const started = performance.now();
    imported = buildImportedHead(raw, { id: 'lee-perry-smith' });
    milliseconds = performance.now() - started;
  });

  // How long the build takes is a figure for a bench, not a test: it is printed here and asserted nowhere.
  it('builds, and says what it built', () => {
    const { report } = imported;
    console.log(
      `LeePerrySmith: built in ${milliseconds.toFixed(0)} ms; ${report.vertices} vertices (${report.weldedVertices} welded), ${report.triangles} triangles, ${report.openEdges} open edges, scale ${report.scale.toFixed(5)} m per unit; ${(report.mirroredFraction * 100).toFixed(1)} % of the scalp mirrored, shape deviation ${(report.symmetryDeviation * 1000).toFixed(2)} mm; symmetric: ${report.symmetric}`,
    );
    expect(report.triangles).toBe(imported.head.indices.length / 3);
  });

  it('welds to a closed manifold', () => {
    const { head, report } = imported;
    expect(report.weldedVertices).toBe(9279 - head.positions.length / 3);
    expect(report.openEdges).toBe(0);
    const manifold = checkManifold(head.positions.length / 3, head.indices);
    expect([manifold.badEdges, manifold.flippedEdges]).toEqual([0, 0]);
    expect(signedVolume(imported.head)).toBeGreaterThan(0);
  });

  it('is scaled to a real head’s size', () => {
    const { head } = imported;
    const lo = [Infinity, Infinity, Infinity];
    const hi = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < head.positions.length; i++) {
      lo[i % 3] = Math.min(lo[i % 3]!, head.positions[i]!);
      hi[i % 3] = Math.max(hi[i % 3]!, head.positions[i]!);
    }
    expect(hi[1]).toBeCloseTo(MANNEQUIN_CRANIUM.top, 4);
    // A bust: shoulders 35–55 cm across, the head 18–26 cm front to back.
    expect(hi[0]! - lo[0]!).toBeGreaterThan(0.35);
    expect(hi[0]! - lo[0]!).toBeLessThan(0.55);
    expect(hi[2]! - lo[2]!).toBeGreaterThan(0.18);
    expect(hi[2]! - lo[2]!).toBeLessThan(0.3);
  });

  it('guesses a scalp on top of the head', () => {
    const { head } = imported;
    let area = 0;
    for (const t of head.scalpTriangles) area += head.topology.areas[t]!;
    expect(area).toBeGreaterThan(0.04);
    expect(area).toBeLessThan(0.11);
    let top = 0;
    for (let t = 0; t < triangles(head); t++) if (centroid(head, t)[1] > centroid(head, top)[1]) top = t;
    expect(head.scalpMask[top]).toBe(1);
    for (const t of head.scalpTriangles) expect(centroid(head, t)[1]).toBeGreaterThan(-0.08);
  });

  it('reports honestly whether it is symmetric', () => {
    const { head, report } = imported;
    // The scan's shape is symmetric to under a millimetre, but its triangles are not laid out in mirror pairs.
    expect(report.symmetryDeviation).toBeLessThan(0.002);
    expect(report.symmetric).toBe(report.mirroredFraction >= SYMMETRY_THRESHOLD);
    if (!report.symmetric) {
      expect(report.symmetryMessage).toMatch(/^Only \d+ % of the scalp triangles have a mirror image across the head’s middle, so Mirror is turned off on this head\. Its shape is symmetric to within \d\.\d mm, but its triangles are not laid out in mirror pairs\.$/);
      expect(head.mirror.every((m) => m === -1)).toBe(true);
    }
  });

  it('has a distance grid with the top of the head on the surface', () => {
    const { head } = imported;
    let top = 0;
    for (let v = 0; v < head.positions.length / 3; v++) if (head.positions[v * 3 + 1]! > head.positions[top * 3 + 1]!) top = v;
    const p: Vec3 = [head.positions[top * 3]!, head.positions[top * 3 + 1]!, head.positions[top * 3 + 2]!];
    expect(Math.abs(distanceAt(head.distance, ...p))).toBeLessThan(3e-4);
    expect(distanceAt(head.distance, p[0], p[1] + 0.01, p[2])).toBeCloseTo(0.01, 3);
    expect(distanceAt(head.distance, p[0], p[1] - 0.03, p[2])).toBeLessThan(-0.02);
    // Near the skin it matches the exact distance.
    const exact = exactDistance(head);
    const errors: number[] = [];
    for (const q of boxPoints([-0.12, -0.05, -0.13], [0.12, 0.14, 0.13], 3000)) {
      const e = exact(q);
      if (e > 0.02) continue;
      errors.push(Math.abs(Math.abs(distanceAt(head.distance, ...q)) - e));
    }
    errors.sort((a, b) => a - b);
    const at = (q: number): number => errors[Math.floor(q * (errors.length - 1))]!;
    console.log(`LeePerrySmith distance grid: cell ${(head.distance.cell * 1e3).toFixed(2)} mm, ${head.distance.size.join('×')}; |error| within 2 cm of the skin: median ${(at(0.5) * 1e3).toFixed(3)} mm, 99 % ${(at(0.99) * 1e3).toFixed(3)} mm`);
    expect(at(0.99)).toBeLessThan(1e-3);
  });
});
