import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import { CURRENT_SCHEMA_VERSION } from '../../src/model/HairStyle';
import { migrateToCurrent } from '../../src/model/migrations';
import { validateStyle } from '../../src/model/validateStyle';

/**
 * One fixture per schema version ever released (style-v<N>.json), each made
 * on mannequin-1 by that version of the studio and never edited: they prove
 * that old files still open after every migration and every schema change.
 */
const folder = join(__dirname, 'fixtures');
const fixtures = readdirSync(folder).filter((f) => /^style-v\d+\.json$/.test(f));

let head: HeadMesh;
beforeAll(() => {
  head = buildMannequinHead();
});

function load(file: string) {
  const migrated = migrateToCurrent(JSON.parse(readFileSync(join(folder, file), 'utf8')));
  if (!migrated.ok) throw new Error(migrated.error.message);
  const result = validateStyle(migrated.doc, head);
  if (!result.ok) throw new Error(result.error.message);
  return result.style;
}

describe('style fixtures from every released version', () => {
  it('include one for every version up to the current one', () => {
    const versions = fixtures.map((f) => Number(/\d+/.exec(f)![0])).sort((a, b) => a - b);
    expect(versions).toEqual(Array.from({ length: CURRENT_SCHEMA_VERSION }, (_, i) => i + 1));
  });

  it.each(fixtures)('%s migrates and validates on mannequin-1', (file) => {
    expect(load(file).schemaVersion).toBe(CURRENT_SCHEMA_VERSION);
  });

  it('style-v2.json reads back its modifier stacks and the default stack', () => {
    const style = load('style-v2.json');
    expect(style.wisps.map((w) => w.modifiers.map((m) => m.type))).toEqual([
      ['clump', 'curl', 'frizz', 'taper'],
      ['wave', 'cut'],
    ]);
    expect(style.wisps[1]!.modifiers[1]).toEqual({ type: 'cut', mode: 'plane', length: 0.08, plane: { origin: [0, 0.05, 0.1], normal: [0, -1, 0] } });
    expect(style.defaultModifiers).toEqual([{ type: 'clump', amount: 0.5, variation: 0.1, profile: [[0, 0], [1, 1]] }]);
  });

  it('style-v1.json reads back what was saved', () => {
    const style = load('style-v1.json');
    expect(style.name).toBe('Fixture v1: two wisps');
    expect(style.hair).toEqual({ colour: '#2a1a10', strandWidth: 8e-5, pointsPerStrand: 24, seed: 7, densityScale: 0.8 });
    expect(style.density.overrides).toEqual([
      [17832, 90],
      [17833, 90],
    ]);
    expect(style.wisps.map((w) => [w.id, w.triangles.length, w.keyStrand.length, w.params.distribution])).toEqual([
      ['w1', 4, 5, 'choe-ko'],
      ['fringe', 3, 5, 'linear-offset'],
    ]);
  });
});
