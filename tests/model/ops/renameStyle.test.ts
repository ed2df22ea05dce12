import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../../src/geometry/head/mannequin';
import { LIMITS } from '../../../src/model/limits';
import { OpError, renameStyle } from '../../../src/model/ops';
import { isFrozenAll, styleWithWisps } from '../styleFixtures';

let head: HeadMesh;
beforeAll(() => {
  head = buildMannequinHead();
});

describe('renameStyle', () => {
  it('gives the style a new name, trimmed, sharing everything else', () => {
    const style = styleWithWisps(head, 2);
    const next = renameStyle(style, { name: '  Bob <b>fringe</b>  ' });
    expect(next.name).toBe('Bob <b>fringe</b>');
    expect(next.wisps).toBe(style.wisps);
    expect(next.hair).toBe(style.hair);
    expect(isFrozenAll(next)).toBe(true);
  });

  it('the same name gives back the same document (no undo step)', () => {
    const style = styleWithWisps(head, 1);
    expect(renameStyle(style, { name: style.name })).toBe(style);
  });

  it(`refuses a name longer than ${LIMITS.nameLength} characters`, () => {
    const style = styleWithWisps(head, 1);
    expect(() => renameStyle(style, { name: 'x'.repeat(LIMITS.nameLength + 1) })).toThrow(OpError);
    expect(() => renameStyle(style, { name: 3 as unknown as string })).toThrow(/must be text/);
  });
});
