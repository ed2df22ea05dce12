import { count, HeadFileError } from '../../geometry/head/HeadFileError';
import { HEAD_FILE_LIMITS } from './headFileLimits';
import { clip, plyContent, PLY_SIZE, plyLeastBytes, readPlyHeader, readPlyScalar, type PlyElement, type PlyHeader, type PlyProperty, type PlyScalar } from '../ply/plyHeader';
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

function damaged(detail: string): HeadFileError {
  return new HeadFileError(`The PLY file is damaged: ${detail}.`);
}

function readHeader(bytes: Uint8Array): PlyHeader {
  const header = readPlyHeader(bytes, damaged);
  if (plyContent(header) === 'strands') throw new HeadFileError('The PLY file holds hair strands, not a surface: it is a groom, and Import (or a drop on the studio) shows it as one.');
  const { elements } = header;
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
  return header;
}

function faceList(face: PlyElement): PlyProperty | undefined {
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

function promised(header: PlyHeader): string {
  const vertex = header.elements.find((e) => e.name === 'vertex')!;
  const face = header.elements.find((e) => e.name === 'face')!;
  return `The file ends early: its header promises ${count(vertex.count)} vertices and ${count(face.count)} faces, but the file is too short to hold them.`;
}

function readBinary(header: PlyHeader, body: Uint8Array, little: boolean): RawMesh {
  if (plyLeastBytes(header, (t) => PLY_SIZE[t]) > body.length) throw new HeadFileError(promised(header));
  const view = new DataView(body.buffer, body.byteOffset, body.byteLength);
  const vertex = header.elements.find((e) => e.name === 'vertex')!;
  const face = header.elements.find((e) => e.name === 'face')!;
  const out = new Collector(vertex.count, face.count);
  const axes = ['x', 'y', 'z'];
  let at = 0;
  const read = (type: PlyScalar): number => {
    if (at + PLY_SIZE[type] > view.byteLength) throw new HeadFileError(promised(header));
    const o = at;
    at += PLY_SIZE[type];
    return readPlyScalar(view, o, type, little);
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
          if (at + n * PLY_SIZE[p.type] > view.byteLength) throw new HeadFileError(promised(header));
          at += n * PLY_SIZE[p.type];
        }
      }
    }
  }
  return out.finish();
}

function readAscii(header: PlyHeader, body: Uint8Array): RawMesh {
  // Each value takes at least a digit and a separator.
  if (plyLeastBytes(header, () => 2) > body.length + 1) throw new HeadFileError(promised(header));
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
