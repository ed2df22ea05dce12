import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import { crc32 } from '../../src/io/crc32';
import { HairGenerator } from '../../src/model/HairGenerator';
import { migrateToCurrent } from '../../src/model/migrations';
import { validateStyle } from '../../src/model/validateStyle';

/**
 * Version-1 styles grow, after the migration to version 2 (empty modifier
 * stacks), exactly the strands the version-1 studio grew: the digests were
 * taken with the generator as released with schema version 1, over every
 * wisp's strands whatever their order within the wisp (the generator now
 * lists a wisp's preview strands first): CRC-32 of each strand's bytes,
 * those sorted, their CRC per wisp, then the CRC of the wisps' CRCs.
 */
const RELEASED = [
  { file: 'style-v1.json', strands: 22, digest: 0x6df4a416 },
  { file: 'fuzzy-v1.json', strands: 107213, digest: 0x4533ab67 },
];

let head: HeadMesh;
beforeAll(() => {
  head = buildMannequinHead();
});

describe('a migrated version-1 style', () => {
  it.each(RELEASED)('$file grows the strands it grew before, to the bit', ({ file, strands, digest }) => {
    const migrated = migrateToCurrent(JSON.parse(readFileSync(join(__dirname, 'fixtures', file), 'utf8')));
    if (!migrated.ok) throw new Error(migrated.error.message);
    const checked = validateStyle(migrated.doc, head);
    if (!checked.ok) throw new Error(checked.error.message);
    const style = checked.style;
    expect(style.wisps.every((w) => w.modifiers.length === 0)).toBe(true);
    const generator = new HairGenerator(head);
    generator.setRootSettings({ density: style.density, densityScale: style.hair.densityScale, seed: style.hair.seed });
    const crcs = new Uint32Array(style.wisps.length);
    let count = 0;
    style.wisps.forEach((wisp, i) => {
      const out = generator.generateWisp(wisp, style.hair);
      count += out.strandCount;
      const floats = out.pointsPerStrand * 3;
      const strandCrcs = new Uint32Array(out.strandCount);
      for (let s = 0; s < out.strandCount; s++) strandCrcs[s] = crc32(new Uint8Array(out.positions.buffer, s * floats * 4, floats * 4));
      crcs[i] = crc32(new Uint8Array(strandCrcs.sort().buffer));
    });
    expect(count).toBe(strands);
    expect(crc32(new Uint8Array(crcs.buffer))).toBe(digest);
  });
});
