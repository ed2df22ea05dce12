import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../../src/geometry/head/mannequin';
import type { HairStyle } from '../../../src/model/HairStyle';
import { copyKeyStrand, duplicateWisp, OpError } from '../../../src/model/ops';
import { validateStyle } from '../../../src/model/validateStyle';
import { centroid, id, isFrozenAll, scalpRun, STRAIGHT_OUT, styleWithWisps, withLocalKeyStrand } from '../styleFixtures';

let head: HeadMesh;
let style: HairStyle;
let snapshot: string;
beforeAll(() => {
  head = buildMannequinHead();
  style = withLocalKeyStrand(head, styleWithWisps(head, 3), 1, STRAIGHT_OUT);
  snapshot = JSON.stringify(style);
});

const w2 = id('w2');
const free = (): number[] => scalpRun(head, 12_000, 6);

describe('duplicateWisp', () => {
  it('appends a copy on the new triangles with the same params and key strand shape', () => {
    const triangles = free();
    const next = duplicateWisp(style, { head, wispId: w2, triangles });
    expect(next.wisps).toHaveLength(4);
    const copy = next.wisps[3]!;
    expect(copy.id).toBe('w4');
    expect(copy.triangles).toEqual(triangles);
    expect(copy.params).toBe(style.wisps[1]!.params);
    expect(copy.keyStrand[0]).toEqual(centroid(head, triangles[0]!));
    // The strand stands well clear of the scalp, so nothing was pushed: the shape is the source's.
    const shape = copyKeyStrand(next, head, copy.id).points;
    shape.forEach((p, i) => p.forEach((x, k) => expect(x).toBeCloseTo(STRAIGHT_OUT[i]![k]!, 9)));
    for (let i = 0; i < 3; i++) expect(next.wisps[i]).toBe(style.wisps[i]);
    expect(JSON.stringify(style)).toBe(snapshot);
    expect(isFrozenAll(next)).toBe(true);
    expect(validateStyle(JSON.parse(JSON.stringify(next)), head)).toEqual({ ok: true, style: next });
  });

  it('uses a given id and takes a typed-array selection', () => {
    const copy = duplicateWisp(style, { head, wispId: w2, triangles: Uint32Array.from(free()), id: id('copy') }).wisps[3]!;
    expect(copy.id).toBe('copy');
    expect(Array.isArray(copy.triangles)).toBe(true);
  });

  it.each<[string, () => Parameters<typeof duplicateWisp>[1], RegExp]>([
    ['an unknown wisp', () => ({ head, wispId: id('w9'), triangles: free() }), /^duplicateWisp: the style has no wisp "w9"$/],
    ['triangles of another wisp', () => ({ head, wispId: w2, triangles: [...free(), style.wisps[0]!.triangles[0]!] }), /already belongs to wisp "w1"$/],
    ['the source\'s own triangles', () => ({ head, wispId: w2, triangles: [...style.wisps[1]!.triangles] }), /already belongs to wisp "w2"$/],
    ['an id in use', () => ({ head, wispId: w2, triangles: free(), id: id('w1') }), /already has a wisp "w1"$/],
    ['no triangles', () => ({ head, wispId: w2, triangles: [] }), /a wisp needs 1 to 30000 triangles$/],
  ])('refuses %s with an OpError', (_, args, message) => {
    const call = (): HairStyle => duplicateWisp(style, args());
    expect(call).toThrow(OpError);
    expect(call).toThrow(message);
  });

  it('refuses a copy that would take the style over the strand budget', () => {
    const dense: HairStyle = { ...style, hair: { ...style.hair, densityScale: 4 }, density: { default: 1000, overrides: [] } };
    const used = new Set(style.wisps.flatMap((w) => w.triangles));
    const many = Array.from(head.scalpTriangles).filter((t) => !used.has(t)).slice(0, 4000);
    expect(() => duplicateWisp(dense, { head, wispId: w2, triangles: many })).toThrow(/duplicateWisp: the style would grow about \d+ strands/);
  });
});
