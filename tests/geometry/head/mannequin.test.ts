import { beforeAll, describe, expect, it } from 'vitest';
import { headKey, type HeadMesh } from '../../../src/geometry/head/HeadMesh';
import { headFingerprint } from '../../../src/geometry/head/headFingerprint';
import { buildMannequinHead, MANNEQUIN_FINGERPRINT, MANNEQUIN_VERSION } from '../../../src/geometry/head/mannequin';
import { mannequinSdf } from '../../../src/geometry/head/mannequinSdf';
import { checkManifold } from '../../../src/geometry/mesh/triangleTopology';

let head: HeadMesh;
beforeAll(() => {
  head = buildMannequinHead();
});

const vertex = (v: number): [number, number, number] => [head.positions[v * 3]!, head.positions[v * 3 + 1]!, head.positions[v * 3 + 2]!];
const centroid = (t: number): [number, number, number] => [
  head.topology.centroids[t * 3]!,
  head.topology.centroids[t * 3 + 1]!,
  head.topology.centroids[t * 3 + 2]!,
];
const triangles = (): number => head.indices.length / 3;

/** Nearest scalp-or-not triangle to a point, by centroid. */
function nearestTriangle(p: [number, number, number]): number {
  let best = -1;
  let bestDistance = Infinity;
  for (let t = 0; t < triangles(); t++) {
    const c = centroid(t);
    const d = Math.hypot(c[0] - p[0], c[1] - p[1], c[2] - p[2]);
    if (d < bestDistance) {
      bestDistance = d;
      best = t;
    }
  }
  return best;
}

describe('the mannequin head', () => {
  it('is named mannequin-1 and is the mesh that name stands for', () => {
    expect(headKey(head)).toBe('mannequin-1');
    expect(MANNEQUIN_VERSION).toBe(1);
    // Styles made on mannequin-1 index these exact triangles.
    expect(headFingerprint(head)).toBe(MANNEQUIN_FINGERPRINT);
  });

  it('is a closed, consistently wound 2-manifold of genus 0', () => {
    const report = checkManifold(head.positions.length / 3, head.indices);
    expect(report.badEdges).toBe(0);
    expect(report.flippedEdges).toBe(0);
    expect(report.pinchedVertices).toBe(0);
    expect(report.eulerCharacteristic).toBe(2);
    // Every edge has its neighbour recorded.
    expect(head.topology.adjacency.every((t) => t >= 0)).toBe(true);
  });

  it('has 20,000–60,000 triangles and no degenerate ones', () => {
    expect(triangles()).toBeGreaterThanOrEqual(20_000);
    expect(triangles()).toBeLessThanOrEqual(60_000);
    const areas = Array.from(head.topology.areas);
    expect(Math.min(...areas)).toBeGreaterThan(1e-7); // 0.1 mm²
  });

  it('is symmetric about x = 0: every vertex has a mirror image within 1e-6 m', () => {
    const cell = 1e-3;
    const grid = new Map<string, number[]>();
    const key = (x: number, y: number, z: number) => `${Math.round(x / cell)},${Math.round(y / cell)},${Math.round(z / cell)}`;
    const vertices = head.positions.length / 3;
    for (let v = 0; v < vertices; v++) {
      const [x, y, z] = vertex(v);
      const k = key(x, y, z);
      (grid.get(k) ?? grid.set(k, []).get(k)!).push(v);
    }
    let worst = 0;
    for (let v = 0; v < vertices; v++) {
      const [x, y, z] = vertex(v);
      let nearest = Infinity;
      const [ix, iy, iz] = [Math.round(-x / cell), Math.round(y / cell), Math.round(z / cell)];
      for (let dx = -1; dx <= 1; dx++)
        for (let dy = -1; dy <= 1; dy++)
          for (let dz = -1; dz <= 1; dz++) {
            for (const w of grid.get(`${ix + dx},${iy + dy},${iz + dz}`) ?? []) {
              const [wx, wy, wz] = vertex(w);
              nearest = Math.min(nearest, Math.hypot(wx + x, wy - y, wz - z));
            }
          }
      worst = Math.max(worst, nearest);
    }
    expect(worst).toBeLessThan(1e-6);
  });

  it('has unit normals that point out of the head', () => {
    const vertices = head.positions.length / 3;
    for (let v = 0; v < vertices; v++) {
      const n = [head.normals[v * 3]!, head.normals[v * 3 + 1]!, head.normals[v * 3 + 2]!] as const;
      expect(Math.abs(Math.hypot(...n) - 1)).toBeLessThan(1e-5);
    }
    // Enclosed volume is positive: triangles are wound with outward faces.
    let volume = 0;
    let disagreeing = 0;
    for (let t = 0; t < triangles(); t++) {
      const [a, b, c] = [head.indices[t * 3]!, head.indices[t * 3 + 1]!, head.indices[t * 3 + 2]!].map(vertex) as unknown as [
        number[],
        number[],
        number[],
      ];
      const u = [b[0]! - a[0]!, b[1]! - a[1]!, b[2]! - a[2]!];
      const w = [c[0]! - a[0]!, c[1]! - a[1]!, c[2]! - a[2]!];
      const face = [u[1]! * w[2]! - u[2]! * w[1]!, u[2]! * w[0]! - u[0]! * w[2]!, u[0]! * w[1]! - u[1]! * w[0]!];
      volume += (a[0]! * face[0]! + a[1]! * face[1]! + a[2]! * face[2]!) / 6;
      // Each corner's smooth normal agrees with the face it belongs to.
      for (let k = 0; k < 3; k++) {
        const v = head.indices[t * 3 + k]!;
        const dot = head.normals[v * 3]! * face[0]! + head.normals[v * 3 + 1]! * face[1]! + head.normals[v * 3 + 2]! * face[2]!;
        if (dot <= 0) disagreeing++;
      }
    }
    // A head is a few litres.
    expect(volume).toBeGreaterThan(0.002);
    expect(volume).toBeLessThan(0.008);
    expect(disagreeing).toBe(0);
    // A step along the normal leaves the head.
    for (let v = 0; v < vertices; v += 97) {
      const [x, y, z] = vertex(v);
      const s = 1e-3;
      expect(mannequinSdf(x + s * head.normals[v * 3]!, y + s * head.normals[v * 3 + 1]!, z + s * head.normals[v * 3 + 2]!)).toBeGreaterThan(0);
    }
  });

  it('is a head of adult size: about 0.24 m tall, y up, face toward +z', () => {
    const min = [Infinity, Infinity, Infinity];
    const max = [-Infinity, -Infinity, -Infinity];
    let noseTip = 0;
    for (let v = 0; v < head.positions.length / 3; v++) {
      const p = vertex(v);
      for (let k = 0; k < 3; k++) {
        min[k] = Math.min(min[k]!, p[k]!);
        max[k] = Math.max(max[k]!, p[k]!);
      }
      if (p[2] > vertex(noseTip)[2]) noseTip = v;
    }
    expect(max[1]! - min[1]!).toBeGreaterThan(0.22);
    expect(max[1]! - min[1]!).toBeLessThan(0.26);
    expect(max[0]! + min[0]!).toBeCloseTo(0, 6);
    // Head width ear to ear and depth, front to back.
    expect(max[0]! - min[0]!).toBeGreaterThan(0.15);
    expect(max[0]! - min[0]!).toBeLessThan(0.2);
    expect(max[2]! - min[2]!).toBeGreaterThan(0.2);
    expect(max[2]! - min[2]!).toBeLessThan(0.25);
    // The most forward point is the nose: on the midline, below the eyes, above the mouth.
    const [nx, ny] = vertex(noseTip);
    expect(Math.abs(nx)).toBeLessThan(0.005);
    expect(ny).toBeGreaterThan(-0.04);
    expect(ny).toBeLessThan(0.0);
  });

  it('has a scalp of at least 1,500 evenly sized triangles', () => {
    expect(head.scalpTriangles.length).toBeGreaterThanOrEqual(1500);
    expect(head.scalpTriangles.length).toBe(head.scalpMask.reduce((n, m) => n + m, 0));
    const areas = Array.from(head.scalpTriangles, (t) => head.topology.areas[t]!);
    expect(Math.max(...areas) / Math.min(...areas)).toBeLessThanOrEqual(4);
    // A real scalp is about 600–800 cm².
    const total = areas.reduce((s, a) => s + a, 0);
    expect(total).toBeGreaterThan(0.05);
    expect(total).toBeLessThan(0.09);
  });

  it('grows hair above a natural hairline, not on the face or ears', () => {
    const scalp = (p: [number, number, number]) => head.scalpMask[nearestTriangle(p)] === 1;
    expect(scalp([0, 0.125, 0])).toBe(true); // crown
    expect(scalp([0, 0.05, -0.11])).toBe(true); // back of the head
    expect(scalp([0, -0.045, -0.1])).toBe(true); // nape
    expect(scalp([0.064, 0.075, 0.04])).toBe(true); // temple, behind the corner of the forehead
    expect(scalp([0.068, -0.012, 0.016])).toBe(true); // sideburn, in front of the ear
    expect(scalp([0, 0.06, 0.095])).toBe(false); // forehead
    expect(scalp([0, 0.036, 0.094])).toBe(false); // brow
    expect(scalp([0.05, 0.0, 0.06])).toBe(false); // cheek
    expect(scalp([0.085, 0.0, -0.015])).toBe(false); // ear
    expect(scalp([0, -0.1, -0.07])).toBe(false); // neck below the nape
    expect(scalp([0, -0.09, 0.06])).toBe(false); // chin
  });

  it('has a mirror map: an involution onto the mirrored scalp triangles', () => {
    for (let t = 0; t < triangles(); t++) {
      const m = head.mirror[t]!;
      expect(m).toBeGreaterThanOrEqual(0);
      expect(m).not.toBe(t);
      expect(head.mirror[m]).toBe(t);
    }
    for (const t of head.scalpTriangles) {
      const m = head.mirror[t]!;
      expect(head.scalpMask[m]).toBe(1);
      const [x, y, z] = centroid(t);
      const [mx, my, mz] = centroid(m);
      expect(Math.hypot(mx + x, my - y, mz - z)).toBeLessThan(1e-3);
    }
  });

  it('adjacency is symmetric and crosses real shared edges', () => {
    for (let t = 0; t < triangles(); t += 7) {
      for (let e = 0; e < 3; e++) {
        const u = head.topology.adjacency[t * 3 + e]!;
        const back = [0, 1, 2].map((k) => head.topology.adjacency[u * 3 + k]);
        expect(back).toContain(t);
        const a = head.indices[t * 3 + e]!;
        const b = head.indices[t * 3 + ((e + 1) % 3)]!;
        const corners = [head.indices[u * 3]!, head.indices[u * 3 + 1]!, head.indices[u * 3 + 2]!];
        expect(corners).toContain(a);
        expect(corners).toContain(b);
      }
    }
  });

  it('numbers triangles so that a compact patch of scalp is a few index runs', () => {
    const start = head.scalpTriangles[Math.floor(head.scalpTriangles.length / 2)]!;
    const patch = new Set([start]);
    const queue = [start];
    while (patch.size < 250 && queue.length) {
      const t = queue.shift()!;
      for (let e = 0; e < 3; e++) {
        const n = head.topology.adjacency[t * 3 + e]!;
        if (head.scalpMask[n] && !patch.has(n)) {
          patch.add(n);
          queue.push(n);
        }
      }
    }
    const sorted = [...patch].sort((a, b) => a - b);
    const runs = sorted.filter((t, i) => i === 0 || t !== sorted[i - 1]! + 1).length;
    expect(runs).toBeLessThan(50);
  });

  it('is deterministic: two builds number every triangle the same way', () => {
    const again = buildMannequinHead();
    expect(again.indices).toEqual(head.indices);
    expect(again.positions).toEqual(head.positions);
    expect(again.scalpMask).toEqual(head.scalpMask);
  });
});
