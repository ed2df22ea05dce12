import { describe, expect, it } from 'vitest';
import type { Wisp } from '../../src/model/HairStyle';
import { isWispId, nextWispId } from '../../src/model/ids';
import { id } from './styleFixtures';

const withIds = (...ids: string[]): { wisps: Wisp[] } => ({ wisps: ids.map((s) => ({ id: id(s) }) as Wisp) });

describe('nextWispId', () => {
  it('starts at w1', () => {
    expect(nextWispId(withIds())).toBe('w1');
  });

  it('is one more than the largest number in use, not the count, so deleted ids are not reused', () => {
    expect(nextWispId(withIds('w1', 'w2'))).toBe('w3');
    expect(nextWispId(withIds('w7', 'w2'))).toBe('w8');
    expect(nextWispId(withIds('w007'))).toBe('w8');
  });

  it('ignores ids that are not w<number>', () => {
    expect(nextWispId(withIds('fringe', 'w3a', 'W9', 'w2'))).toBe('w3');
  });

  it('stays exact beyond double precision', () => {
    expect(nextWispId(withIds('w9007199254740993'))).toBe('w9007199254740994');
  });

  it('falls back to the smallest free number when the next would be too long', () => {
    expect(nextWispId(withIds('w' + '9'.repeat(63), 'w1', 'w2'))).toBe('w3');
  });

  it('makes well-formed ids', () => {
    expect(isWispId(nextWispId(withIds('w41')))).toBe(true);
    expect(isWispId('w 1')).toBe(false);
    expect(isWispId('')).toBe(false);
    expect(isWispId('a'.repeat(65))).toBe(false);
    expect(isWispId(3)).toBe(false);
  });
});
