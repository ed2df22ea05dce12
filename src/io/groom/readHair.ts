import { readFloats } from './floatArrays';
import { checkFileSize, GROOM_LIMITS, GroomError, grouped, plural, type Groom, type HairDefaults } from './Groom';
import {
  HAIR_ARRAYS,
  HAIR_HEADER,
  HAIR_HEADER_BYTES,
  HAIR_KNOWN_ARRAYS,
  HAIR_SIGNATURE,
  HAIR_TEXT_BYTES,
  HAIR_TEXT_OFFSET,
  hairArrayNames,
  hairFileBytes,
} from './hairFormat';

/**
 * Reads a Cem Yuksel .hair file. The header's counts are checked against the
 * limits and against the file's length before anything is allocated from
 * them, so a header that claims four billion strands costs nothing; the file
 * must then be exactly header + arrays, as the reference writer makes it,
 * since a length that disagrees means the counts cannot be trusted.
 */
export function readHair(bytes: Uint8Array): Groom {
  checkFileSize(bytes, '.hair');
  checkSignature(bytes);
  if (bytes.length < HAIR_HEADER_BYTES) {
    throw new GroomError('header', `The file is ${plural(bytes.length, 'byte')}, too short for the ${HAIR_HEADER_BYTES}-byte HAIR header: it is cut short.`);
  }
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const strandCount = view.getUint32(HAIR_HEADER.strandCount, true);
  const pointCount = view.getUint32(HAIR_HEADER.pointCount, true);
  const arrays = view.getUint32(HAIR_HEADER.arrays, true);

  if (arrays & ~HAIR_KNOWN_ARRAYS) {
    throw new GroomError(
      'array flags',
      `The header's array flags are 0x${arrays.toString(16)}, but the HAIR format knows only 1 to 16 (segments, points, thickness, transparency, colours): the file is damaged.`,
    );
  }
  if (!(arrays & HAIR_ARRAYS.points)) throw new GroomError('array flags', 'The header says the file has no points array, so it holds no strands to import.');
  if (strandCount === 0) throw new GroomError('strand count', 'The file holds no strands.');
  if (strandCount > GROOM_LIMITS.strands) {
    throw new GroomError('strand count', `The file says ${plural(strandCount, 'strand')}; the app reads up to ${grouped(GROOM_LIMITS.strands)}.`);
  }
  if (pointCount > GROOM_LIMITS.points) {
    throw new GroomError('point count', `The file says ${plural(pointCount, 'point')}; the app reads up to ${grouped(GROOM_LIMITS.points)}.`);
  }
  if (pointCount < strandCount) {
    throw new GroomError('point count', `The file says ${plural(strandCount, 'strand')} but only ${plural(pointCount, 'point')}, and every strand has at least one.`);
  }

  const needed = hairFileBytes(strandCount, pointCount, arrays);
  if (needed !== bytes.length) {
    const says = `The file says ${plural(strandCount, 'strand')} of ${plural(pointCount, 'point')} with ${hairArrayNames(arrays)} arrays, which needs ${grouped(needed)} bytes, but it has ${grouped(bytes.length)}`;
    throw new GroomError(
      'file size',
      needed > bytes.length ? `${says}: it is cut short.` : `${says}: ${plural(bytes.length - needed, 'byte')} too many, so its header or its arrays are wrong.`,
    );
  }

  const defaults = readDefaults(bytes, view);
  let at = HAIR_HEADER_BYTES;
  let firstPoint: Uint32Array;
  if (arrays & HAIR_ARRAYS.segments) {
    firstPoint = readSegments(view, strandCount, pointCount);
    at += 2 * strandCount;
  } else firstPoint = evenStrands(strandCount, pointCount, defaults.segments);

  const points = readFloats(view, { offset: at, items: pointCount, stride: 3, components: 'xyz', field: 'points', noun: 'Point', firstPoint });
  at += 12 * pointCount;
  const perPoint = (field: string, noun: string) => {
    const out = readFloats(view, { offset: at, items: pointCount, stride: 1, components: '', field, noun, firstPoint });
    at += 4 * pointCount;
    return out;
  };
  const thickness = arrays & HAIR_ARRAYS.thickness ? perPoint('thickness', 'The thickness of point') : undefined;
  const transparency = arrays & HAIR_ARRAYS.transparency ? perPoint('transparency', 'The transparency of point') : undefined;
  const colours =
    arrays & HAIR_ARRAYS.colours
      ? readFloats(view, { offset: at, items: pointCount, stride: 3, components: 'rgb', field: 'colours', noun: 'The colour of point', firstPoint })
      : undefined;

  return {
    format: 'hair',
    strandCount,
    firstPoint,
    points,
    ...(thickness && { thickness }),
    ...(transparency && { transparency }),
    ...(colours && { colours }),
    defaults,
  };
}

/** The first four bytes must be "HAIR" (checked on as many as there are, so that a short file of another kind is named as such). */
function checkSignature(bytes: Uint8Array): void {
  const head = bytes.subarray(0, 4);
  const ok = head.length === 4 && Array.from(head).every((b, i) => b === HAIR_SIGNATURE.charCodeAt(i));
  if (ok) return;
  const shown = Array.from(head, (b) => (b >= 0x20 && b < 0x7f ? String.fromCharCode(b) : `\\x${b.toString(16).padStart(2, '0')}`)).join('');
  const starts = head.length ? `it starts with "${shown}"` : 'it is empty';
  throw new GroomError('signature', `The file does not start with "HAIR", so it is not a Cem Yuksel .hair file (${starts}).`);
}

function readDefaults(bytes: Uint8Array, view: DataView): HairDefaults {
  const finite = (offset: number, field: string, what: string): number => {
    const v = view.getFloat32(offset, true);
    if (!Number.isFinite(v)) throw new GroomError(field, `The header's ${what} is ${v}, but every number must be finite: the file is damaged.`);
    return v;
  };
  const c = HAIR_HEADER.defaultColour;
  const text = bytes.subarray(HAIR_TEXT_OFFSET, HAIR_TEXT_OFFSET + HAIR_TEXT_BYTES);
  const end = text.indexOf(0);
  return {
    segments: view.getUint32(HAIR_HEADER.defaultSegments, true),
    thickness: finite(HAIR_HEADER.defaultThickness, 'default thickness', 'default thickness'),
    transparency: finite(HAIR_HEADER.defaultTransparency, 'default transparency', 'default transparency'),
    colour: [
      finite(c, 'default colour.r', 'default colour (red)'),
      finite(c + 4, 'default colour.g', 'default colour (green)'),
      finite(c + 8, 'default colour.b', 'default colour (blue)'),
    ],
    // The reference writes ASCII; anything else is decoded as UTF-8, never refused, since it is only shown.
    text: new TextDecoder('utf-8').decode(end < 0 ? text : text.subarray(0, end)),
  };
}

/** First points from the u16 segment counts, which must add up to the header's point count. */
function readSegments(view: DataView, strandCount: number, pointCount: number): Uint32Array {
  const firstPoint = new Uint32Array(strandCount + 1);
  let total = 0;
  for (let s = 0; s < strandCount; s++) {
    firstPoint[s] = total;
    total += view.getUint16(HAIR_HEADER_BYTES + 2 * s, true) + 1;
    if (total > pointCount) {
      throw new GroomError(
        `segments[${s}]`,
        `By strand ${grouped(s)}, the segments array counts ${plural(total, 'point')}, more than the ${grouped(pointCount)} the header says the file has.`,
      );
    }
  }
  if (total !== pointCount) {
    throw new GroomError('segments', `The segments array adds up to ${plural(total, 'point')}, but the header says ${grouped(pointCount)}.`);
  }
  firstPoint[strandCount] = total;
  return firstPoint;
}

/** Without a segments array every strand has the header's default segment count. */
function evenStrands(strandCount: number, pointCount: number, segments: number): Uint32Array {
  const each = segments + 1;
  if (each > GROOM_LIMITS.hairPointsPerStrand) {
    throw new GroomError('default segments', `The header's default segment count is ${grouped(segments)}, more than a .hair strand can have (${grouped(GROOM_LIMITS.hairPointsPerStrand - 1)}).`);
  }
  if (strandCount * each !== pointCount) {
    throw new GroomError(
      'point count',
      `The file has no segments array, so its ${plural(strandCount, 'strand')} of ${plural(each, 'point')} each make ${grouped(strandCount * each)} points, but the header says ${grouped(pointCount)}.`,
    );
  }
  const firstPoint = new Uint32Array(strandCount + 1);
  for (let s = 0; s <= strandCount; s++) firstPoint[s] = s * each;
  return firstPoint;
}
