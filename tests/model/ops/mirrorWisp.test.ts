import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../../src/geometry/head/mannequin';
import { checkStyleOnHead } from '../../../src/model/checkStyleOnHead';
import type { HairStyle, Vec3 } from '../../../src/model/HairStyle';
import { createWisp, mirrorWisp, OpError } from '../../../src/model/ops';
import { validateStyle } from '../../../src/model/validateStyle';
import { freezeAll, id, isFrozenAll, scalpRun, styleWithWisps } from '../styleFixtures';

let head: HeadMesh;
let style: HairStyle;
let snapshot: string;
beforeAll(() => {
  head = buildMannequinHead();
  // Four wisps: w2 lies wholly on the right side (x < 0), well away from the symmetry plane.
  style = freezeAll(styleWithWisps(head, 4));
  snapshot = JSON.stringify(style);
});

const w2 = id('w2');
const mirrored = (triangles: readonly number[]): number[] => triangles.map((t) => head.mirror[t]!);

describe('mirrorWisp', () => {
  it('appends the mirror image: mirror triangles in order, the key strand reflected exactly, the same params', () => {
    const source = style.wisps[1]!;
    const next = mirrorWisp(style, { head, wispId: w2 });
    expect(next.wisps).toHaveLength(5);
    const image = next.wisps[4]!;
    expect(image.id).toBe('w5');
    expect(image.triangles).toEqual(mirrored(source.triangles));
    expect(image.keyStrand).toEqual(source.keyStrand.map(([x, y, z]): Vec3 => [-x, y, z]));
    expect(image.params).toBe(source.params);
    for (let i = 0; i < 4; i++) expect(next.wisps[i]).toBe(style.wisps[i]);
    expect(JSON.stringify(style)).toBe(snapshot);
    expect(isFrozenAll(next)).toBe(true);
    expect(checkStyleOnHead(next, head)).toBeNull();
    expect(validateStyle(JSON.parse(JSON.stringify(next)), head)).toEqual({ ok: true, style: next });
    expect(mirrorWisp(style, { head, wispId: w2, id: id('image') }).wisps[4]!.id).toBe('image');
  });

  it('is its own inverse: the mirror of the mirror is the source, exactly', () => {
    const source = style.wisps[1]!;
    const image = mirrorWisp(style, { head, wispId: w2 }).wisps[4]!;
    const without = freezeAll({ ...style, wisps: style.wisps.map((w) => (w === source ? image : w)) });
    const again = mirrorWisp(without, { head, wispId: image.id }).wisps[4]!;
    expect(again.triangles).toEqual(source.triangles);
    expect(again.keyStrand).toEqual(source.keyStrand);
  });

  it('refuses a wisp that straddles the symmetry plane', () => {
    const t = scalpRun(head, 12_000, 1)[0]!;
    const straddling = createWisp(style, { head, triangles: [t, head.mirror[t]!] });
    const call = (): HairStyle => mirrorWisp(straddling, { head, wispId: id('w5') });
    expect(call).toThrow(OpError);
    expect(call).toThrow(`mirrorWisp: wisp "w5" straddles the symmetry plane (x = 0): its triangle ${t} mirrors onto its own triangle ${head.mirror[t]}`);
    // What the person is told: in their words, with no op name, id or triangle number.
    expect(refusal(call)).toBe('It lies across the middle of the head, so it is its own mirror image.');
  });

  it('refuses a mirror image that would overlap another wisp, naming it', () => {
    const m = head.mirror[style.wisps[1]!.triangles[3]!]!;
    const crowded = createWisp(style, { head, triangles: [m], id: id('other') });
    expect(() => mirrorWisp(crowded, { head, wispId: w2 })).toThrow(`mirrorWisp: the mirror image of wisp "w2" would overlap wisp "other" (triangle ${m})`);
    expect(refusal(() => mirrorWisp(crowded, { head, wispId: w2 }))).toBe('Its mirror image would cover scalp another wisp grows on.');
  });

  it('refuses a triangle with no mirror on the head', () => {
    const t = style.wisps[1]!.triangles[2]!;
    const mirror = Int32Array.from(head.mirror);
    mirror[t] = -1;
    const lopsided: HeadMesh = { ...head, mirror };
    expect(() => mirrorWisp(style, { head: lopsided, wispId: w2 })).toThrow(`mirrorWisp: triangle ${t} of wisp "w2" has no mirror image on this head`);
    expect(refusal(() => mirrorWisp(style, { head: lopsided, wispId: w2 }))).toBe('Part of its scalp has no mirror image on this head.');
  });

  it.each<[string, () => Parameters<typeof mirrorWisp>[1], RegExp]>([
    ['an unknown wisp', () => ({ head, wispId: id('w9') }), /^mirrorWisp: the style has no wisp "w9"$/],
    ['an id in use', () => ({ head, wispId: w2, id: id('w1') }), /already has a wisp "w1"$/],
    ['another head', () => ({ head: { ...head, version: 2 }, wispId: w2 }), /not on "mannequin" version 2$/],
  ])('refuses %s with an OpError', (_, args, message) => {
    const call = (): HairStyle => mirrorWisp(style, args());
    expect(call).toThrow(OpError);
    expect(call).toThrow(message);
  });
});

/** What an op's refusal tells the person (OpError.says). */
function refusal(call: () => unknown): string {
  try {
    call();
  } catch (error) {
    if (error instanceof OpError) return error.says;
    throw error;
  }
  throw new Error('the op did not refuse');
}
