import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { GROOM_LIMITS, GroomError } from '../../../src/io/groom/Groom';
import { readHair } from '../../../src/io/groom/readHair';
import { writeHair } from '../../../src/io/groom/writeHair';
import { runs } from '../../fuzzSettings';
import { thrownWithWork } from '../../workCount';
import { bits, expectWholeGroom, flatten, smallGroom, groomError } from './groomFixtures';

/** Two strands: a line of 3 points and a single point. */
const twoStrands = flatten([
  [0, 1, 2, 3, 4, 5, 6, 7, 8],
  [-1, -2, -3],
]);

describe('readHair and writeHair', () => {
  it('round-trips any small groom bit for bit, optional arrays included', () => {
    fc.assert(
      fc.property(smallGroom(), fc.string({ maxLength: 100 }), (groom, text) => {
        const file = writeHair(groom, { text });
        const back = readHair(file);
        expectWholeGroom(back);
        expect(back.format).toBe('hair');
        expect(back.strandCount).toBe(groom.strandCount);
        expect(Array.from(back.firstPoint)).toEqual(Array.from(groom.firstPoint));
        expect(bits(back.points)).toEqual(bits(groom.points));
        for (const k of ['thickness', 'transparency', 'colours'] as const) {
          const want = groom[k];
          if (want) expect(bits(back[k]!)).toEqual(bits(want));
          else expect(back[k]).toBeUndefined();
        }
        // The text comes back as written when it is short printable ASCII.
        if (/^[\x20-\x7e]{0,87}$/.test(text)) expect(back.defaults?.text).toBe(text);
        expect(back.defaults?.text.length).toBeLessThanOrEqual(87);
      }),
      { numRuns: runs(500) },
    );
  });

  it('writes exactly header + arrays, with the reference defaults', () => {
    const file = writeHair({ ...twoStrands, thickness: new Float32Array([1, 2, 3, 4]) });
    expect(file.length).toBe(128 + 2 * 2 + 4 * 12 + 4 * 4);
    const view = new DataView(file.buffer);
    expect(String.fromCharCode(...file.subarray(0, 4))).toBe('HAIR');
    expect([view.getUint32(4, true), view.getUint32(8, true), view.getUint32(12, true), view.getUint32(16, true)]).toEqual([2, 4, 1 | 2 | 4, 0]);
    expect([20, 24, 28, 32, 36].map((o) => view.getFloat32(o, true))).toEqual([1, 0, 1, 1, 1]);
    expect([view.getUint16(128, true), view.getUint16(130, true)]).toEqual([2, 0]);
    expect(file.subarray(40, 128).every((b) => b === 0)).toBe(true);
  });

  it('keeps the free text to printable ASCII, NUL-terminated within 88 bytes', () => {
    const file = writeHair(twoStrands, { text: `é\ttab ${'x'.repeat(200)}` });
    const text = file.subarray(40, 128);
    expect(text[87]).toBe(0);
    expect(String.fromCharCode(...text.subarray(0, 7))).toBe('??tab x');
    expect(readHair(file).defaults?.text).toBe(`??tab ${'x'.repeat(81)}`);
  });

  it('reads a file whose points start off a 4-byte boundary (odd strand count)', () => {
    const three = flatten([[1, 2, 3, 4, 5, 6], [7, 8, 9], [10.5, -11.25, 1e-40, 0, -0, 3.4e38]]);
    const file = writeHair(three);
    expect((128 + 2 * 3) % 4).not.toBe(0);
    // As an upload would hand it over: a view into a bigger buffer, at an odd offset too.
    const buffer = new Uint8Array(file.length + 3);
    buffer.set(file, 1);
    for (const bytes of [file, buffer.subarray(1, 1 + file.length)]) {
      const g = readHair(bytes);
      expect(g.strandCount).toBe(3);
      expect(Array.from(g.firstPoint)).toEqual([0, 2, 3, 5]);
      expect(bits(g.points)).toEqual(bits(three.points));
    }
  });

  it('reads strands of the default length when there is no segments array', () => {
    const file = writeHair(flatten([[0, 0, 0, 0, 1, 0], [1, 0, 0, 1, 1, 0], [2, 0, 0, 2, 1, 0]]));
    // Rebuild it without the segments array: flags 2, default segments 1.
    const bare = new Uint8Array(file.length - 6);
    bare.set(file.subarray(0, 128));
    bare.set(file.subarray(134), 128);
    const view = new DataView(bare.buffer);
    view.setUint32(12, 2, true);
    view.setUint32(16, 1, true);
    const g = readHair(bare);
    expect(Array.from(g.firstPoint)).toEqual([0, 2, 4, 6]);
    expect(g.defaults?.segments).toBe(1);
    view.setUint32(16, 2, true);
    const e = groomError(() => readHair(bare));
    expect(e.field).toBe('point count');
    expect(e.message).toBe('The file has no segments array, so its 3 strands of 3 points each make 9 points, but the header says 6.');
  });

  it('says how short a cut file is, in the file\'s own counts', () => {
    const g = flatten(Array.from({ length: 100 }, () => Array.from({ length: 36 }, (_, i) => i)));
    const file = writeHair(g);
    expect(file.length).toBe(128 + 200 + 1200 * 12);
    const e = groomError(() => readHair(file.subarray(0, 14_000)));
    expect(e.field).toBe('file size');
    expect(e.message).toBe('The file says 100 strands of 1,200 points with segments and points arrays, which needs 14,728 bytes, but it has 14,000: it is cut short.');
    const header = groomError(() => readHair(file.subarray(0, 100)));
    expect(header.field).toBe('header');
    expect(header.message).toBe('The file is 100 bytes, too short for the 128-byte HAIR header: it is cut short.');
  });

  it('refuses bytes after the arrays, and counts that disagree with the segments', () => {
    const file = writeHair(twoStrands);
    const longer = new Uint8Array(file.length + 8);
    longer.set(file);
    const extra = groomError(() => readHair(longer));
    expect(extra.field).toBe('file size');
    expect(extra.message).toMatch(/which needs 180 bytes, but it has 188: 8 bytes too many/);

    // Segments 2 + 0 make the 4 points the header says; other segment counts disagree with it.
    const split = file.slice();
    new DataView(split.buffer).setUint16(128, 4, true);
    const over = groomError(() => readHair(split));
    expect(over.field).toBe('segments[0]');
    expect(over.message).toBe('By strand 0, the segments array counts 5 points, more than the 4 the header says the file has.');
    new DataView(split.buffer).setUint16(128, 1, true);
    const under = groomError(() => readHair(split));
    expect(under.field).toBe('segments');
    expect(under.message).toBe('The segments array adds up to 3 points, but the header says 4.');
  });

  it('refuses a file that is not HAIR, naming what it starts with', () => {
    const png = Uint8Array.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a]);
    const e = groomError(() => readHair(png));
    expect(e.field).toBe('signature');
    expect(e.message).toBe('The file does not start with "HAIR", so it is not a Cem Yuksel .hair file (it starts with "\\x89PNG").');
    expect(groomError(() => readHair(new Uint8Array())).message).toMatch(/it is empty/);
    expect(groomError(() => readHair(Uint8Array.from([72, 65]))).field).toBe('signature');
    const hairLower = writeHair(twoStrands);
    hairLower[0] = 'h'.charCodeAt(0);
    expect(groomError(() => readHair(hairLower)).field).toBe('signature');
  });

  it('names the first number that is not finite', () => {
    const file = writeHair({ ...twoStrands, colours: new Float32Array(12) });
    const view = new DataView(file.buffer);
    const points = 128 + 4;
    const broken = file.slice();
    new DataView(broken.buffer).setFloat32(points + 12 * 3 + 4, NaN, true);
    new DataView(broken.buffer).setFloat32(points + 12 * 3 + 8, Infinity, true);
    const e = groomError(() => readHair(broken));
    expect(e.field).toBe('points[3].y');
    expect(e.message).toBe('Point 3 (in strand 1) has y = NaN, but every number must be finite: the file is damaged.');
    const colour = file.slice();
    new DataView(colour.buffer).setFloat32(points + 48 + 12 * 1 + 8, -Infinity, true);
    expect(groomError(() => readHair(colour)).field).toBe('colours[1].b');
    const header = file.slice();
    new DataView(header.buffer).setFloat32(20, NaN, true);
    expect(groomError(() => readHair(header)).field).toBe('default thickness');
    expect(view.getFloat32(20, true)).toBe(1);
  });

  it('refuses huge header counts at once, allocating nothing for them', () => {
    const file = writeHair(twoStrands).subarray(0, 128).slice();
    const view = new DataView(file.buffer);
    const cases: [number, number, string, string][] = [
      [4_000_000_000, 4, 'strand count', 'The file says 4,000,000,000 strands; the app reads up to 300,000.'],
      [GROOM_LIMITS.strands + 1, GROOM_LIMITS.strands + 1, 'strand count', 'The file says 300,001 strands; the app reads up to 300,000.'],
      [2, 0xffffffff, 'point count', 'The file says 4,294,967,295 points; the app reads up to 20,000,000.'],
      // Within the limits, but 3.6 MB of arrays promised by a 128-byte file.
      [GROOM_LIMITS.strands, GROOM_LIMITS.strands, 'file size', 'The file says 300,000 strands of 300,000 points with segments and points arrays, which needs 4,200,128 bytes, but it has 128: it is cut short.'],
    ];
    for (const [strands, points, field, message] of cases) {
      view.setUint32(4, strands, true);
      view.setUint32(8, points, true);
      const { work, error } = thrownWithWork(() => readHair(file));
      expect(error).toBeInstanceOf(GroomError);
      const e = error as GroomError;
      expect([e.field, e.message]).toEqual([field, message]);
      // Refused from the header alone: no array made, no value read past the header's counts.
      expect(work.allocations).toBe(0);
      expect(work.dataViewReads).toBeLessThanOrEqual(3);
    }
  });

  it('refuses unknown array flags, no points array, and no strands', () => {
    const file = writeHair(twoStrands);
    const view = new DataView(file.buffer);
    view.setUint32(12, 3 | 64, true);
    expect(groomError(() => readHair(file)).field).toBe('array flags');
    view.setUint32(12, 1, true);
    expect(groomError(() => readHair(file)).message).toMatch(/no points array/);
    view.setUint32(12, 3, true);
    view.setUint32(4, 0, true);
    expect(groomError(() => readHair(file)).field).toBe('strand count');
  });

  it('writes only what it could read back', () => {
    const long = flatten([Array.from({ length: 3 * (GROOM_LIMITS.hairPointsPerStrand + 1) }, () => 0)]);
    const e = groomError(() => writeHair(long));
    expect(e.field).toBe('segments[0]');
    expect(e.message).toMatch(/65,537 points; a \.hair strand holds at most 65,536/);
    expect(writeHair(flatten([Array.from({ length: 3 * GROOM_LIMITS.hairPointsPerStrand }, () => 0)])).length).toBe(128 + 2 + 12 * 65_536);
    expect(groomError(() => writeHair({ ...twoStrands, points: Float32Array.from([0, 1, 2, 3, 4, NaN, 6, 7, 8, 9, 10, 11]) })).field).toBe('points[1].z');
    expect(groomError(() => writeHair({ ...twoStrands, thickness: new Float32Array(3) })).field).toBe('thickness');
    expect(groomError(() => writeHair({ ...twoStrands, firstPoint: Uint32Array.from([0, 4, 4]) })).field).toBe('segments[1]');
    expect(groomError(() => writeHair({ strandCount: 0, firstPoint: Uint32Array.from([0]), points: new Float32Array() })).field).toBe('strand count');
    expect(groomError(() => writeHair(twoStrands, { defaultColour: [1, NaN, 1] })).field).toBe('default colour.g');
  });
});
