import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../../src/geometry/head/mannequin';
import type { HairParams, HairStyle, WispParams } from '../../../src/model/HairStyle';
import { OpError, setHairParams, setWispParams } from '../../../src/model/ops';
import { freezeAll, id, isFrozenAll, styleWithWisps } from '../styleFixtures';

let head: HeadMesh;
let style: HairStyle;
let snapshot: string;
beforeAll(() => {
  head = buildMannequinHead();
  style = freezeAll(styleWithWisps(head, 3));
  snapshot = JSON.stringify(style);
});

describe('setWispParams', () => {
  it('sets the given parameters and keeps the rest', () => {
    const next = setWispParams(style, { wispId: id('w3'), params: { maxOffset: 0.01, distribution: 'choe-ko' } });
    expect(next.wisps[2]!.params).toEqual({ ...style.wisps[2]!.params, maxOffset: 0.01, distribution: 'choe-ko' });
    expect(next.wisps[2]!.keyStrand).toBe(style.wisps[2]!.keyStrand);
    expect(next.wisps[0]).toBe(style.wisps[0]);
    expect(next.wisps[1]).toBe(style.wisps[1]);
    expect(JSON.stringify(style)).toBe(snapshot);
    expect(isFrozenAll(next)).toBe(true);
  });

  it('returns the same style when nothing changes', () => {
    expect(setWispParams(style, { wispId: id('w3'), params: {} })).toBe(style);
    expect(setWispParams(style, { wispId: id('w3'), params: { ...style.wisps[2]!.params } })).toBe(style);
  });

  it('never copies an unknown key into the document', () => {
    const params = { offsetGrowth: 2, colour: '#ffffff' } as Partial<WispParams>;
    expect(Object.keys(setWispParams(style, { wispId: id('w1'), params }).wisps[0]!.params).sort()).toEqual(['distribution', 'lengthVariation', 'maxOffset', 'offsetGrowth']);
  });

  it.each<[Partial<WispParams>, RegExp]>([
    [{ maxOffset: -0.001 }, /maxOffset must be from 0 to 0\.05 \(got -0\.001\)$/],
    [{ maxOffset: NaN }, /maxOffset must be a finite number \(got NaN\)$/],
    [{ offsetGrowth: 25 }, /offsetGrowth must be from 0 to 20 \(got 25\)$/],
    [{ lengthVariation: 1 }, /lengthVariation must be from 0 to 0\.95 \(got 1\)$/],
    [{ distribution: 'gauss' as WispParams['distribution'] }, /distribution must be "linear-offset" or "choe-ko" \(got gauss\)$/],
  ])('refuses %o with an OpError', (params, message) => {
    const call = (): HairStyle => setWispParams(style, { wispId: id('w1'), params });
    expect(call).toThrow(OpError);
    expect(call).toThrow(message);
  });
});

describe('setHairParams', () => {
  it('sets the given parameters and shares every wisp', () => {
    const next = setHairParams(style, { params: { colour: '#102030', pointsPerStrand: 32 } });
    expect(next.hair).toEqual({ ...style.hair, colour: '#102030', pointsPerStrand: 32 });
    expect(next.wisps).toBe(style.wisps);
    expect(next.density).toBe(style.density);
    expect(JSON.stringify(style)).toBe(snapshot);
    expect(isFrozenAll(next)).toBe(true);
  });

  it('returns the same style when nothing changes', () => {
    expect(setHairParams(style, { params: { seed: style.hair.seed } })).toBe(style);
  });

  it.each<[Partial<HairParams>, RegExp]>([
    [{ colour: 'brown' }, /colour must be "#rrggbb" \(got brown\)$/],
    [{ strandWidth: 0 }, /strandWidth must be from 0\.000001 to 0\.001 \(got 0\)$/],
    [{ pointsPerStrand: 65 }, /pointsPerStrand must be a whole number from 2 to 64 \(got 65\)$/],
    [{ pointsPerStrand: 10.5 }, /\(got 10\.5\)$/],
    [{ seed: -1 }, /seed must be a whole number from 0 to 4294967295 \(got -1\)$/],
    [{ densityScale: Infinity }, /densityScale must be a finite number \(got Infinity\)$/],
    [{ densityScale: 5 }, /densityScale must be from 0 to 4 \(got 5\)$/],
  ])('refuses %o with an OpError', (params, message) => {
    const call = (): HairStyle => setHairParams(style, { params });
    expect(call).toThrow(OpError);
    expect(call).toThrow(message);
  });
});
