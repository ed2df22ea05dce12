import { GROOM_LIMITS, GroomError, grouped, plural } from './Groom';
import { HAIR_ARRAYS, HAIR_DEFAULTS, HAIR_HEADER, HAIR_HEADER_BYTES, HAIR_SIGNATURE, HAIR_TEXT_BYTES, HAIR_TEXT_OFFSET, hairFileBytes } from './hairFormat';

/** What writeHair needs of a groom: an imported Groom will do. */
export interface HairStrands {
  readonly strandCount: number;
  readonly firstPoint: Uint32Array;
  readonly points: Float32Array;
  readonly thickness?: Float32Array;
  readonly transparency?: Float32Array;
  readonly colours?: Float32Array;
}

/** The header's defaults (the reference writer's own when left out) and free text. */
export interface HairWriteOptions {
  /** Printable ASCII; other characters become "?", and it is cut to 87 characters so that the field stays a C string. */
  readonly text?: string;
  readonly defaultThickness?: number;
  readonly defaultTransparency?: number;
  readonly defaultColour?: readonly [number, number, number];
}

/**
 * A Cem Yuksel .hair file: exactly the header and the arrays, no padding,
 * like the reference writer. The segments array is always written (it costs
 * 2 bytes a strand and keeps strands of any lengths), the other optional
 * arrays when the groom has them. What readHair would refuse is refused here
 * too, with a GroomError, so every file written reads back.
 */
export function writeHair(groom: HairStrands, options: HairWriteOptions = {}): Uint8Array {
  const { strandCount, firstPoint, points } = groom;
  checkStrands(groom);
  const pointCount = points.length / 3;
  let arrays = HAIR_ARRAYS.segments | HAIR_ARRAYS.points;
  if (groom.thickness) arrays |= HAIR_ARRAYS.thickness;
  if (groom.transparency) arrays |= HAIR_ARRAYS.transparency;
  if (groom.colours) arrays |= HAIR_ARRAYS.colours;

  const size = hairFileBytes(strandCount, pointCount, arrays);
  if (size > GROOM_LIMITS.fileBytes) {
    throw new GroomError('file size', `The file would be ${grouped(Math.ceil(size / 2 ** 20))} MB; the app reads .hair files up to ${grouped(GROOM_LIMITS.fileBytes / 2 ** 20)} MB.`);
  }
  const out = new Uint8Array(size);
  const view = new DataView(out.buffer);
  for (let i = 0; i < 4; i++) out[i] = HAIR_SIGNATURE.charCodeAt(i);
  view.setUint32(HAIR_HEADER.strandCount, strandCount, true);
  view.setUint32(HAIR_HEADER.pointCount, pointCount, true);
  view.setUint32(HAIR_HEADER.arrays, arrays, true);
  view.setUint32(HAIR_HEADER.defaultSegments, HAIR_DEFAULTS.segments, true);
  const colour = options.defaultColour ?? HAIR_DEFAULTS.colour;
  const defaults: [number, number, string][] = [
    [HAIR_HEADER.defaultThickness, options.defaultThickness ?? HAIR_DEFAULTS.thickness, 'default thickness'],
    [HAIR_HEADER.defaultTransparency, options.defaultTransparency ?? HAIR_DEFAULTS.transparency, 'default transparency'],
    [HAIR_HEADER.defaultColour, colour[0], 'default colour.r'],
    [HAIR_HEADER.defaultColour + 4, colour[1], 'default colour.g'],
    [HAIR_HEADER.defaultColour + 8, colour[2], 'default colour.b'],
  ];
  for (const [offset, value, field] of defaults) {
    if (!Number.isFinite(value)) throw new GroomError(field, `The ${field.replace('.', ' ')} is ${value}; it must be a finite number.`);
    view.setFloat32(offset, value, true);
  }
  out.set(asciiText(options.text ?? ''), HAIR_TEXT_OFFSET);

  let at = HAIR_HEADER_BYTES;
  for (let s = 0; s < strandCount; s++, at += 2) view.setUint16(at, firstPoint[s + 1]! - firstPoint[s]! - 1, true);
  at = writeFloats(view, at, points, 'points', 'xyz');
  if (groom.thickness) at = writeFloats(view, at, groom.thickness, 'thickness', '');
  if (groom.transparency) at = writeFloats(view, at, groom.transparency, 'transparency', '');
  if (groom.colours) writeFloats(view, at, groom.colours, 'colours', 'rgb');
  return out;
}

/** The strand table must describe the point array, with every strand between 1 and 65,536 points, and the optional arrays must match it. */
function checkStrands(groom: HairStrands): void {
  const { strandCount, firstPoint, points } = groom;
  if (!Number.isInteger(strandCount) || strandCount < 1) throw new GroomError('strand count', `A .hair file needs at least one strand (this groom has ${strandCount}).`);
  if (points.length % 3 !== 0) throw new GroomError('points', `The points array has ${grouped(points.length)} numbers, not a whole number of xyz triples.`);
  const pointCount = points.length / 3;
  // The app's own limits, not the format's: a file the app could not read back is not written.
  if (strandCount > GROOM_LIMITS.strands) throw new GroomError('strand count', `The groom has ${plural(strandCount, 'strand')}; the app reads and writes up to ${grouped(GROOM_LIMITS.strands)}.`);
  if (pointCount > GROOM_LIMITS.points) throw new GroomError('point count', `The groom has ${plural(pointCount, 'point')}; the app reads and writes up to ${grouped(GROOM_LIMITS.points)}.`);
  if (firstPoint.length !== strandCount + 1) {
    throw new GroomError('firstPoint', `The strand table has ${grouped(firstPoint.length)} entries; ${plural(strandCount, 'strand')} need ${grouped(strandCount + 1)}.`);
  }
  if (firstPoint[0] !== 0) throw new GroomError('firstPoint[0]', `The first strand starts at point ${firstPoint[0]!}, not 0.`);
  if (firstPoint[strandCount] !== pointCount) {
    throw new GroomError('firstPoint', `The strands end at point ${grouped(firstPoint[strandCount]!)}, but there are ${plural(pointCount, 'point')}.`);
  }
  for (let s = 0; s < strandCount; s++) {
    const n = firstPoint[s + 1]! - firstPoint[s]!;
    if (n < 1) throw new GroomError(`segments[${s}]`, `Strand ${grouped(s)} has no points; a .hair strand has at least one.`);
    if (n > GROOM_LIMITS.hairPointsPerStrand) {
      throw new GroomError(`segments[${s}]`, `Strand ${grouped(s)} has ${grouped(n)} points; a .hair strand holds at most ${grouped(GROOM_LIMITS.hairPointsPerStrand)} (its segment count is 16-bit).`);
    }
  }
  const sized = (array: Float32Array | undefined, per: number, field: string) => {
    if (array && array.length !== pointCount * per) {
      throw new GroomError(field, `The ${field} array has ${grouped(array.length)} numbers; ${plural(pointCount, 'point')} need ${grouped(pointCount * per)}.`);
    }
  };
  sized(groom.thickness, 1, 'thickness');
  sized(groom.transparency, 1, 'transparency');
  sized(groom.colours, 3, 'colours');
}

function writeFloats(view: DataView, at: number, values: Float32Array, field: string, components: string): number {
  const per = Math.max(1, components.length);
  for (let i = 0; i < values.length; i++, at += 4) {
    const v = values[i]!;
    if (!Number.isFinite(v)) {
      const name = components.charAt(i % per);
      const item = Math.floor(i / per);
      throw new GroomError(`${field}[${item}]${name ? `.${name}` : ''}`, `The ${field} of point ${grouped(item)}${name ? ` (${name})` : ''} is ${v}; a .hair file holds only finite numbers.`);
    }
    view.setFloat32(at, v, true);
  }
  return at;
}

/** The free text as the header's 88 bytes: ASCII, NUL-padded, with a NUL after it. */
function asciiText(text: string): Uint8Array {
  const out = new Uint8Array(HAIR_TEXT_BYTES);
  let n = 0;
  for (const ch of text) {
    if (n === HAIR_TEXT_BYTES - 1) break;
    const code = ch.codePointAt(0)!;
    // Printable ASCII only: a control character or NUL inside would cut the text short for a C reader.
    out[n++] = code >= 0x20 && code < 0x7f ? code : 0x3f;
  }
  return out;
}
