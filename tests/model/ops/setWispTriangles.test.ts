import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../../src/geometry/head/mannequin';
import type { HairStyle } from '../../../src/model/HairStyle';
import { OpError, setWispTriangles } from '../../../src/model/ops';
import { validateStyle } from '../../../src/model/validateStyle';
import { centroid, freezeAll, id, isFrozenAll, scalpRun, styleWithWisps } from '../styleFixtures';

let head: HeadMesh;
let style: HairStyle;
let snapshot: string;
beforeAll(() => {
  head = buildMannequinHead();
  style = freezeAll(styleWithWisps(head, 3));
  snapshot = JSON.stringify(style);
});

const w2 = id('w2');

describe('setWispTriangles', () => {
  it('grows a wisp without moving its key strand while the anchor stays', () => {
    const old = style.wisps[1]!;
    const triangles = [...old.triangles, ...scalpRun(head, 12_000, 4)];
    const next = setWispTriangles(style, { head, wispId: w2, triangles });
    const wisp = next.wisps[1]!;
    expect(wisp.triangles).toEqual(triangles);
    expect(wisp.keyStrand).toBe(old.keyStrand);
    expect(wisp.params).toBe(old.params);
    expect(wisp.id).toBe('w2');
    expect(next.wisps[0]).toBe(style.wisps[0]);
    expect(next.wisps[2]).toBe(style.wisps[2]);
    expect(JSON.stringify(style)).toBe(snapshot);
    expect(isFrozenAll(next)).toBe(true);
  });

  it('translates the whole key strand when the anchor changes, so the root sits on the new centroid', () => {
    const old = style.wisps[1]!;
    const anchor = scalpRun(head, 12_000, 1)[0]!;
    const next = setWispTriangles(style, { head, wispId: w2, triangles: [anchor, ...old.triangles] });
    const to = centroid(head, anchor);
    const d = [to[0] - old.keyStrand[0]![0], to[1] - old.keyStrand[0]![1], to[2] - old.keyStrand[0]![2]];
    const moved = next.wisps[1]!.keyStrand;
    expect(moved[0]).toEqual(to);
    for (let k = 1; k < moved.length; k++) for (let c = 0; c < 3; c++) expect(moved[k]![c]).toBeCloseTo(old.keyStrand[k]![c]! + d[c]!, 12);
    expect(validateStyle(JSON.parse(JSON.stringify(next)), head).ok).toBe(true);
  });

  it('may reorder its own triangles (a new anchor among them)', () => {
    const old = style.wisps[1]!;
    const reordered = [...old.triangles].reverse();
    const next = setWispTriangles(style, { head, wispId: w2, triangles: reordered });
    expect(next.wisps[1]!.keyStrand[0]).toEqual(centroid(head, reordered[0]!));
  });

  it('returns the same style when the triangles are the same', () => {
    expect(setWispTriangles(style, { head, wispId: w2, triangles: [...style.wisps[1]!.triangles] })).toBe(style);
  });

  it.each<[string, () => number[], RegExp]>([
    ['a triangle of another wisp', () => [...style.wisps[1]!.triangles, style.wisps[0]!.triangles[0]!], /already belongs to wisp "w1"$/],
    ['a triangle off the scalp', () => [head.scalpMask.indexOf(0)], /is not on the scalp$/],
    ['no triangles', () => [], /a wisp needs 1 to 30000 triangles/],
  ])('refuses %s with an OpError', (_, triangles, message) => {
    const call = (): HairStyle => setWispTriangles(style, { head, wispId: w2, triangles: triangles() });
    expect(call).toThrow(OpError);
    expect(call).toThrow(message);
  });

  it('refuses an unknown wisp', () => {
    expect(() => setWispTriangles(style, { head, wispId: id('nope'), triangles: scalpRun(head, 12_000, 1) })).toThrow('setWispTriangles: the style has no wisp "nope"');
  });
});
