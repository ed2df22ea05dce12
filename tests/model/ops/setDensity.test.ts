import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../../src/geometry/head/mannequin';
import type { HairStyle } from '../../../src/model/HairStyle';
import { OpError, setDensity } from '../../../src/model/ops';
import { validateStyle } from '../../../src/model/validateStyle';
import { freezeAll, isFrozenAll, scalpRun, styleWithWisps } from '../styleFixtures';

let head: HeadMesh;
let style: HairStyle;
let snapshot: string;
let t: number[];
beforeAll(() => {
  head = buildMannequinHead();
  t = scalpRun(head, 3000, 6).sort((a, b) => a - b);
  // Overrides on t[1] (80) and t[4] (200) to start from.
  style = freezeAll(setDensity(setDensity(styleWithWisps(head, 3), { head, triangles: [t[1]!], density: 80 }), { head, triangles: [t[4]!], density: 200 }));
  snapshot = JSON.stringify(style);
});

describe('setDensity', () => {
  it('adds overrides in triangle order and replaces existing ones', () => {
    const next = setDensity(style, { head, triangles: [t[5]!, t[0]!, t[4]!, t[0]!], density: 60 });
    expect(next.density.overrides).toEqual([
      [t[0], 60],
      [t[1], 80],
      [t[4], 60],
      [t[5], 60],
    ]);
    expect(next.density.overrides[1]).toBe(style.density.overrides[0]);
    expect(next.density.default).toBe(150);
    expect(next.wisps).toBe(style.wisps);
    expect(next.hair).toBe(style.hair);
    expect(JSON.stringify(style)).toBe(snapshot);
    expect(isFrozenAll(next)).toBe(true);
    expect(validateStyle(JSON.parse(JSON.stringify(next)), head).ok).toBe(true);
  });

  it('removes the override of a triangle set back to the default', () => {
    const next = setDensity(style, { head, triangles: [t[1]!, t[2]!], density: 150 });
    expect(next.density.overrides).toEqual([[t[4], 200]]);
  });

  it('returns the same style when nothing changes', () => {
    expect(setDensity(style, { head, triangles: [t[1]!], density: 80 })).toBe(style);
    expect(setDensity(style, { head, triangles: [t[2]!, t[3]!], density: 150 })).toBe(style);
    expect(setDensity(style, { head, triangles: [], density: 10 })).toBe(style);
  });

  it.each<[string, () => Parameters<typeof setDensity>[1], RegExp]>([
    ['a density above 1000', () => ({ head, triangles: [t[0]!], density: 1500 }), /density must be from 0 to 1000 \(got 1500\)$/],
    ['a negative density', () => ({ head, triangles: [t[0]!], density: -1 }), /\(got -1\)$/],
    ['a NaN density', () => ({ head, triangles: [t[0]!], density: NaN }), /density must be a finite number \(got NaN\)$/],
    ['a triangle off the scalp', () => ({ head, triangles: [head.scalpMask.indexOf(0)], density: 10 }), /triangle \d+ is not on the scalp$/],
    ['a triangle out of range', () => ({ head, triangles: [-1], density: 10 }), /triangle must be a whole number from 0 to 44547 \(got -1\)$/],
  ])('refuses %s with an OpError', (_, args, message) => {
    const call = (): HairStyle => setDensity(style, args());
    expect(call).toThrow(OpError);
    expect(call).toThrow(message);
  });

  it('refuses a density that would take the style over the strand budget', () => {
    const big = setDensity(style, { head, triangles: [], density: 1 });
    const all = Array.from(head.scalpTriangles);
    // The wisps hold only 24 triangles: painting the whole scalp at 1000 is fine ...
    expect(setDensity(big, { head, triangles: all, density: 1000 }).density.overrides).toHaveLength(all.length);
    // ... but not once a wisp covers a large part of it (see createWisp's budget test for the wisp side).
    expect(() => setDensity({ ...style, hair: { ...style.hair, densityScale: 4 }, wisps: [{ ...style.wisps[0]!, triangles: all.slice(0, 4000) }] }, { head, triangles: all, density: 1000 })).toThrow(
      /would grow about \d+ strands/,
    );
  });
});
