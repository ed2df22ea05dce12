import { beforeAll, describe, expect, it } from 'vitest';
import { buildMannequinHead } from '../../../src/geometry/head/mannequin';
import type { HairStyle, WispId } from '../../../src/model/HairStyle';
import { defaultModifier, MAX_MODIFIERS, type ClumpModifier, type CurlModifier, type Modifier, type WaveModifier } from '../../../src/model/modifiers';
import { addModifier, editModifier, moveModifier, OpError, removeModifier, setDefaultModifiers } from '../../../src/model/ops';
import { freezeAll, id, isFrozenAll, styleWithWisps } from '../styleFixtures';

const curl = defaultModifier('curl') as CurlModifier;
const wave = defaultModifier('wave') as WaveModifier;
const clump = defaultModifier('clump') as ClumpModifier;

let style: HairStyle;
let snapshot: string;
/** w1: [curl], w2: [curl, wave], w3: [wave, curl], w4: [curl] (never selected). */
beforeAll(() => {
  const base = styleWithWisps(buildMannequinHead(), 4);
  const stacks: Modifier[][] = [[curl], [curl, wave], [wave, curl], [curl]];
  style = freezeAll({ ...base, wisps: base.wisps.map((w, i) => ({ ...w, modifiers: stacks[i]! })) });
  snapshot = JSON.stringify(style);
});

const selected: WispId[] = [id('w1'), id('w2'), id('w3')];
const types = (s: HairStyle, w: number): string[] => s.wisps[w]!.modifiers.map((m) => m.type);

/** The op's input untouched, the result frozen, and the wisps not selected shared by identity. */
function expectClean(next: HairStyle, untouched: readonly number[]): void {
  expect(JSON.stringify(style)).toBe(snapshot);
  expect(isFrozenAll(next)).toBe(true);
  for (const w of untouched) expect(next.wisps[w]).toBe(style.wisps[w]);
}

describe('addModifier', () => {
  it('appends the modifier to every selected wisp, whatever its stack, and to no other', () => {
    const next = addModifier(style, { wispIds: selected, modifier: clump });
    expect(types(next, 0)).toEqual(['curl', 'clump']);
    expect(types(next, 1)).toEqual(['curl', 'wave', 'clump']);
    expect(types(next, 2)).toEqual(['wave', 'curl', 'clump']);
    expect(next.wisps[0]!.modifiers[1]).toEqual(clump);
    // The modifiers already there keep their identity: only the stack is new.
    expect(next.wisps[1]!.modifiers[0]).toBe(style.wisps[1]!.modifiers[0]);
    expect(next.wisps[0]!.keyStrand).toBe(style.wisps[0]!.keyStrand);
    expectClean(next, [3]);
  });

  it('leaves a full stack as it is and returns the same style when every stack is full', () => {
    const full = freezeAll({ ...style, wisps: style.wisps.map((w, i) => (i === 0 ? { ...w, modifiers: Array.from({ length: MAX_MODIFIERS }, () => curl) } : w)) });
    expect(addModifier(full, { wispIds: [id('w1')], modifier: clump })).toBe(full);
    const next = addModifier(full, { wispIds: [id('w1'), id('w2')], modifier: clump });
    expect(next.wisps[0]).toBe(full.wisps[0]);
    expect(types(next, 1)).toEqual(['curl', 'wave', 'clump']);
  });

  it('refuses an out-of-range modifier, naming the field', () => {
    const call = (): HairStyle => addModifier(style, { wispIds: selected, modifier: { ...curl, radius: 0.5 } });
    expect(call).toThrow(OpError);
    expect(call).toThrow(/^addModifier: the modifier radius must be from 0 to 0\.03 m \(got 0\.5\)$/);
  });

  it('refuses a wisp that does not exist', () => {
    expect(() => addModifier(style, { wispIds: [id('w1'), id('nope')], modifier: clump })).toThrow(OpError);
  });
});

describe('removeModifier', () => {
  it('removes the modifier of that type at that place, and skips wisps whose stack holds another there', () => {
    const next = removeModifier(style, { wispIds: selected, index: 0, type: 'curl' });
    expect(types(next, 0)).toEqual([]);
    expect(types(next, 1)).toEqual(['wave']);
    expect(next.wisps[1]!.modifiers[0]).toBe(style.wisps[1]!.modifiers[1]);
    expectClean(next, [2, 3]);
  });

  it('returns the same style when no selected wisp has that modifier there', () => {
    expect(removeModifier(style, { wispIds: selected, index: 5, type: 'curl' })).toBe(style);
    expect(removeModifier(style, { wispIds: [id('w1')], index: 0, type: 'wave' })).toBe(style);
    expect(removeModifier(style, { wispIds: [], index: 0, type: 'curl' })).toBe(style);
  });
});

describe('moveModifier', () => {
  it('moves the modifier in every selected wisp that has it there and room to move', () => {
    const next = moveModifier(style, { wispIds: selected, from: 0, to: 1, type: 'curl' });
    expect(types(next, 1)).toEqual(['wave', 'curl']);
    expect(next.wisps[1]!.modifiers[1]).toBe(style.wisps[1]!.modifiers[0]);
    // w1 has one modifier (nowhere to go), w3 has a wave first: both as they were.
    expectClean(next, [0, 2, 3]);
  });

  it('moves down and up again back to an equal stack', () => {
    const down = moveModifier(style, { wispIds: selected, from: 0, to: 1, type: 'wave' });
    expect(types(down, 2)).toEqual(['curl', 'wave']);
    const up = moveModifier(down, { wispIds: selected, from: 1, to: 0, type: 'wave' });
    expect(up.wisps[2]!.modifiers).toEqual(style.wisps[2]!.modifiers);
  });

  it('returns the same style for a move to the same place, off the ends, or of another type', () => {
    expect(moveModifier(style, { wispIds: selected, from: 1, to: 1, type: 'wave' })).toBe(style);
    expect(moveModifier(style, { wispIds: selected, from: 0, to: -1, type: 'curl' })).toBe(style);
    expect(moveModifier(style, { wispIds: selected, from: 1, to: 2, type: 'wave' })).toBe(style);
    expect(moveModifier(style, { wispIds: [id('w1')], from: 0, to: 1, type: 'wave' })).toBe(style);
  });
});

describe('editModifier', () => {
  it('sets the field in every selected wisp having that modifier there; other fields keep each wisp\'s own values', () => {
    const own = freezeAll({ ...style, wisps: style.wisps.map((w, i) => (i === 1 ? { ...w, modifiers: [{ ...curl, turnsPer10cm: 7 }, wave] } : w)) });
    const next = editModifier(own, { wispIds: selected, index: 0, type: 'curl', changes: { radius: 0.012 } });
    expect(next.wisps[0]!.modifiers[0]).toEqual({ ...curl, radius: 0.012 });
    expect(next.wisps[1]!.modifiers[0]).toEqual({ ...curl, turnsPer10cm: 7, radius: 0.012 });
    expect(next.wisps[1]!.modifiers[1]).toBe(own.wisps[1]!.modifiers[1]);
    // w3's curl is second: the edit names the first place, so w3 is left alone.
    expect(next.wisps[2]).toBe(own.wisps[2]);
    expect(next.wisps[3]).toBe(own.wisps[3]);
    expect(isFrozenAll(next)).toBe(true);
  });

  it('edits a profile, keeping its knots', () => {
    const profile = [
      [0, 0.5],
      [1, 0.2],
    ] as const;
    const next = editModifier(style, { wispIds: [id('w1')], index: 0, type: 'curl', changes: { profile } });
    expect(next.wisps[0]!.modifiers[0]).toEqual({ ...curl, profile });
    expectClean(next, [1, 2, 3]);
  });

  it('returns the same style when nothing changes', () => {
    expect(editModifier(style, { wispIds: selected, index: 0, type: 'curl', changes: { radius: curl.radius } })).toBe(style);
    expect(editModifier(style, { wispIds: selected, index: 0, type: 'curl', changes: {} })).toBe(style);
    expect(editModifier(style, { wispIds: [id('w3')], index: 0, type: 'curl', changes: { radius: 0.01 } })).toBe(style);
  });

  it.each<[string, Record<string, unknown>, RegExp]>([
    ['curl', { radius: 0.031 }, /radius must be from 0 to 0\.03 m \(got 0\.031\)$/],
    ['curl', { turnsPer10cm: -1 }, /turnsPer10cm must be from 0 to 20 \(got -1\)$/],
    ['curl', { fadeIn: NaN }, /fadeIn must be a finite number/],
    ['wave', { direction: 200 }, /direction must be from -180 to 180 degrees \(got 200\)$/],
    ['curl', { profile: [[0, 1.5], [1, 1]] }, /profile\[0\]\[1\] must be from 0 to 1 \(got 1\.5\)$/],
    ['curl', { colour: 'red' }, /colour is not a known field$/],
  ])('refuses a %s with %o, naming the field, and changes nothing', (type, changes, message) => {
    const index = type === 'wave' ? 1 : 0;
    const call = (): HairStyle => editModifier(style, { wispIds: selected, index, type: type as Modifier['type'], changes });
    expect(call).toThrow(OpError);
    expect(call).toThrow(message);
    expect(JSON.stringify(style)).toBe(snapshot);
  });

  it('refuses to change a modifier\'s type', () => {
    expect(() => editModifier(style, { wispIds: selected, index: 0, type: 'curl', changes: { type: 'wave' } })).toThrow(/cannot change its type/);
  });
});

describe('setDefaultModifiers', () => {
  it('sets the stack new wisps start with and shares every wisp', () => {
    const next = setDefaultModifiers(style, { modifiers: style.wisps[1]!.modifiers });
    expect(next.defaultModifiers).toEqual([curl, wave]);
    expect(next.wisps).toBe(style.wisps);
    expectClean(next, [0, 1, 2, 3]);
  });

  it('returns the same style when the stack is the same', () => {
    expect(setDefaultModifiers(style, { modifiers: [] })).toBe(style);
    const set = setDefaultModifiers(style, { modifiers: [curl] });
    expect(setDefaultModifiers(set, { modifiers: [{ ...curl }] })).toBe(set);
  });

  it('refuses a stack that is too long or holds a bad modifier', () => {
    expect(() => setDefaultModifiers(style, { modifiers: Array.from({ length: MAX_MODIFIERS + 1 }, () => curl) })).toThrow(/at most 8/);
    expect(() => setDefaultModifiers(style, { modifiers: [{ ...wave, wavelength: 0 }] })).toThrow(/wavelength must be from 0\.005 to 0\.5 m \(got 0\)$/);
  });
});
