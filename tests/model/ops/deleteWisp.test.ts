import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../../src/geometry/head/mannequin';
import type { HairStyle } from '../../../src/model/HairStyle';
import { createWisp, deleteWisp, OpError } from '../../../src/model/ops';
import { freezeAll, id, isFrozenAll, styleWithWisps } from '../styleFixtures';

let head: HeadMesh;
let style: HairStyle;
let snapshot: string;
beforeAll(() => {
  head = buildMannequinHead();
  style = freezeAll(styleWithWisps(head, 3));
  snapshot = JSON.stringify(style);
});

describe('deleteWisp', () => {
  it('removes the wisp and keeps the others, in order and by identity', () => {
    const next = deleteWisp(style, { wispId: id('w2') });
    expect(next.wisps.map((w) => w.id)).toEqual(['w1', 'w3']);
    expect(next.wisps[0]).toBe(style.wisps[0]);
    expect(next.wisps[1]).toBe(style.wisps[2]);
    expect(JSON.stringify(style)).toBe(snapshot);
    expect(isFrozenAll(next)).toBe(true);
  });

  it('frees the triangles for another wisp; new ids continue after the largest in use', () => {
    const next = deleteWisp(style, { wispId: id('w3') });
    const again = createWisp(next, { head, triangles: [...style.wisps[2]!.triangles] });
    expect(again.wisps[2]!.triangles).toEqual(style.wisps[2]!.triangles);
    expect(again.wisps[2]!.id).toBe('w3'); // w3 is gone, so w2 is the largest in use
    const middle = createWisp(deleteWisp(style, { wispId: id('w2') }), { head, triangles: [...style.wisps[1]!.triangles] });
    expect(middle.wisps.map((w) => w.id)).toEqual(['w1', 'w3', 'w4']);
  });

  it('refuses an unknown wisp', () => {
    expect(() => deleteWisp(style, { wispId: id('w9') })).toThrow(OpError);
    expect(() => deleteWisp(style, { wispId: id('w9') })).toThrow('deleteWisp: the style has no wisp "w9"');
  });
});
