import { beforeAll, describe, expect, it } from 'vitest';
import { distanceAt } from '../../src/geometry/head/DistanceGrid';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import { defaultKeyStrand, KEY_STRAND_CLEARANCE } from '../../src/model/defaultKeyStrand';
import { emptyStyle, type HairStyle, type Vec3 } from '../../src/model/HairStyle';
import { keyStrandFromNeighbours, NeighbourShapes } from '../../src/model/keyStrandFromNeighbours';
import { LIMITS } from '../../src/model/limits';
import { createWisp, moveControlPoint } from '../../src/model/ops';
import { snapChangedWisps } from '../../src/model/precision';
import { validateStyle } from '../../src/model/validateStyle';
import { tangentAt } from './keyStrandLie';
import { centroid, extremeScalpTriangle } from './styleFixtures';

let head: HeadMesh;
beforeAll(() => {
  head = buildMannequinHead();
});

/** The scalp triangle whose centroid is nearest p. */
const nearestTriangle = (p: Vec3): number => extremeScalpTriangle(head, (c) => -Math.hypot(c[0] - p[0], c[1] - p[1], c[2] - p[2]));

/** `count` free scalp triangles around `t` (breadth first over adjacency), `t` first. */
function patchAround(t: number, count: number): number[] {
  const out = [t];
  const seen = new Set(out);
  for (let i = 0; i < out.length && out.length < count; i++) {
    for (let e = 0; e < 3; e++) {
      const n = head.topology.adjacency[out[i]! * 3 + e]!;
      if (n >= 0 && head.scalpMask[n] === 1 && !seen.has(n)) {
        seen.add(n);
        out.push(n);
      }
    }
  }
  return out.slice(0, count);
}

const length = (strand: readonly Vec3[]): number => strand.slice(1).reduce((sum, p, i) => sum + Math.hypot(p[0] - strand[i]![0], p[1] - strand[i]![1], p[2] - strand[i]![2]), 0);
const degrees = (a: Vec3, b: Vec3): number => (Math.acos(Math.min(1, a[0] * b[0] + a[1] * b[1] + a[2] * b[2])) * 180) / Math.PI;

/** A style with default wisps at the given head points (snapped as the studio stores them), the tips of `lengthen` pulled `drop` m down. */
function styleAt(points: readonly Vec3[], lengthen: readonly number[] = [], drop = 0.1): HairStyle {
  let style = emptyStyle(head, 'Neighbours');
  for (const p of points) {
    const before = style;
    style = snapChangedWisps(before, createWisp(style, { head, triangles: patchAround(nearestTriangle(p), 12) }));
  }
  for (const i of lengthen) {
    const wisp = style.wisps[i]!;
    const tip = wisp.keyStrand.at(-1)!;
    style = moveControlPoint(style, { wispId: wisp.id, index: wisp.keyStrand.length - 1, position: [tip[0], tip[1] - drop, tip[2]] });
  }
  return style;
}

/** Head points on the right side of the mannequin, a few centimetres apart. */
const SIDE: readonly Vec3[] = [
  [0.08, 0.1, 0],
  [0.08, 0.08, -0.03],
  [0.075, 0.12, 0.02],
];

describe('keyStrandFromNeighbours', () => {
  it('gives the combed default where there are no wisps', () => {
    const anchor = head.scalpTriangles[7000]!;
    expect(keyStrandFromNeighbours(head, [], anchor)).toEqual(defaultKeyStrand(head, anchor));
  });

  it('gives the combed default, exactly, next to wisps nobody has shaped (as stored, on the 10 µm grid)', () => {
    const style = styleAt(SIDE);
    const anchor = nearestTriangle([0.085, 0.09, -0.012]);
    expect(keyStrandFromNeighbours(head, style.wisps, anchor)).toEqual(defaultKeyStrand(head, anchor));
  });

  it('continues a shaped neighbour: beside it, about its length and its lie 2 cm from the root', () => {
    const style = styleAt([SIDE[0]!], [0], 0.1);
    const shaped = style.wisps[0]!;
    const anchor = patchAround(shaped.triangles[0]!, 200).at(-1)!;
    expect(Math.hypot(...(centroid(head, anchor).map((x, k) => x - shaped.keyStrand[0]![k]!) as [number, number, number]))).toBeGreaterThan(0.005);
    const strand = keyStrandFromNeighbours(head, style.wisps, anchor);
    expect(strand[0]).toEqual(centroid(head, anchor));
    expect(length(strand) / length(shaped.keyStrand)).toBeGreaterThan(0.9);
    expect(length(strand) / length(shaped.keyStrand)).toBeLessThan(1.1);
    expect(length(strand)).toBeGreaterThan(length(defaultKeyStrand(head, anchor)) * 1.3);
    expect(degrees(tangentAt(strand), tangentAt(shaped.keyStrand))).toBeLessThan(10);
  });

  it('weighs the nearer neighbour more: lengths between its and the other one, nearer the nearer', () => {
    // w1 long, w2 as grown; anchors along the way from w1 to w2.
    const style = styleAt([SIDE[0]!, [0.06, 0.06, -0.07]], [0], 0.12);
    const [a, b] = style.wisps.map((w) => length(w.keyStrand)) as [number, number];
    const nearA = keyStrandFromNeighbours(head, style.wisps, nearestTriangle([0.08, 0.09, -0.015]));
    const nearB = keyStrandFromNeighbours(head, style.wisps, nearestTriangle([0.065, 0.065, -0.06]));
    expect(length(nearA)).toBeGreaterThan(length(nearB));
    expect(length(nearA)).toBeLessThan(a);
    expect(length(nearB)).toBeGreaterThan(b);
    expect(length(nearA) - b).toBeGreaterThan((a - b) / 2);
    expect(length(nearB) - b).toBeLessThan((a - b) / 2);
  });

  it('takes only the nearest four wisps: a fifth, farther one changes nothing', () => {
    const near = styleAt([...SIDE, [0.07, 0.13, -0.02]], [0, 1]);
    const far = styleAt([...SIDE, [0.07, 0.13, -0.02], [-0.08, 0.05, -0.02]], [0, 1, 4]);
    const anchor = nearestTriangle([0.082, 0.1, -0.015]);
    expect(keyStrandFromNeighbours(head, far.wisps, anchor)).toEqual(keyStrandFromNeighbours(head, near.wisps, anchor));
  });

  it('hangs hair lengthened on the side down the back from the crown, not out behind it', () => {
    const style = styleAt(SIDE, [0, 1, 2], 0.15);
    const crown = extremeScalpTriangle(head, (c) => c[1]);
    const strand = keyStrandFromNeighbours(head, style.wisps, crown);
    const tip = strand.at(-1)!;
    const root = strand[0]!;
    expect(length(strand)).toBeGreaterThan(0.2);
    // Well below the root and within a few centimetres of the back of the skull, as long hair falls.
    expect(root[1] - tip[1]).toBeGreaterThan(0.1);
    expect(distanceAt(head.distance, tip[0], tip[1], tip[2])).toBeLessThan(0.06);
  });

  it('stays clear of the skin, spaced, within the limits, and valid as a wisp; the same every time', () => {
    const style = styleAt(SIDE, [0, 2], 0.08);
    const shapes = new NeighbourShapes(head, style.wisps);
    for (const anchor of [nearestTriangle([0, 0.13, 0.03]), nearestTriangle([0.07, 0.02, -0.07]), nearestTriangle([-0.07, 0.1, 0.02]), nearestTriangle([0.05, 0.09, 0.07])]) {
      const strand = shapes.keyStrandAt(anchor);
      expect(strand[0]).toEqual(centroid(head, anchor));
      for (const p of strand.slice(1)) expect(distanceAt(head.distance, p[0], p[1], p[2])).toBeGreaterThanOrEqual(KEY_STRAND_CLEARANCE);
      for (let i = 1; i < strand.length; i++) expect(Math.hypot(...(strand[i]!.map((x, k) => x - strand[i - 1]![k]!) as [number, number, number]))).toBeGreaterThan(LIMITS.minControlPointSpacing);
      expect(keyStrandFromNeighbours(head, style.wisps, anchor)).toEqual(strand);
    }
    const grown = createWisp(style, { head, triangles: [nearestTriangle([0.06, 0.11, -0.04])], shape: 'neighbours' });
    expect(grown.wisps.at(-1)!.keyStrand).toEqual(keyStrandFromNeighbours(head, style.wisps, nearestTriangle([0.06, 0.11, -0.04])));
    expect(validateStyle(JSON.parse(JSON.stringify(grown)), head).ok).toBe(true);
    // The op's default is still the combed strand.
    const plain = createWisp(style, { head, triangles: [nearestTriangle([0.06, 0.11, -0.04])] });
    expect(plain.wisps.at(-1)!.keyStrand).toEqual(defaultKeyStrand(head, nearestTriangle([0.06, 0.11, -0.04])));
  });
});
