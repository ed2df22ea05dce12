import { describe, expect, it } from 'vitest';
import { plyHoldsStrands } from '../../../src/app/groomFiles';
import { GroomError } from '../../../src/io/groom/Groom';
import { readBin } from '../../../src/io/groom/readCountedStrands';
import { readGroom } from '../../../src/io/groom/readGroomFile';
import { readStrandPly } from '../../../src/io/groom/readStrandPly';
import { parsePly } from '../../../src/io/head/parsePly';
import { expectWholeGroom, makeBin, makeStrandPly } from './groomFixtures';

/** Three strands of 3, 1 and 2 points: the 1-point one is a root with no hair. */
const STRANDS = [
  [0, 0, 0, 0, 1, 0, 0, 2, 0.5],
  [5, 5, 5],
  [1, 0, 0, 1.25, -1, 0.5],
];

const refusal = (read: () => unknown): GroomError => {
  try {
    read();
  } catch (error) {
    if (error instanceof GroomError) return error;
    throw error;
  }
  throw new Error('the file was read');
};

describe('strand PLY', () => {
  for (const binary of [false, true]) {
    for (const strandElement of [true, false]) {
      it(`${binary ? 'binary' : 'ASCII'}, ${strandElement ? 'with a strand element' : 'edges only'}: the strands and their colours, the root without hair left out`, () => {
        const g = readStrandPly(makeStrandPly(STRANDS, { binary, strandElement }));
        expectWholeGroom(g);
        expect(g.format).toBe('ply');
        expect(g.strandCount).toBe(2);
        expect(Array.from(g.firstPoint)).toEqual([0, 3, 5]);
        expect(Array.from(g.points)).toEqual([...STRANDS[0]!, ...STRANDS[2]!]);
        // Vertex v's colour is (37 v, 91 v, 13 v) mod 256 in the fixture: the kept points are vertices 0-2 and 4-5.
        expect(Math.round(g.colours![3 * 3] * 255)).toBe((4 * 37) % 256);
      });
    }
  }

  it('a file without colours gives none', () => {
    expect(readStrandPly(makeStrandPly(STRANDS, { binary: true, colours: false })).colours).toBeUndefined();
  });

  it('refuses what does not add up, saying what', () => {
    const text = (s: string) => new TextEncoder().encode(s);
    const head = 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n';
    expect(refusal(() => readStrandPly(text(`${head}end_header\n0 0 0\n1 1 1\n2 2 2\n`))).message).toMatch(/neither strands nor edges/);
    expect(refusal(() => readStrandPly(text(`${head}element strand 1\nproperty ushort nsegs\nend_header\n0 0 0\n1 1 1\n2 2 2\n1\n`))).message).toMatch(/use 2 points of the file's 3/);
    expect(refusal(() => readStrandPly(text(`${head}element strand 1\nproperty ushort nsegs\nend_header\n0 0 0\n1 1 1\n2 2 2\n5\n`))).message).toMatch(/runs past the last one/);
    expect(refusal(() => readStrandPly(text(`${head}element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n0 0 0\n1 1 1\n2 2 2\n0 2\n`))).message).toMatch(/joins points 0 and 2/);
    expect(refusal(() => readStrandPly(text(`${head}element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n0 0 0\n1 1 1\n2 2 2\n0 7\n`))).message).toMatch(/refers to point 7/);
    expect(refusal(() => readStrandPly(text(`${head}element strand 1\nproperty ushort nsegs\nend_header\n0 0 0\n1 1e40 1\n2 2 2\n2\n`))).message).toMatch(/not a finite float/);
    expect(refusal(() => readStrandPly(text(`${head}element strand 1\nproperty ushort nsegs\nend_header\n0 0 0\n1 1 1\n`))).message).toMatch(/ends early/);
    const surface = `${head}element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n`;
    expect(refusal(() => readStrandPly(text(surface))).message).toBe('The PLY file holds a surface (faces), not strands: import it as a head mesh.');
  });

  it('a strand PLY offered as a head says it is a groom', () => {
    expect(() => parsePly(makeStrandPly(STRANDS, { binary: false }))).toThrow('The PLY file holds hair strands, not a surface');
  });

  it('is told from a head mesh by its header, not its name', async () => {
    expect(await plyHoldsStrands(new Blob([makeStrandPly(STRANDS, { binary: true }) as Uint8Array<ArrayBuffer>]))).toBe(true);
    expect(await plyHoldsStrands(new Blob([makeStrandPly(STRANDS, { binary: false, strandElement: false }) as Uint8Array<ArrayBuffer>]))).toBe(true);
    const mesh = 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n';
    expect(await plyHoldsStrands(new Blob([mesh]))).toBe(false);
    expect(await plyHoldsStrands(new Blob(['not a ply at all']))).toBe(false);
  });
});

describe('CT2Hair .bin', () => {
  it('keeps x, y, z of its seven floats a point, and is read by its extension', () => {
    const g = readGroom(makeBin(STRANDS, 9), 'Bangs.BIN');
    expect(g.format).toBe('bin');
    expect(Array.from(g.firstPoint)).toEqual([0, 3, 5]);
    expect(Array.from(g.points)).toEqual([...STRANDS[0]!, ...STRANDS[2]!]);
  });

  it('refuses a .data file offered as .bin: its counts do not fill the file', () => {
    const data = makeBin(STRANDS).subarray(0, 40);
    expect(refusal(() => readBin(data)).message).toMatch(/CT2Hair \.bin|cut short/);
  });
});
