import { describe, expect, it } from 'vitest';
import { CURRENT_SCHEMA_VERSION, DEFAULT_DENSITY, DEFAULT_HAIR, DEFAULT_WISP_PARAMS, emptyStyle } from '../../src/model/HairStyle';
import { LIMITS } from '../../src/model/limits';
import { isFrozenAll } from './styleFixtures';

describe('the style document', () => {
  it('starts empty on a named head, with the defaults, frozen', () => {
    const style = emptyStyle({ id: 'mannequin', version: 1 }, 'New style');
    expect(style).toEqual({
      schemaVersion: 2,
      name: 'New style',
      head: { id: 'mannequin', version: 1 },
      hair: { colour: DEFAULT_HAIR.colour, strandWidth: 8e-5, pointsPerStrand: 24, seed: 1, densityScale: 1 },
      density: { default: 150, overrides: [] },
      wisps: [],
      defaultModifiers: [],
    });
    expect(CURRENT_SCHEMA_VERSION).toBe(2);
    expect(DEFAULT_HAIR.colour).toMatch(/^#[0-9a-f]{6}$/);
    expect(DEFAULT_DENSITY).toBe(150);
    expect(DEFAULT_WISP_PARAMS).toEqual({ maxOffset: 0.004, offsetGrowth: 1.5, lengthVariation: 0.15, distribution: 'linear-offset' });
    expect(isFrozenAll(style)).toBe(true);
  });

  it('cuts an over-long name to the limit', () => {
    expect(emptyStyle({ id: 'mannequin', version: 1 }, 'x'.repeat(500)).name).toHaveLength(LIMITS.nameLength);
  });

  it('keeps its defaults within its limits', () => {
    expect(DEFAULT_HAIR.strandWidth).toBeGreaterThanOrEqual(LIMITS.minStrandWidth);
    expect(DEFAULT_HAIR.strandWidth).toBeLessThanOrEqual(LIMITS.maxStrandWidth);
    expect(DEFAULT_HAIR.pointsPerStrand).toBeLessThanOrEqual(LIMITS.maxPointsPerStrand);
    expect(DEFAULT_WISP_PARAMS.maxOffset).toBeLessThanOrEqual(LIMITS.maxOffset);
    expect(DEFAULT_DENSITY).toBeLessThanOrEqual(LIMITS.maxDensity);
    expect(Object.isFrozen(LIMITS)).toBe(true);
  });
});
