import { readFloats } from './floatArrays';
import { checkFileSize, GROOM_LIMITS, GroomError, grouped, plural, type Groom } from './Groom';

/** A layout of strands each led by its point count: the file's format, its extension for messages, and the f32s per point (xyz first). */
interface CountedLayout {
  readonly format: 'data' | 'bin';
  readonly kind: string;
  readonly floatsPerPoint: number;
}

const DATA: CountedLayout = { format: 'data', kind: '.data', floatsPerPoint: 3 };
const BIN: CountedLayout = { format: 'bin', kind: 'CT2Hair .bin', floatsPerPoint: 7 };

/**
 * A USC-HairSalon .data file: i32 strand count, then per strand an i32
 * point count and that many xyz f32s. Strands of 0 or 1 points are scalp
 * samples where no hair grows; they are skipped, and the groom counts only
 * the strands kept.
 */
export function readData(bytes: Uint8Array): Groom {
  return readCountedStrands(bytes, DATA);
}

/**
 * A CT2Hair .bin file: the .data layout with seven f32s a point (x, y, z and
 * four that carry no position, dropped).
 */
export function readBin(bytes: Uint8Array): Groom {
  return readCountedStrands(bytes, BIN);
}

/**
 * There is no header or magic in either layout, so the only checks are the
 * sizes, and they are strict: the records must fill the file exactly.
 *
 * Two passes: the first walks the point counts (checking each against the
 * bytes left, allocating nothing), the second copies the points of the
 * strands kept into arrays of the size the first found.
 */
function readCountedStrands(bytes: Uint8Array, layout: CountedLayout): Groom {
  const pointBytes = 4 * layout.floatsPerPoint;
  checkFileSize(bytes, layout.kind);
  if (bytes.length < 4) throw new GroomError('strand count', `The file is ${plural(bytes.length, 'byte')}, too short for even its strand count: it is cut short.`);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const fileStrands = view.getInt32(0, true);
  if (fileStrands < 0) throw new GroomError('strand count', `The file says ${grouped(fileStrands)} strands: it is damaged or not a ${layout.kind} file.`);
  // Each strand takes at least its 4-byte point count, so the file's length bounds the walk.
  if (4 + 4 * fileStrands > bytes.length) {
    throw new GroomError(
      'strand count',
      `The file says ${plural(fileStrands, 'strand')}, which needs at least ${grouped(4 + 4 * fileStrands)} bytes, but it has ${grouped(bytes.length)}: it is cut short or not a ${layout.kind} file.`,
    );
  }

  let at = 4;
  let strandCount = 0;
  let pointCount = 0;
  for (let s = 0; s < fileStrands; s++) {
    const n = pointsAt(view, at, s, pointBytes);
    at += 4 + pointBytes * n;
    if (n < 2) continue;
    strandCount++;
    pointCount += n;
    if (strandCount > GROOM_LIMITS.strands) {
      throw new GroomError('strand count', `The file has more than ${grouped(GROOM_LIMITS.strands)} strands with hair; the app reads up to that many.`);
    }
    if (pointCount > GROOM_LIMITS.points) {
      throw new GroomError('point count', `The file has more than ${grouped(GROOM_LIMITS.points)} points in its strands; the app reads up to that many.`);
    }
  }
  if (at !== bytes.length) {
    throw new GroomError(
      'file size',
      `The file's ${plural(fileStrands, 'strand')} end at byte ${grouped(at)}, but it has ${grouped(bytes.length)}: ${plural(bytes.length - at, 'byte')} too many, so its counts are wrong.`,
    );
  }
  if (strandCount === 0) {
    throw new GroomError('strand count', `The file holds no strands of hair (${fileStrands ? `its ${plural(fileStrands, 'strand')} have fewer than 2 points each` : 'it says 0 strands'}).`);
  }

  const firstPoint = new Uint32Array(strandCount + 1);
  const points = new Float32Array(pointCount * 3);
  at = 4;
  let kept = 0;
  // Points are numbered as in the file, scalp samples included, so that an error names the right bytes.
  let filePoint = 0;
  for (let s = 0; s < fileStrands; s++) {
    const n = view.getInt32(at, true);
    at += 4;
    if (n >= 2) {
      const start = firstPoint[kept]!;
      readFloats(view, { offset: at, items: n, stride: layout.floatsPerPoint, components: 'xyz', field: 'points', noun: 'Point', strand: s, firstItem: filePoint }, points, start * 3);
      firstPoint[++kept] = start + n;
    }
    at += pointBytes * n;
    filePoint += n;
  }
  return { format: layout.format, strandCount, firstPoint, points };
}

/** Strand `s`'s point count, checked against the limit and against the bytes left after it. */
function pointsAt(view: DataView, at: number, s: number, pointBytes: number): number {
  if (at + 4 > view.byteLength) {
    throw new GroomError(`strands[${s}].pointCount`, `The file ends before strand ${grouped(s)}'s point count: it is cut short.`);
  }
  const n = view.getInt32(at, true);
  if (n < 0) throw new GroomError(`strands[${s}].pointCount`, `Strand ${grouped(s)} says it has ${grouped(n)} points: the file is damaged.`);
  if (n > GROOM_LIMITS.dataPointsPerStrand) {
    throw new GroomError(`strands[${s}].pointCount`, `Strand ${grouped(s)} says it has ${grouped(n)} points; the app reads strands of up to ${grouped(GROOM_LIMITS.dataPointsPerStrand)}.`);
  }
  const left = view.byteLength - at - 4;
  if (pointBytes * n > left) {
    throw new GroomError(
      `strands[${s}].pointCount`,
      `Strand ${grouped(s)} says it has ${plural(n, 'point')}, which need ${grouped(pointBytes * n)} bytes, but only ${grouped(left)} are left: the file is cut short.`,
    );
  }
  return n;
}
