import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../../src/geometry/head/mannequin';
import { DEFAULT_WISP_PARAMS, emptyStyle, type HairStyle, type Wisp } from '../../../src/model/HairStyle';
import { LIMITS } from '../../../src/model/limits';
import { createWisp, OpError } from '../../../src/model/ops';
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

const free = (): number[] => scalpRun(head, 12_000, 6);

describe('createWisp', () => {
  it('appends a wisp with the next id, the triangles, the default key strand and parameters', () => {
    const triangles = free();
    const next = createWisp(style, { head, triangles });
    expect(next.wisps).toHaveLength(4);
    const wisp = next.wisps[3]!;
    expect(wisp.id).toBe('w4');
    expect(wisp.triangles).toEqual(triangles);
    expect(wisp.triangles).not.toBe(triangles);
    expect(wisp.params).toEqual(DEFAULT_WISP_PARAMS);
    expect(wisp.keyStrand).toHaveLength(5);
    expect(wisp.keyStrand[0]).toEqual(centroid(head, triangles[0]!));
    // Everything else is the input's, by identity.
    for (let i = 0; i < 3; i++) expect(next.wisps[i]).toBe(style.wisps[i]);
    expect(next.hair).toBe(style.hair);
    expect(next.density).toBe(style.density);
    expect(JSON.stringify(style)).toBe(snapshot);
    expect(isFrozenAll(next)).toBe(true);
    expect(validateStyle(JSON.parse(JSON.stringify(next)), head)).toEqual({ ok: true, style: next });
  });

  it('takes a typed-array selection and stores a plain array', () => {
    const wisp = createWisp(style, { head, triangles: Uint32Array.from(free()) }).wisps[3]!;
    expect(Array.isArray(wisp.triangles)).toBe(true);
    expect(wisp.triangles).toEqual(free());
  });

  it('uses a given id', () => {
    expect(createWisp(style, { head, triangles: free(), id: id('fringe') }).wisps[3]!.id).toBe('fringe');
  });

  it('grows the first wisp of an empty style as w1', () => {
    const next = createWisp(emptyStyle(head, 'New'), { head, triangles: free() });
    expect(next.wisps.map((w) => w.id)).toEqual(['w1']);
  });

  const taken = (): number => style.wisps[1]!.triangles[3]!;
  const nonScalp = (): number => head.scalpMask.indexOf(0);
  it.each<[string, () => Parameters<typeof createWisp>[1] | (() => HairStyle), RegExp]>([
    ['a triangle off the scalp', () => ({ head, triangles: [...free(), nonScalp()] }), /^createWisp: triangle \d+ is not on the scalp$/],
    ['a triangle of another wisp', () => ({ head, triangles: [taken(), ...free()] }), /^createWisp: triangle \d+ already belongs to wisp "w2"$/],
    ['a triangle listed twice', () => ({ head, triangles: [...free(), free()[2]!] }), /is listed twice$/],
    ['a triangle out of range', () => ({ head, triangles: [44_548] }), /triangle must be a whole number from 0 to 44547 \(got 44548\)$/],
    ['a fractional triangle', () => ({ head, triangles: [1.5] }), /\(got 1\.5\)$/],
    ['no triangles', () => ({ head, triangles: [] }), /a wisp needs 1 to 30000 triangles$/],
    ['an id in use', () => ({ head, triangles: free(), id: id('w2') }), /already has a wisp "w2"$/],
    ['a malformed id', () => ({ head, triangles: free(), id: id('my wisp') }), /"my wisp" is not a wisp id/],
    ['another head', () => ({ head: { ...head, version: 2 }, triangles: free() }), /made on head "mannequin" version 1, not on "mannequin" version 2$/],
  ])('refuses %s with an OpError', (_, args, message) => {
    const call = (): HairStyle => createWisp(style, args() as Parameters<typeof createWisp>[1]);
    expect(call).toThrow(OpError);
    expect(call).toThrow(message);
  });

  it('refuses a 2,001st wisp', () => {
    const full = { ...style, wisps: new Array<Wisp>(LIMITS.wisps).fill(style.wisps[0]!) };
    expect(() => createWisp(full, { head, triangles: free() })).toThrow(/at most 2000 wisps/);
  });

  it('refuses a wisp that would take the style over the strand budget', () => {
    const dense: HairStyle = { ...style, hair: { ...style.hair, densityScale: 4 }, density: { default: 1000, overrides: [] } };
    const used = new Set(style.wisps.flatMap((w) => w.triangles));
    const many = Array.from(head.scalpTriangles).filter((t) => !used.has(t)).slice(0, 4000);
    const call = (): HairStyle => createWisp(dense, { head, triangles: many });
    expect(call).toThrow(OpError);
    expect(call).toThrow(/would grow about \d+ strands, more than the 300000 allowed/);
    expect(createWisp(dense, { head, triangles: many.slice(0, 100) }).wisps).toHaveLength(4);
  });
});
