/**
 * The header of a PLY (Stanford) file, which says what the body holds:
 * elements (vertex, face, strand, edge, …) in order, each a count of rows of
 * typed properties, in ASCII or binary of either byte order. Read here once
 * for the head reader (faces) and the strand reader (strands and edges), and
 * for telling which a file is: a PLY is routed by what its header declares,
 * not by its extension.
 */

export type PlyScalar = 'int8' | 'uint8' | 'int16' | 'uint16' | 'int32' | 'uint32' | 'float32' | 'float64';

export interface PlyProperty {
  readonly name: string;
  readonly type: PlyScalar;
  /** Set for list properties: the type of the count before the items. */
  readonly countType?: PlyScalar;
}

export interface PlyElement {
  readonly name: string;
  readonly count: number;
  readonly properties: PlyProperty[];
}

export interface PlyHeader {
  readonly format: 'ascii' | 'binary_little_endian' | 'binary_big_endian';
  readonly elements: PlyElement[];
  /** Bytes up to and including the end_header line. */
  readonly length: number;
}

const TYPES: Record<string, PlyScalar> = {
  char: 'int8', int8: 'int8', uchar: 'uint8', uint8: 'uint8',
  short: 'int16', int16: 'int16', ushort: 'uint16', uint16: 'uint16',
  int: 'int32', int32: 'int32', uint: 'uint32', uint32: 'uint32',
  float: 'float32', float32: 'float32', double: 'float64', float64: 'float64',
};

export const PLY_SIZE: Record<PlyScalar, number> = { int8: 1, uint8: 1, int16: 2, uint16: 2, int32: 4, uint32: 4, float32: 4, float64: 8 };

/** The header must end within this many bytes (real headers are a few hundred). */
export const MAX_PLY_HEADER_BYTES = 64 * 1024;

/** Whether the bytes start like a PLY file. */
export function isPly(bytes: Uint8Array): boolean {
  return bytes.length >= 4 && bytes[0] === 0x70 && bytes[1] === 0x6c && bytes[2] === 0x79 && (bytes[3] === 0x0a || bytes[3] === 0x0d);
}

/**
 * Reads and checks the header's grammar; `damaged` makes the error for a
 * header that is not one (each reader has its own error type). What the
 * elements must be is the reader's to check.
 */
export function readPlyHeader(bytes: Uint8Array, damaged: (detail: string) => Error): PlyHeader {
  const limit = Math.min(bytes.length, MAX_PLY_HEADER_BYTES);
  let text = '';
  for (let i = 0; i < limit; i++) text += String.fromCharCode(bytes[i]!);
  const end = /(^|[\r\n])end_header(\r\n|\r|\n)/.exec(text);
  if (end === null) throw damaged('its header has no end_header line');
  const length = end.index + end[0].length;
  const lines = text.slice(0, end.index + end[1]!.length).split(/\r\n|\r|\n/);
  if (lines[0]!.trim() !== 'ply') throw damaged('it does not start with “ply”');

  let format: PlyHeader['format'] | null = null;
  const elements: PlyElement[] = [];
  for (let n = 1; n < lines.length; n++) {
    const words = lines[n]!.trim().split(/\s+/);
    const keyword = words[0]!;
    if (keyword === '' || keyword === 'comment' || keyword === 'obj_info') continue;
    if (keyword === 'format') {
      if (words[1] !== 'ascii' && words[1] !== 'binary_little_endian' && words[1] !== 'binary_big_endian') {
        throw damaged(`its format “${clip(words[1] ?? '')}” is not ascii, binary_little_endian or binary_big_endian`);
      }
      format = words[1];
    } else if (keyword === 'element') {
      const number = Number(words[2]);
      if (words.length !== 3 || !Number.isSafeInteger(number) || number < 0) throw damaged(`header line ${n + 1} is not “element name count”`);
      elements.push({ name: words[1]!, count: number, properties: [] });
    } else if (keyword === 'property') {
      const element = elements[elements.length - 1];
      if (element === undefined) throw damaged(`header line ${n + 1} gives a property before any element`);
      if (words[1] === 'list') {
        const countType = TYPES[words[2] ?? ''];
        const type = TYPES[words[3] ?? ''];
        if (words.length !== 5 || countType === undefined || type === undefined || countType.startsWith('float')) {
          throw damaged(`header line ${n + 1} is not “property list count-type item-type name”`);
        }
        element.properties.push({ name: words[4]!, type, countType });
      } else {
        const type = TYPES[words[1] ?? ''];
        if (words.length !== 3 || type === undefined) throw damaged(`header line ${n + 1} is not “property type name”`);
        element.properties.push({ name: words[2]!, type });
      }
    } else {
      throw damaged(`header line ${n + 1} (“${clip(lines[n]!.trim())}”) is not a PLY header line`);
    }
  }
  if (format === null) throw damaged('its header has no format line');
  return { format, elements, length };
}

/**
 * What a PLY holds, by its header: a surface (faces: a head), strands (a
 * `strand` element, or edges with no faces: a groom), or neither.
 */
export function plyContent(header: PlyHeader): 'surface' | 'strands' | 'points' {
  const has = (name: string) => header.elements.some((e) => e.name === name && e.count > 0);
  if (has('face')) return 'surface';
  if (has('strand') || has('edge')) return 'strands';
  return 'points';
}

/** Per element, the least bytes its rows take: scalars, and list counts with no items (`perValue` of a type: its size in binary, 2 in ASCII). */
export function plyLeastBytes(header: PlyHeader, perValue: (type: PlyScalar) => number): number {
  let total = 0;
  for (const element of header.elements) {
    let row = 0;
    for (const p of element.properties) row += perValue(p.countType ?? p.type);
    total += row * element.count;
  }
  return total;
}

/** One binary value at byte `at` (the caller has checked it is in the view). */
export function readPlyScalar(view: DataView, at: number, type: PlyScalar, little: boolean): number {
  switch (type) {
    case 'int8': return view.getInt8(at);
    case 'uint8': return view.getUint8(at);
    case 'int16': return view.getInt16(at, little);
    case 'uint16': return view.getUint16(at, little);
    case 'int32': return view.getInt32(at, little);
    case 'uint32': return view.getUint32(at, little);
    case 'float32': return view.getFloat32(at, little);
    case 'float64': return view.getFloat64(at, little);
  }
}

/** Cuts a header word short for a message. */
export function clip(token: string): string {
  return token.length > 30 ? `${token.slice(0, 30)}…` : token;
}
