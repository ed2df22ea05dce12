import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../../src/geometry/head/mannequin';
import type { HairStyle, Vec3 } from '../../../src/model/HairStyle';
import { LIMITS } from '../../../src/model/limits';
import { insertControlPoint, moveControlPoint, OpError, removeControlPoint } from '../../../src/model/ops';
import { validateStyle } from '../../../src/model/validateStyle';
import { freezeAll, id, isFrozenAll, styleWithWisps } from '../styleFixtures';

let head: HeadMesh;
let style: HairStyle;
let snapshot: string;
beforeAll(() => {
  head = buildMannequinHead();
  style = freezeAll(styleWithWisps(head, 3));
  snapshot = JSON.stringify(style);
});

const w2 = id('w2');
const strand = (): readonly Vec3[] => style.wisps[1]!.keyStrand;
const shifted = (p: Vec3, dy: number): Vec3 => [p[0], p[1] + dy, p[2]];

/** The op changed only wisps[1]'s key strand: everything else is the input's, by identity. */
function expectOnlyKeyStrandChanged(next: HairStyle): void {
  expect(next.wisps[0]).toBe(style.wisps[0]);
  expect(next.wisps[2]).toBe(style.wisps[2]);
  expect(next.wisps[1]!.triangles).toBe(style.wisps[1]!.triangles);
  expect(next.wisps[1]!.params).toBe(style.wisps[1]!.params);
  expect(next.hair).toBe(style.hair);
  expect(JSON.stringify(style)).toBe(snapshot);
  expect(isFrozenAll(next)).toBe(true);
  expect(validateStyle(JSON.parse(JSON.stringify(next)), head).ok).toBe(true);
}

describe('moveControlPoint', () => {
  it('moves one control point', () => {
    const to = shifted(strand()[2]!, -0.01);
    const next = moveControlPoint(style, { wispId: w2, index: 2, position: to });
    expect(next.wisps[1]!.keyStrand).toEqual([strand()[0], strand()[1], to, strand()[3], strand()[4]]);
    expect(next.wisps[1]!.keyStrand[2]).not.toBe(to); // copied, so the caller's array cannot change the document
    expectOnlyKeyStrandChanged(next);
  });

  it('returns the same style when the point does not move', () => {
    expect(moveControlPoint(style, { wispId: w2, index: 3, position: [...strand()[3]!] })).toBe(style);
  });

  it.each<[string, number, () => Vec3, RegExp]>([
    ['the root', 0, () => shifted(strand()[0]!, 0.01), /the root \(control point 0\) is fixed to its anchor triangle/],
    ['an index past the end', 5, () => strand()[4]!, /index must be a whole number from 1 to 4 \(got 5\)$/],
    ['a fractional index', 1.5, () => strand()[1]!, /\(got 1\.5\)$/],
    ['a NaN coordinate', 2, () => [NaN, 0, 0], /position\[0\] must be a finite number \(got NaN\)$/],
    ['a coordinate beyond 2 m', 2, () => [0, 2.5, 0], /position\[1\] must be from -2 to 2 \(got 2\.5\)$/],
    ['a point onto its neighbour', 2, () => shifted(strand()[1]!, 1e-5), /control points 1 and 2 would be closer than 0\.1 mm$/],
  ])('refuses %s with an OpError', (_, index, position, message) => {
    const call = (): HairStyle => moveControlPoint(style, { wispId: w2, index, position: position() });
    expect(call).toThrow(OpError);
    expect(call).toThrow(message);
  });
});

describe('insertControlPoint', () => {
  it('inserts a point at the given index', () => {
    const mid: Vec3 = strand()[1]!.map((x, c) => (x + strand()[2]![c]!) / 2) as unknown as Vec3;
    const next = insertControlPoint(style, { wispId: w2, index: 2, position: mid });
    expect(next.wisps[1]!.keyStrand).toEqual([strand()[0], strand()[1], mid, strand()[2], strand()[3], strand()[4]]);
    // Untouched points are shared too.
    expect(next.wisps[1]!.keyStrand[4]).toBe(strand()[3]);
    expectOnlyKeyStrandChanged(next);
  });

  it('appends at index = length, lengthening the strand', () => {
    const tip = shifted(strand()[4]!, -0.02);
    const next = insertControlPoint(style, { wispId: w2, index: 5, position: tip });
    expect(next.wisps[1]!.keyStrand).toHaveLength(6);
    expect(next.wisps[1]!.keyStrand[5]).toEqual(tip);
  });

  it.each<[string, number, () => Vec3, RegExp]>([
    ['before the root', 0, () => shifted(strand()[0]!, 0.01), /nothing can go before the root/],
    ['past the end', 6, () => shifted(strand()[4]!, -0.02), /index must be a whole number from 1 to 5 \(got 6\)$/],
    ['on top of a neighbour', 3, () => strand()[2]!, /control points 2 and 3 would be closer than 0\.1 mm$/],
    ['an Infinity coordinate', 3, () => [0, Infinity, 0], /position\[1\] must be a finite number \(got Infinity\)$/],
  ])('refuses a point %s with an OpError', (_, index, position, message) => {
    const call = (): HairStyle => insertControlPoint(style, { wispId: w2, index, position: position() });
    expect(call).toThrow(OpError);
    expect(call).toThrow(message);
  });

  it('refuses a 65th control point', () => {
    const points: Vec3[] = Array.from({ length: LIMITS.maxControlPoints }, (_, k) => shifted(strand()[0]!, k * 0.002));
    const full: HairStyle = { ...style, wisps: style.wisps.map((w, i) => (i === 1 ? { ...w, keyStrand: points } : w)) };
    expect(() => insertControlPoint(full, { wispId: w2, index: 64, position: [0, -1, 0] })).toThrow(/at most 64 control points/);
  });
});

describe('removeControlPoint', () => {
  it('removes a point', () => {
    const next = removeControlPoint(style, { wispId: w2, index: 3 });
    expect(next.wisps[1]!.keyStrand).toEqual([strand()[0], strand()[1], strand()[2], strand()[4]]);
    expectOnlyKeyStrandChanged(next);
  });

  it('never removes the root, never leaves fewer than two points', () => {
    expect(() => removeControlPoint(style, { wispId: w2, index: 0 })).toThrow('removeControlPoint: the root (control point 0) cannot be removed');
    let short = style;
    for (let k = 4; k >= 2; k--) short = removeControlPoint(short, { wispId: w2, index: k });
    expect(short.wisps[1]!.keyStrand).toEqual([strand()[0], strand()[1]]);
    expect(() => removeControlPoint(short, { wispId: w2, index: 1 })).toThrow(/needs at least 2 control points$/);
  });

  it('refuses an index past the end and an unknown wisp', () => {
    expect(() => removeControlPoint(style, { wispId: w2, index: 5 })).toThrow(OpError);
    expect(() => removeControlPoint(style, { wispId: id('w7'), index: 1 })).toThrow('the style has no wisp "w7"');
  });
});
