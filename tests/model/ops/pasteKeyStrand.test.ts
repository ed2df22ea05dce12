import { beforeAll, describe, expect, it } from 'vitest';
import { distanceAt } from '../../../src/geometry/head/DistanceGrid';
import type { HeadMesh } from '../../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../../src/geometry/head/mannequin';
import { KEY_STRAND_CLEARANCE } from '../../../src/model/defaultKeyStrand';
import type { HairStyle, Vec3 } from '../../../src/model/HairStyle';
import { copyKeyStrand, OpError, pasteKeyStrand, type KeyStrandShape } from '../../../src/model/ops';
import { validateStyle } from '../../../src/model/validateStyle';
import { centroid, freezeAll, id, isFrozenAll, STRAIGHT_OUT, styleWithWisps, withLocalKeyStrand } from '../styleFixtures';

let head: HeadMesh;
let style: HairStyle;
let straight: HairStyle;
let snapshot: string;
beforeAll(() => {
  head = buildMannequinHead();
  style = freezeAll(styleWithWisps(head, 4));
  // w1's strand stands straight out of the scalp, so pasting it anywhere pushes nothing out.
  straight = withLocalKeyStrand(head, style, 0, STRAIGHT_OUT);
  snapshot = JSON.stringify(straight);
});

const [w1, w2, w3, w4] = [id('w1'), id('w2'), id('w3'), id('w4')];

function expectClose(a: readonly Vec3[], b: readonly Vec3[], digits: number): void {
  expect(a).toHaveLength(b.length);
  a.forEach((p, i) => p.forEach((x, k) => expect(x).toBeCloseTo(b[i]![k]!, digits)));
}

const clearance = (p: Vec3): number => distanceAt(head.distance, p[0], p[1], p[2]);

describe('copyKeyStrand', () => {
  it('gives the control points in the root frame, the root at the origin', () => {
    const shape = copyKeyStrand(straight, head, w1);
    expect(shape.points[0]).toEqual([0, 0, 0]);
    expectClose(shape.points, STRAIGHT_OUT, 12);
    expect(isFrozenAll(shape)).toBe(true);
  });

  it('refuses an unknown wisp or another head', () => {
    expect(() => copyKeyStrand(style, head, id('w9'))).toThrow('copyKeyStrand: the style has no wisp "w9"');
    expect(() => copyKeyStrand(style, { ...head, version: 2 }, w1)).toThrow(OpError);
  });
});

describe('pasteKeyStrand', () => {
  it('pasting a wisp\'s own shape back gives (nearly) the same key strand', () => {
    // w2 keeps createWisp's default strand, which drapes close over the scalp (≥ 6 mm).
    const shape = copyKeyStrand(style, head, w2);
    const next = pasteKeyStrand(style, { head, shape, targets: [w2] });
    expect(next.wisps[1]!.keyStrand[0]).toEqual(style.wisps[1]!.keyStrand[0]);
    expectClose(next.wisps[1]!.keyStrand, style.wisps[1]!.keyStrand, 9);
  });

  it('carries the shape into each target\'s own root frame, root on its anchor; other wisps are shared', () => {
    const shape = copyKeyStrand(straight, head, w1);
    const next = pasteKeyStrand(straight, { head, shape, targets: [w2, w4] });
    for (const w of [1, 3]) {
      const wisp = next.wisps[w]!;
      expect(wisp.keyStrand[0]).toEqual(centroid(head, wisp.triangles[0]!));
      // No push-out happened here (the points are well clear), so the local coordinates are the source's.
      for (const p of wisp.keyStrand.slice(1)) expect(clearance(p)).toBeGreaterThan(KEY_STRAND_CLEARANCE);
      expectClose(copyKeyStrand(next, head, wisp.id).points, STRAIGHT_OUT, 9);
      expect(wisp.triangles).toBe(straight.wisps[w]!.triangles);
      expect(wisp.params).toBe(straight.wisps[w]!.params);
    }
    expect(next.wisps[0]).toBe(straight.wisps[0]);
    expect(next.wisps[2]).toBe(straight.wisps[2]);
    expect(JSON.stringify(straight)).toBe(snapshot);
    expect(isFrozenAll(next)).toBe(true);
    expect(validateStyle(JSON.parse(JSON.stringify(next)), head)).toEqual({ ok: true, style: next });
  });

  it('pushes points that would come near the skin out to the clearance', () => {
    // Along the scalp, 1–2 mm above the tangent plane: the head curves up into it.
    const low: KeyStrandShape = { points: [[0, 0, 0], [0.02, 0, 0.001], [0.04, 0, 0.002], [0.06, 0, 0.002]] };
    const next = pasteKeyStrand(style, { head, shape: low, targets: [w3] });
    const strand = next.wisps[2]!.keyStrand;
    expect(strand).toHaveLength(4);
    for (const p of strand.slice(1)) expect(clearance(p)).toBeGreaterThanOrEqual(KEY_STRAND_CLEARANCE);
    // Some point really was pushed: it now stands further out than the shape said.
    const local = copyKeyStrand(next, head, w3).points;
    expect(local.some((p, i) => p[2] > low.points[i]![2] + 0.001)).toBe(true);
    expect(validateStyle(JSON.parse(JSON.stringify(next)), head).ok).toBe(true);
  });

  it('returns the same style when no strand changes, and for no targets', () => {
    const shape = copyKeyStrand(straight, head, w1);
    const once = pasteKeyStrand(straight, { head, shape, targets: [w2, w2] });
    expect(pasteKeyStrand(once, { head, shape, targets: [w2] })).toBe(once);
    expect(pasteKeyStrand(straight, { head, shape, targets: [] })).toBe(straight);
  });

  it.each<[string, () => Parameters<typeof pasteKeyStrand>[1], RegExp]>([
    ['an unknown target', () => ({ head, shape: copyKeyStrand(style, head, w1), targets: [w2, id('w9')] }), /^pasteKeyStrand: the style has no wisp "w9"$/],
    ['a one-point shape', () => ({ head, shape: { points: [[0, 0, 0]] }, targets: [w2] }), /number of control points in the shape must be a whole number from 2 to 64/],
    ['a shape that is no array', () => ({ head, shape: { points: 'x' } as unknown as KeyStrandShape, targets: [w2] }), /must hold an array of points$/],
    ['a point that is not a number', () => ({ head, shape: { points: [[0, 0, 0], [0, Number.NaN, 0.02]] }, targets: [w2] }), /shape point 1\[1\] must be a finite number/],
    ['points that coincide', () => ({ head, shape: { points: [[0, 0, 0], [0, 0, 0.02], [0, 0, 0.02]] }, targets: [w2] }), /control points 1 and 2 would be closer than 0\.1 mm on wisp "w2"$/],
    ['another head', () => ({ head: { ...head, version: 2 }, shape: copyKeyStrand(style, head, w1), targets: [w2] }), /not on "mannequin" version 2$/],
  ])('refuses %s with an OpError, changing nothing', (_, args, message) => {
    const call = (): HairStyle => pasteKeyStrand(style, args());
    expect(call).toThrow(OpError);
    expect(call).toThrow(message);
  });
});
