import fc from 'fast-check';
import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import type { HairStyle, Vec3, Wisp } from '../../src/model/HairStyle';
import { LIMITS } from '../../src/model/limits';
import { moveControlPoint } from '../../src/model/ops/moveControlPoint';
import { onGrid, snapChangedWisps, snapCoordinate, snapWisp, STEPS_PER_METRE } from '../../src/model/precision';
import { validateStyle } from '../../src/model/validateStyle';
import { runs } from '../fuzzSettings';
import { freezeAll, isFrozenAll, styleWithWisps } from './styleFixtures';

let head: HeadMesh;
let style: HairStyle;
beforeAll(() => {
  head = buildMannequinHead();
  style = styleWithWisps(head, 3);
});

/** Coordinates the document holds: |v| ≤ 2 m, and a few beyond. */
const coordinate = fc.oneof(
  fc.double({ min: -LIMITS.maxCoordinate, max: LIMITS.maxCoordinate, noNaN: true }),
  fc.integer({ min: -200_000, max: 200_000 }).map((steps) => steps / STEPS_PER_METRE),
  fc.double({ min: -1e6, max: 1e6, noNaN: true }),
);

const withKeyStrand = (wisp: Wisp, keyStrand: Vec3[]): Wisp => freezeAll({ ...wisp, keyStrand });

describe('the 10 µm grid', () => {
  it('snaps to the nearest grid step, idempotently, never to −0', () => {
    fc.assert(
      fc.property(coordinate, (v) => {
        const s = snapCoordinate(v);
        expect(snapCoordinate(s)).toBe(s);
        expect(Object.is(s, -0)).toBe(false);
        expect(onGrid(s)).toBe(true);
        expect(Math.abs(s - v)).toBeLessThanOrEqual(0.5 / STEPS_PER_METRE + Math.abs(v) * 1e-15);
      }),
      { numRuns: runs(2000) },
    );
    expect(snapCoordinate(0.123456)).toBe(0.12346);
    expect(snapCoordinate(-0.0000049)).toBe(0);
    expect(Object.is(snapCoordinate(-0.0000049), 0)).toBe(true);
    expect(Object.is(snapCoordinate(-0), 0)).toBe(true);
  });

  it('knows which coordinates are on it', () => {
    fc.assert(
      fc.property(fc.integer({ min: -200_000, max: 200_000 }), (steps) => {
        expect(onGrid(steps / STEPS_PER_METRE)).toBe(true);
      }),
    );
    expect(onGrid(0)).toBe(true);
    expect(onGrid(-0)).toBe(false);
    expect(onGrid(0.1 + 0.2)).toBe(false);
    expect(onGrid(0.3)).toBe(true);
    expect(onGrid(1e-6)).toBe(false);
    expect(onGrid(NaN)).toBe(false);
  });
});

describe('snapWisp', () => {
  it('puts every point but the root on the grid and keeps the root exactly', () => {
    const wisp = style.wisps[0]!;
    const root = wisp.keyStrand[0]!;
    expect(root.some((v) => !onGrid(v))).toBe(true);
    const moved = withKeyStrand(wisp, [root, ...wisp.keyStrand.slice(1).map((p) => p.map((v) => v + 1.234e-7) as unknown as Vec3)]);
    const snapped = snapWisp(moved);
    expect(snapped).not.toBe(moved);
    expect(snapped.keyStrand[0]).toBe(root);
    for (const p of snapped.keyStrand.slice(1)) for (const v of p) expect(onGrid(v)).toBe(true);
    expect(snapped.triangles).toBe(moved.triangles);
    expect(snapped.params).toBe(moved.params);
    // Unchanged points keep their identity, changed ones are new.
    const kept: Vec3 = [0.1, 0.2, 0.3];
    const partly = snapWisp(withKeyStrand(wisp, [root, kept, [0.1, 0.25, 0.3000001]]));
    expect(partly.keyStrand[1]).toBe(kept);
    expect(partly.keyStrand[2]).toEqual([0.1, 0.25, 0.3]);
  });

  it('returns the same wisp when its points are already on the grid', () => {
    const once = snapWisp(withKeyStrand(style.wisps[1]!, [style.wisps[1]!.keyStrand[0]!, [0.05, 0.1, 0.02], [0.0512345, 0.12, 0.03]]));
    expect(snapWisp(once)).toBe(once);
    const onGridWisp = withKeyStrand(style.wisps[1]!, [style.wisps[1]!.keyStrand[0]!, [0.05, 0.1, 0.02], [0.06, 0.12, 0.03]]);
    expect(snapWisp(onGridWisp)).toBe(onGridWisp);
  });

  it('leaves a wisp as it is when snapping would bring two points closer than the spline allows', () => {
    const root = style.wisps[0]!.keyStrand[0]!;
    // 7.12 steps along x and y: 10.07 steps apart (the minimum is 10); on the grid, 7 and 7: 9.9 steps.
    const a: Vec3 = [0.1, 0.1, 0.1];
    const b: Vec3 = [0.1000712, 0.1000712, 0.1];
    const gap = (p: Vec3, q: Vec3) => Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
    expect(gap(a, b)).toBeGreaterThanOrEqual(LIMITS.minControlPointSpacing);
    expect(gap(a, b.map(snapCoordinate) as unknown as Vec3)).toBeLessThan(LIMITS.minControlPointSpacing);
    const close = withKeyStrand(style.wisps[0]!, [root, a, b]);
    expect(snapWisp(close)).toBe(close);
  });

  it('keeps a valid style valid', () => {
    fc.assert(
      fc.property(fc.array(fc.tuple(coordinate, coordinate, coordinate), { minLength: 1, maxLength: 6 }), (points) => {
        const wisp = style.wisps[2]!;
        const keyStrand: Vec3[] = [wisp.keyStrand[0]!, ...points.map(([x, y, z]) => [x * 1e-6, y * 1e-6, z * 1e-6] as Vec3).map((p, i) => [p[0] + 0.01 * (i + 1), p[1], p[2]] as Vec3)];
        const edited = freezeAll({ ...style, wisps: [style.wisps[0]!, style.wisps[1]!, withKeyStrand(wisp, keyStrand)] });
        fc.pre(validateStyle(edited, head).ok);
        const snapped = freezeAll({ ...edited, wisps: edited.wisps.map(snapWisp) });
        expect(validateStyle(snapped, head).ok).toBe(true);
      }),
      { numRuns: runs(300) },
    );
  });
});

describe('snapChangedWisps', () => {
  it('snaps only the wisps an edit changed, keeping the others and the style when nothing moved', () => {
    const base = freezeAll({ ...style, wisps: style.wisps.map(snapWisp) });
    const w1 = base.wisps[1]!;
    const next = moveControlPoint(base, { wispId: w1.id, index: 2, position: [0.0412345678, 0.1, 0.05] });
    const snapped = snapChangedWisps(base, next);
    expect(snapped).not.toBe(next);
    expect(snapped.wisps[0]).toBe(base.wisps[0]);
    expect(snapped.wisps[2]).toBe(base.wisps[2]);
    expect(snapped.wisps[1]!.keyStrand[2]).toEqual([0.04123, 0.1, 0.05]);
    expect(snapped.wisps[1]!.keyStrand[1]).toBe(w1.keyStrand[1]);
    expect(snapped.hair).toBe(next.hair);
    expect(isFrozenAll(snapped)).toBe(true);
    expect(validateStyle(snapped, head).ok).toBe(true);
    expect(snapChangedWisps(base, base)).toBe(base);
    // An edit that lands on the grid needs no new document.
    const onGridEdit = moveControlPoint(base, { wispId: w1.id, index: 2, position: [0.04, 0.1, 0.05] });
    expect(snapChangedWisps(base, onGridEdit)).toBe(onGridEdit);
  });

  it('deep-freezes what it makes from an unfrozen document', () => {
    const next = { ...style, wisps: [style.wisps[0]!, { ...style.wisps[1]!, keyStrand: [style.wisps[1]!.keyStrand[0]!, [0.1, 0.2, 0.3000001] as Vec3, [0.1, 0.25, 0.3] as Vec3] }] };
    const snapped = snapChangedWisps(style, next);
    expect(snapped.wisps[1]!.keyStrand[1]).toEqual([0.1, 0.2, 0.3]);
    expect(isFrozenAll(snapped)).toBe(true);
  });

  it('leaves wisps that were already there alone, even off the grid', () => {
    const offGrid = freezeAll({ ...style, wisps: [withKeyStrand(style.wisps[0]!, [style.wisps[0]!.keyStrand[0]!, [0.1, 0.2, 0.3000001], [0.1, 0.25, 0.3]]), style.wisps[1]!] });
    const next = freezeAll({ ...offGrid, name: 'renamed' });
    expect(snapChangedWisps(offGrid, next)).toBe(next);
  });
});
