import { describe, expect, it } from 'vitest';
import { CURRENT_SCHEMA_VERSION } from '../../src/model/HairStyle';
import { migrateToCurrent, MIGRATIONS, type Migration } from '../../src/model/migrations';
import { freezeAll } from './styleFixtures';

/** A pretend history: version 0 spelled the hair colour "color" and had no density map. */
const fakeHistory: Migration[] = [
  {
    from: 0,
    name: 'RenameColorToColour',
    up: (doc) => {
      const { hair, ...rest } = doc as { hair: { color: string } & Record<string, unknown> };
      const { color, ...others } = hair;
      return { ...rest, hair: { ...others, colour: color } };
    },
  },
];

describe('migrateToCurrent', () => {
  it('leaves a current document alone, returning the same object', () => {
    const doc = { schemaVersion: CURRENT_SCHEMA_VERSION, name: 'x' };
    const result = migrateToCurrent(doc);
    expect(result).toEqual({ ok: true, doc });
    if (result.ok) expect(result.doc).toBe(doc);
  });

  it('applies a migration from an older version and stamps the new version', () => {
    const v0 = freezeAll({ schemaVersion: 0, name: 'Old', hair: { color: '#112233', seed: 4 } });
    const result = migrateToCurrent(v0, fakeHistory, 1);
    expect(result).toEqual({ ok: true, doc: { schemaVersion: 1, name: 'Old', hair: { colour: '#112233', seed: 4 } } });
    // The frozen input was not written to.
    expect(v0.hair.color).toBe('#112233');
  });

  it('AddModifierStacks (1 → 2) gives every wisp an empty stack and the style an empty default stack, and writes to nothing it was given', () => {
    const v1 = freezeAll({ schemaVersion: 1, name: 'Old', wisps: [{ id: 'w1', params: {} }, { id: 'w2' }] });
    const result = migrateToCurrent(v1);
    expect(result).toEqual({
      ok: true,
      doc: { schemaVersion: 2, name: 'Old', wisps: [{ id: 'w1', params: {}, modifiers: [] }, { id: 'w2', modifiers: [] }], defaultModifiers: [] },
    });
    expect(MIGRATIONS.map((m) => [m.from, m.name])).toEqual([[1, 'AddModifierStacks']]);
  });

  it('applies each migration from the document\'s version upward, in order', () => {
    const seen: string[] = [];
    const step = (name: string, key: string): Migration['up'] => (d) => (seen.push(`${name}@${String(d['schemaVersion'])}`), { ...d, [key]: name });
    // Listed out of order on purpose: the mechanism picks by `from`, not by position.
    const history: Migration[] = [
      { from: 2, name: 'AddC', up: step('AddC', 'c') },
      { from: 0, name: 'AddA', up: step('AddA', 'a') },
      { from: 1, name: 'AddB', up: step('AddB', 'b') },
    ];
    expect(migrateToCurrent({ schemaVersion: 0 }, history, 3)).toEqual({ ok: true, doc: { schemaVersion: 3, a: 'AddA', b: 'AddB', c: 'AddC' } });
    expect(seen).toEqual(['AddA@0', 'AddB@1', 'AddC@2']);
    seen.length = 0;
    expect(migrateToCurrent({ schemaVersion: 1 }, history, 3)).toEqual({ ok: true, doc: { schemaVersion: 3, b: 'AddB', c: 'AddC' } });
    expect(seen).toEqual(['AddB@1', 'AddC@2']);
  });

  it('rejects a style from a newer studio', () => {
    const result = migrateToCurrent({ schemaVersion: CURRENT_SCHEMA_VERSION + 1 });
    expect(result.ok).toBe(false);
    if (result.ok) return;
    expect(result.error.path).toBe('schemaVersion');
    expect(result.error.message).toMatch(/made by a newer version of the studio/);
    expect(result.error.message).toContain(`schemaVersion is ${CURRENT_SCHEMA_VERSION + 1}`);
  });

  it.each([
    ['missing', {}, /schemaVersion is missing/],
    ['a string', { schemaVersion: '1' }, /schemaVersion must be a whole number .*\(got string\)/],
    ['a fraction', { schemaVersion: 0.5 }, /\(got 0\.5\)/],
    ['negative', { schemaVersion: -1 }, /\(got -1\)/],
    ['NaN', { schemaVersion: NaN }, /\(got NaN\)/],
  ])('rejects a schemaVersion that is %s', (_, doc, message) => {
    const result = migrateToCurrent(doc);
    expect(result.ok).toBe(false);
    if (!result.ok) expect(result.error).toEqual({ path: 'schemaVersion', message: expect.stringMatching(message) });
  });

  it('rejects an inherited schemaVersion and non-objects', () => {
    expect(migrateToCurrent(Object.create({ schemaVersion: 1 })).ok).toBe(false);
    for (const raw of [null, 1, 'x', [1]]) expect(migrateToCurrent(raw)).toEqual({ ok: false, error: { path: '', message: 'the style must be an object' } });
  });

  it('reports a gap in the history', () => {
    const result = migrateToCurrent({ schemaVersion: 0 }, []);
    expect(result).toEqual({ ok: false, error: { path: 'schemaVersion', message: 'schemaVersion is 0, and there is no migration from version 0' } });
  });

  it('reports a migration that throws or returns something other than an object', () => {
    const throwing: Migration[] = [{ from: 0, name: 'Broken', up: () => { throw new Error('no hair'); } }];
    expect(migrateToCurrent({ schemaVersion: 0 }, throwing)).toEqual({
      ok: false,
      error: { path: '', message: 'migration Broken (version 0 → 1) failed: no hair' },
    });
    const returningArray: Migration[] = [{ from: 0, name: 'Odd', up: () => [] as unknown as Record<string, unknown> }];
    expect(migrateToCurrent({ schemaVersion: 0 }, returningArray)).toMatchObject({ ok: false, error: { message: expect.stringContaining('did not return an object') } });
  });

  it('has a well-formed real history: one migration per version below the current one, uniquely named', () => {
    expect(MIGRATIONS.map((m) => m.from)).toEqual(Array.from({ length: MIGRATIONS.length }, (_, i) => CURRENT_SCHEMA_VERSION - MIGRATIONS.length + i));
    expect(new Set(MIGRATIONS.map((m) => m.name)).size).toBe(MIGRATIONS.length);
  });
});
