import { describe, expect, it } from 'vitest';
import { groomBounds, groomRoots } from '../../../src/io/groom/groomBounds';
import { readData } from '../../../src/io/groom/readCountedStrands';
import { readGroom } from '../../../src/io/groom/readGroomFile';
import { readHair } from '../../../src/io/groom/readHair';
import { readTfx } from '../../../src/io/groom/readTfx';
import { writeHair } from '../../../src/io/groom/writeHair';
import { bits, expectWholeGroom, hasSharedHair, SHARED_HAIR, sharedHair } from './groomFixtures';

/**
 * Files other people made (../shared/data/hair, see its README): the readers
 * against data nobody on this team wrote. Skipped where the folder is absent.
 */
if (!hasSharedHair) console.log(`Real strand files: ${SHARED_HAIR} is absent, so these tests are skipped.`);

const round2 = (v: readonly number[]) => v.map((x) => Math.round(x * 100) / 100);

describe.skipIf(!hasSharedHair)('the real strand files', () => {
  it('Bangs_100.hair: 100 strands, 1,165 points, the README\'s box and header defaults', () => {
    const bytes = sharedHair('Bangs_100.hair');
    expect(bytes.length).toBe(14_308);
    const g = readHair(bytes);
    expectWholeGroom(g);
    expect(g.strandCount).toBe(100);
    expect(g.points.length / 3).toBe(1_165);
    const lengths = Array.from({ length: 100 }, (_, s) => g.firstPoint[s + 1]! - g.firstPoint[s]! - 1);
    expect([Math.min(...lengths), Math.max(...lengths)]).toEqual([4, 20]);
    const box = groomBounds(g)!;
    expect(round2(box.min)).toEqual([11.86, 17.1, 31.75]);
    expect(round2(box.max)).toEqual([247.86, 236.95, 204.86]);
    expect(g.thickness).toBeUndefined();
    expect(g.transparency).toBeUndefined();
    expect(g.colours).toBeUndefined();
    expect(g.defaults).toEqual({ segments: 0, thickness: 1, transparency: 0, colour: [1, 1, 1], text: '' });
  });

  it('Bangs_100.data holds the same strands, bit for bit', () => {
    const hair = readHair(sharedHair('Bangs_100.hair'));
    const data = readGroom(sharedHair('Bangs_100.data'), 'Bangs_100.data');
    expectWholeGroom(data);
    expect(data.format).toBe('data');
    expect(data.strandCount).toBe(100);
    expect(Array.from(data.firstPoint)).toEqual(Array.from(hair.firstPoint));
    expect(bits(data.points)).toEqual(bits(hair.points));
    expect(bits(groomRoots(data))).toEqual(bits(groomRoots(hair)));
  });

  for (const name of ['Bangs_100.bin', 'Bangs_100_ascii.ply', 'Bangs_100_binary.ply']) {
    it(`${name} holds the same strands and points as the .hair file`, () => {
      const hair = readHair(sharedHair('Bangs_100.hair'));
      const g = readGroom(sharedHair(name), name);
      expectWholeGroom(g);
      expect(g.format).toBe(name.endsWith('.bin') ? 'bin' : 'ply');
      expect(g.strandCount).toBe(100);
      expect(Array.from(g.firstPoint)).toEqual(Array.from(hair.firstPoint));
      if (name.endsWith('_ascii.ply')) {
        // Six significant digits in the text: the same points to float precision.
        for (let i = 0; i < hair.points.length; i++) expect(Math.abs(g.points[i]! - hair.points[i]!)).toBeLessThanOrEqual(1e-4);
      } else {
        expect(bits(g.points)).toEqual(bits(hair.points));
      }
    });
  }

  it('the strand PLYs carry each point\'s colour (each file its own: the two were written with different colours)', () => {
    for (const [name, first] of [['Bangs_100_ascii.ply', [40, 139, 94]], ['Bangs_100_binary.ply', [118, 95, 24]]] as const) {
      const g = readGroom(sharedHair(name), name);
      expect(g.colours!.length).toBe(g.points.length);
      expect(g.colours!.every((c) => c >= 0 && c <= 1)).toBe(true);
      // The first vertex's uchar red, green, blue, as the file has them.
      expect(Array.from(g.colours!.subarray(0, 3)).map((c) => Math.round(c * 255))).toEqual(first);
    }
  });

  it('re-exporting Bangs_100.hair gives the same file, byte for byte', () => {
    const bytes = sharedHair('Bangs_100.hair');
    const g = readHair(bytes);
    const out = writeHair(g, {
      text: g.defaults!.text,
      defaultThickness: g.defaults!.thickness,
      defaultTransparency: g.defaults!.transparency,
      defaultColour: g.defaults!.colour,
    });
    expect(out.length).toBe(14_308);
    expect(out.subarray(128)).toEqual(bytes.subarray(128));
    // The header is valid (it reads back as the same groom) and, with the reference defaults, identical too.
    expect(bits(readHair(out).points)).toEqual(bits(g.points));
    expect(out).toEqual(bytes);
    // The .data copy written as .hair is the same file as well.
    expect(writeHair(readData(sharedHair('Bangs_100.data')))).toEqual(bytes);
  });

  it('Ratboy_mohawk.tfx: 2,228 strands of 32 points, in metres', () => {
    const bytes = sharedHair('Ratboy_mohawk.tfx');
    const g = readGroom(bytes, 'Ratboy_mohawk.tfx');
    expectWholeGroom(g);
    expect(g.format).toBe('tfx');
    expect(g.strandCount).toBe(2_228);
    expect(g.points.length / 3).toBe(2_228 * 32);
    for (let s = 0; s <= g.strandCount; s++) if (g.firstPoint[s] !== s * 32) expect.fail(`strand ${s} starts at ${g.firstPoint[s]}`);
    // Only a strand UV array besides the positions: no thickness, no colours.
    expect(g.thickness).toBeUndefined();
    expect(g.colours).toBeUndefined();
    const box = groomBounds(g)!;
    expect(round2(box.min)).toEqual([-0.1, 0.21, -0.34]);
    expect(round2(box.max)).toEqual([0.12, 1.11, 0.27]);
    // The positions are the file's xyz, w dropped.
    const view = new DataView(bytes.buffer, bytes.byteOffset);
    const p = 2_000 * 32 + 7;
    expect(g.points[p * 3 + 1]).toBe(view.getFloat32(160 + p * 16 + 4, true));
    // And the groom survives a trip through .hair.
    const back = readHair(writeHair(g));
    expect(bits(back.points)).toEqual(bits(g.points));
    expect(Array.from(back.firstPoint)).toEqual(Array.from(g.firstPoint));
  });

  it('a cut real file is refused with a message, not misread', () => {
    expect(() => readHair(sharedHair('Bangs_100.hair').subarray(0, 14_000))).toThrow(
      'The file says 100 strands of 1,165 points with segments and points arrays, which needs 14,308 bytes, but it has 14,000: it is cut short.',
    );
    expect(() => readTfx(sharedHair('Ratboy_mohawk.tfx').subarray(0, 1_150_000))).toThrow(/strand UVs .* it is cut short/);
    expect(() => readData(sharedHair('Bangs_100.data').subarray(0, 14_000))).toThrow(/cut short/);
  });
});
