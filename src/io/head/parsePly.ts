import { count, HeadFileError } from '../../geometry/head/HeadFileError';
import { HEAD_FILE_LIMITS } from './headFileLimits';
import { coordinateProblem, tooFewTriangles, tooManyTriangles, tooManyVertices, type RawMesh } from '../../geometry/mesh/rawMesh';

/**
 * PLY (Stanford), ASCII and binary of either byte order: the `vertex`
 * element's x, y, z and the `face` element's vertex index lists, polygons
 * split into fans; every other element and property is skipped. Our own
 * reader rather than three's PLYLoader, which drops polygons of more than
 * four corners without a word, unindexes meshes with face colours and
 * logs header lines it does not know.
 *
 * The header is read and checked against the limits first; a binary body
 * too short for what the header promises is refused before it is read.
 */
export function parsePly(bytes: Uint8Array): RawMesh {
  const header = readHeader(bytes);
  const body = bytes.subarray(header.length);
  return header.format === 'ascii' ? readAscii(header, body) : readBinary(header, body, header.format === 'binary_little_endian');
}

type ScalarType = 'int8' | 'uint8' | 'int16' | 'uint16' | 'int32' | 'uint32' | 'float32' | 'float64';

interface Property {
  readonly name: string;
  readonly type: ScalarType;
  /** Set for list properties: the type of the count before the items. */
  readonly countType?: ScalarType;
}

interface Element {
  readonly name: string;
  readonly count: number;
  readonly properties: Property[];
}

interface Header {
  readonly format: 'ascii' | 'binary_little_endian' | 'binary_big_endian';
  readonly elements: Element[];
  /** Bytes up to and including the end_header line. */
  readonly length: number;
}

const TYPES: Record<string, ScalarType> = {
  char: 'int8', int8: 'int8', uchar: 'uint8', uint8: 'uint8',
  short: 'int16', int16: 'int16', ushort: 'uint16', uint16: 'uint16',
  int: 'int32', int32: 'int32', uint: 'uint32', uint32: 'uint32',
  float: 'float32', float32: 'float32', double: 'float64', float64: 'float64',
};

const SIZE: Record<ScalarType, number> = { int8: 1, uint8: 1, int16: 2, uint16: 2, int32: 4, uint32: 4, float32: 4, float64: 8 };

/** The header must end within this many bytes (real headers are a few hundred). */
const MAX_HEADER_BYTES = 64 * 1024;

function damaged(detail: string): HeadFileError {
  return new HeadFileError(`The PLY file is damaged: ${detail}.`);
}

function readHeader(bytes: Uint8Array): Header {
  const limit = Math.min(bytes.length, MAX_HEADER_BYTES);
  let text = '';
  for (let i = 0; i < limit; i++) text += String.fromCharCode(bytes[i]!);
  const end = /(^|[\r\n])end_header(\r\n|\r|\n)/.exec(text);
  if (end === null) throw damaged('its header has no end_header line');
  const length = end.index + end[0].length;
  const lines = text.slice(0, end.index + end[1]!.length).split(/\r\n|\r|\n/);
  if (lines[0]!.trim() !== 'ply') throw damaged('it does not start with “ply”');

  let format: Header['format'] | null = null;
  const elements: Element[] = [];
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

  const vertex = elements.find((e) => e.name === 'vertex');
  if (vertex === undefined) throw new HeadFileError('The PLY file has no vertices.');
  for (const axis of ['x', 'y', 'z']) {
    const property = vertex.properties.find((p) => p.name === axis);
    if (property === undefined || property.countType !== undefined) throw new HeadFileError(`The PLY file’s vertices have no ${axis} coordinate.`);
  }
  if (vertex.count > HEAD_FILE_LIMITS.vertices) throw tooManyVertices(vertex.count);
  const face = elements.find((e) => e.name === 'face');
  if (face === undefined || face.count === 0) throw tooFewTriangles(0);
  if (faceList(face) === undefined) throw new HeadFileError('The PLY file’s faces have no vertex_indices list.');
  if (face.count > HEAD_FILE_LIMITS.triangles) {
    throw new HeadFileError(
      `The mesh has ${count(face.count)} faces; the studio takes at most ${count(HEAD_FILE_LIMITS.triangles)} triangles.`,
    );
  }
  return { format, elements, length };
}

function faceList(face: Element): Property | undefined {
  return face.properties.find((p) => p.countType !== undefined && (p.name === 'vertex_indices' || p.name === 'vertex_index'));
}

/** Collects vertices and fan-split faces, checking values as they come. */
class Collector {
  readonly positions: Float32Array;
  private indices: Uint32Array;
  private triangles = 0;
  private readonly corners: number[] = [];

  constructor(
    readonly vertexCount: number,
    faceCount: number,
  ) {
    this.positions = new Float32Array(vertexCount * 3);
    // Most faces are triangles; grown if not.
    this.indices = new Uint32Array(Math.max(4, faceCount) * 3);
  }

  coordinate(vertex: number, axis: number, value: number): void {
    const problem = coordinateProblem(value);
    if (problem !== null) throw new HeadFileError(`Vertex ${count(vertex)} has ${problem}.`);
    this.positions[vertex * 3 + axis] = value;
  }

  corner(face: number, value: number): void {
    if (!Number.isInteger(value)) throw new HeadFileError(`Face ${count(face)} has a corner (${value}) that is not a vertex number.`);
    if (value < 0 || value >= this.vertexCount) {
      throw new HeadFileError(`Face ${count(face)} refers to vertex ${count(value)}, but the file has ${count(this.vertexCount)} vertices.`);
    }
    this.corners.push(value);
  }

  endFace(): void {
    const c = this.corners;
    const added = Math.max(0, c.length - 2);
    if (this.triangles + added > HEAD_FILE_LIMITS.triangles) throw tooManyTriangles(HEAD_FILE_LIMITS.triangles, false);
    if ((this.triangles + added) * 3 > this.indices.length) {
      const grown = new Uint32Array(Math.min(HEAD_FILE_LIMITS.triangles, Math.max(this.triangles + added, this.triangles * 2)) * 3);
      grown.set(this.indices.subarray(0, this.triangles * 3));
      this.indices = grown;
    }
    for (let k = 1; k + 1 < c.length; k++) {
      const o = this.triangles * 3;
      this.indices[o] = c[0]!;
      this.indices[o + 1] = c[k]!;
      this.indices[o + 2] = c[k + 1]!;
      this.triangles++;
    }
    c.length = 0;
  }

  finish(): RawMesh {
    if (this.triangles < HEAD_FILE_LIMITS.minTriangles) throw tooFewTriangles(this.triangles);
    return { positions: this.positions, indices: this.indices.slice(0, this.triangles * 3) };
  }
}

function promised(header: Header): string {
  const vertex = header.elements.find((e) => e.name === 'vertex')!;
  const face = header.elements.find((e) => e.name === 'face')!;
  return `The file ends early: its header promises ${count(vertex.count)} vertices and ${count(face.count)} faces, but the file is too short to hold them.`;
}

/** Per element, the least bytes it takes: scalars, and list counts with no items. */
function leastBytes(header: Header, perValue: (type: ScalarType) => number): number {
  let total = 0;
  for (const element of header.elements) {
    let row = 0;
    for (const p of element.properties) row += perValue(p.countType ?? p.type);
    total += row * element.count;
  }
  return total;
}

function readBinary(header: Header, body: Uint8Array, little: boolean): RawMesh {
  if (leastBytes(header, (t) => SIZE[t]) > body.length) throw new HeadFileError(promised(header));
  const view = new DataView(body.buffer, body.byteOffset, body.byteLength);
  const vertex = header.elements.find((e) => e.name === 'vertex')!;
  const face = header.elements.find((e) => e.name === 'face')!;
  const out = new Collector(vertex.count, face.count);
  const axes = ['x', 'y', 'z'];
  let at = 0;
  const read = (type: ScalarType): number => {
    if (at + SIZE[type] > view.byteLength) throw new HeadFileError(promised(header));
    const o = at;
    at += SIZE[type];
    switch (type) {
      case 'int8': return view.getInt8(o);
      case 'uint8': return view.getUint8(o);
      case 'int16': return view.getInt16(o, little);
      case 'uint16': return view.getUint16(o, little);
      case 'int32': return view.getInt32(o, little);
      case 'uint32': return view.getUint32(o, little);
      case 'float32': return view.getFloat32(o, little);
      case 'float64': return view.getFloat64(o, little);
    }
  };
  for (const element of header.elements) {
    const isVertex = element === vertex;
    const isFace = element === face;
    const indices = isFace ? faceList(face) : undefined;
    const roles = element.properties.map((p) => (isVertex ? axes.indexOf(p.name) : p === indices ? 3 : -1));
    for (let e = 0; e < element.count; e++) {
      for (let q = 0; q < element.properties.length; q++) {
        const p = element.properties[q]!;
        const role = roles[q]!;
        if (p.countType === undefined) {
          const value = read(p.type);
          if (role >= 0 && role < 3) out.coordinate(e, role, value);
          continue;
        }
        const n = read(p.countType);
        if (n < 0) throw damaged(`${element.name} ${count(e)} has a list of ${n} items`);
        if (role === 3) {
          for (let k = 0; k < n; k++) out.corner(e, read(p.type));
          out.endFace();
        } else {
          if (at + n * SIZE[p.type] > view.byteLength) throw new HeadFileError(promised(header));
          at += n * SIZE[p.type];
        }
      }
    }
  }
  return out.finish();
}

function readAscii(header: Header, body: Uint8Array): RawMesh {
  // Each value takes at least a digit and a separator.
  if (leastBytes(header, () => 2) > body.length + 1) throw new HeadFileError(promised(header));
  const text = new TextDecoder().decode(body);
  const vertex = header.elements.find((e) => e.name === 'vertex')!;
  const face = header.elements.find((e) => e.name === 'face')!;
  const out = new Collector(vertex.count, face.count);
  const axes = ['x', 'y', 'z'];
  let at = 0;
  const next = (): number => {
    while (at < text.length && text.charCodeAt(at) <= 32) at++;
    if (at >= text.length) throw new HeadFileError(promised(header));
    const start = at;
    while (at < text.length && text.charCodeAt(at) > 32) at++;
    return Number(text.slice(start, at));
  };
  for (const element of header.elements) {
    const isVertex = element === vertex;
    const indices = element === face ? faceList(face) : undefined;
    const roles = element.properties.map((p) => (isVertex ? axes.indexOf(p.name) : p === indices ? 3 : -1));
    for (let e = 0; e < element.count; e++) {
      for (let q = 0; q < element.properties.length; q++) {
        const p = element.properties[q]!;
        const role = roles[q]!;
        if (p.countType === undefined) {
          const value = next();
          if (role >= 0 && role < 3) out.coordinate(e, role, value);
          continue;
        }
        const n = next();
        if (!Number.isInteger(n) || n < 0) throw damaged(`${element.name} ${count(e)} has a list of “${n}” items`);
        if (role === 3) {
          for (let k = 0; k < n; k++) out.corner(e, next());
          out.endFace();
        } else {
          for (let k = 0; k < n; k++) next();
        }
      }
    }
  }
  return out.finish();
}

function clip(token: string): string {
  return token.length > 30 ? `${token.slice(0, 30)}…` : token;
}
