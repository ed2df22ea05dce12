import { clip, PLY_SIZE, plyContent, plyLeastBytes, readPlyHeader, readPlyScalar, type PlyElement, type PlyHeader, type PlyScalar } from '../ply/plyHeader';
import { checkFileSize, GROOM_LIMITS, GroomError, grouped, plural, type Groom } from './Groom';

/**
 * A strand PLY, as CT2Hair and hairutil write it (hapPLY): `vertex` rows of
 * x, y, z (float or double) and, where present, red, green, blue (uchar
 * 0..255 or float 0..1); strand after strand. Which points make which
 * strand comes from the `strand` element's `nsegs` (points = nsegs + 1);
 * a file without it gives its `edge` rows (vertex1, vertex2), and a strand
 * ends where an edge does not go on from the point before. Every other
 * element and property is skipped. ASCII or binary of either byte order.
 *
 * Checked against the limits from the header before anything is read; the
 * strands must use exactly the file's vertices, in order.
 */
export function readStrandPly(bytes: Uint8Array): Groom {
  checkFileSize(bytes, 'strand PLY');
  const header = readPlyHeader(bytes, (detail) => new GroomError('header', `The PLY file is damaged: ${detail}.`));
  const layout = strandLayout(header);
  const body = bytes.subarray(header.length);
  const source = header.format === 'ascii' ? asciiValues(header, body) : binaryValues(header, body, header.format === 'binary_little_endian');
  return readBody(header, layout, source);
}

interface StrandLayout {
  readonly vertex: PlyElement;
  /** Indices into vertex.properties: x, y, z, then red, green, blue or −1. */
  readonly position: readonly [number, number, number];
  readonly colour: readonly [number, number, number] | null;
  /** The strand element and its segment count's index, or null (then the edges say). */
  readonly strands: { element: PlyElement; nsegs: number } | null;
  readonly edges: { element: PlyElement; from: number; to: number } | null;
}

function strandLayout(header: PlyHeader): StrandLayout {
  const content = plyContent(header);
  if (content === 'surface') throw new GroomError('header', 'The PLY file holds a surface (faces), not strands: import it as a head mesh.');
  const vertex = header.elements.find((e) => e.name === 'vertex');
  if (vertex === undefined || vertex.count === 0) throw new GroomError('vertex', 'The PLY file has no vertices, so it holds no strands.');
  const scalar = (element: PlyElement, name: string): number => element.properties.findIndex((p) => p.name === name && p.countType === undefined);
  const position = (['x', 'y', 'z'] as const).map((axis) => {
    const i = scalar(vertex, axis);
    if (i < 0) throw new GroomError(`vertex.${axis}`, `The PLY file's vertices have no ${axis} coordinate.`);
    return i;
  }) as [number, number, number];
  const rgb = (['red', 'green', 'blue'] as const).map((c) => scalar(vertex, c));
  const colour = rgb.every((i) => i >= 0) ? (rgb as [number, number, number]) : null;
  if (vertex.count > GROOM_LIMITS.points) {
    throw new GroomError('point count', `The file has ${plural(vertex.count, 'point')}; the app reads up to ${grouped(GROOM_LIMITS.points)}.`);
  }
  const strandElement = header.elements.find((e) => e.name === 'strand' && e.count > 0);
  let strands: StrandLayout['strands'] = null;
  if (strandElement) {
    const nsegs = strandElement.properties.findIndex((p) => (p.name === 'nsegs' || p.name === 'nsegments' || p.name === 'segments') && p.countType === undefined && !p.type.startsWith('float'));
    if (nsegs < 0) throw new GroomError('strand.nsegs', "The PLY file's strands have no nsegs (segments per strand) count.");
    if (strandElement.count > GROOM_LIMITS.strands) {
      throw new GroomError('strand count', `The file has ${plural(strandElement.count, 'strand')}; the app reads up to ${grouped(GROOM_LIMITS.strands)}.`);
    }
    strands = { element: strandElement, nsegs };
  }
  const edgeElement = header.elements.find((e) => e.name === 'edge' && e.count > 0);
  let edges: StrandLayout['edges'] = null;
  if (!strands) {
    if (!edgeElement) throw new GroomError('strand', 'The PLY file has vertices but neither strands nor edges, so it does not say which points make a strand.');
    const from = scalar(edgeElement, 'vertex1');
    const to = scalar(edgeElement, 'vertex2');
    if (from < 0 || to < 0) throw new GroomError('edge', "The PLY file's edges have no vertex1 and vertex2.");
    edges = { element: edgeElement, from, to };
  }
  return { vertex, position, colour, strands, edges };
}

/** The body's values in order, read as the header types them. */
interface ValueSource {
  next(type: PlyScalar): number;
  /** Skips `n` values of a type. */
  skip(type: PlyScalar, n: number): void;
}

function cutShort(header: PlyHeader): GroomError {
  const counts = header.elements.filter((e) => e.count > 0).map((e) => `${grouped(e.count)} ${e.name} rows`);
  return new GroomError('file size', `The file ends early: its header promises ${counts.join(', ')}, but the file is too short to hold them.`);
}

function binaryValues(header: PlyHeader, body: Uint8Array, little: boolean): ValueSource {
  if (plyLeastBytes(header, (t) => PLY_SIZE[t]) > body.length) throw cutShort(header);
  const view = new DataView(body.buffer, body.byteOffset, body.byteLength);
  let at = 0;
  return {
    next(type) {
      if (at + PLY_SIZE[type] > view.byteLength) throw cutShort(header);
      const value = readPlyScalar(view, at, type, little);
      at += PLY_SIZE[type];
      return value;
    },
    skip(type, n) {
      if (at + n * PLY_SIZE[type] > view.byteLength) throw cutShort(header);
      at += n * PLY_SIZE[type];
    },
  };
}

function asciiValues(header: PlyHeader, body: Uint8Array): ValueSource {
  // Each value takes at least a digit and a separator.
  if (plyLeastBytes(header, () => 2) > body.length + 1) throw cutShort(header);
  const text = new TextDecoder().decode(body);
  let at = 0;
  const token = (): string => {
    while (at < text.length && text.charCodeAt(at) <= 32) at++;
    if (at >= text.length) throw cutShort(header);
    const start = at;
    while (at < text.length && text.charCodeAt(at) > 32) at++;
    return text.slice(start, at);
  };
  return {
    next(type) {
      const word = token();
      const value = Number(word);
      if (Number.isNaN(value)) throw new GroomError('body', `The PLY file is damaged: “${clip(word)}” is not a number (a ${type}).`);
      return value;
    },
    skip(_type, n) {
      for (let k = 0; k < n; k++) token();
    },
  };
}

function readBody(header: PlyHeader, layout: StrandLayout, source: ValueSource): Groom {
  const { vertex, strands, edges } = layout;
  const points = new Float32Array(vertex.count * 3);
  const colours = layout.colour ? new Float32Array(vertex.count * 3) : undefined;
  let segments: Uint32Array | null = null;
  let edgePairs: Int32Array | null = null;
  for (const element of header.elements) {
    const roles = element.properties.map((p, q) => role(layout, element, q) ?? (p.countType !== undefined ? 'list' : 'skip'));
    if (element === strands?.element) segments = new Uint32Array(element.count);
    if (element === edges?.element) edgePairs = new Int32Array(element.count * 2);
    for (let row = 0; row < element.count; row++) {
      for (let q = 0; q < element.properties.length; q++) {
        const p = element.properties[q]!;
        const r = roles[q]!;
        if (p.countType !== undefined) {
          const n = source.next(p.countType);
          if (!Number.isInteger(n) || n < 0) throw new GroomError(`${element.name}[${row}].${p.name}`, `The PLY file is damaged: ${element.name} ${grouped(row)} has a list of ${n} items.`);
          source.skip(p.type, n);
          continue;
        }
        const value = source.next(p.type);
        if (r === 'skip') continue;
        if (typeof r === 'number') {
          // Finite as a float: text may hold a double (1e40) that a float cannot.
          if (!Number.isFinite(Math.fround(value))) {
            throw new GroomError(`points[${row}].${'xyz'[r]}`, `Point ${grouped(row)} has a ${'xyz'[r]} coordinate (${value}) that is not a finite float.`);
          }
          points[row * 3 + r] = value;
        } else if (r === 'red' || r === 'green' || r === 'blue') {
          const c = r === 'red' ? 0 : r === 'green' ? 1 : 2;
          const unit = p.type.startsWith('float') ? value : value / 255;
          colours![row * 3 + c] = Number.isFinite(unit) ? Math.min(1, Math.max(0, unit)) : 0;
        } else if (r === 'nsegs') {
          if (!Number.isInteger(value) || value < 0 || value + 1 > GROOM_LIMITS.hairPointsPerStrand) {
            throw new GroomError(`strands[${row}].nsegs`, `Strand ${grouped(row)} says it has ${value} segments: the file is damaged.`);
          }
          segments![row] = value;
        } else {
          if (!Number.isInteger(value) || value < 0 || value >= vertex.count) {
            throw new GroomError(`edge[${row}]`, `Edge ${grouped(row)} refers to point ${value}, but the file has ${grouped(vertex.count)} vertices.`);
          }
          edgePairs![row * 2 + (r === 'from' ? 0 : 1)] = value;
        }
      }
    }
  }
  const firstPoint = segments ? strandsFromSegments(segments, vertex.count) : strandsFromEdges(edgePairs!, vertex.count);
  return keepHair({ format: 'ply', strandCount: firstPoint.length - 1, firstPoint, points, ...(colours ? { colours } : {}) });
}

type Role = number | 'red' | 'green' | 'blue' | 'nsegs' | 'from' | 'to';

function role(layout: StrandLayout, element: PlyElement, q: number): Role | null {
  if (element === layout.vertex) {
    const axis = layout.position.indexOf(q);
    if (axis >= 0) return axis;
    const c = layout.colour?.indexOf(q) ?? -1;
    return c >= 0 ? (['red', 'green', 'blue'] as const)[c]! : null;
  }
  if (element === layout.strands?.element && q === layout.strands.nsegs) return 'nsegs';
  if (element === layout.edges?.element) return q === layout.edges.from ? 'from' : q === layout.edges.to ? 'to' : null;
  return null;
}

/** Strand i has segments[i] + 1 points, strand after strand: they must use every vertex exactly. */
function strandsFromSegments(segments: Uint32Array, vertices: number): Uint32Array {
  const firstPoint = new Uint32Array(segments.length + 1);
  for (let s = 0; s < segments.length; s++) {
    firstPoint[s + 1] = firstPoint[s]! + segments[s]! + 1;
    if (firstPoint[s + 1]! > vertices) {
      throw new GroomError('strand', `The strands need more points than the file's ${grouped(vertices)} vertices: strand ${grouped(s)} runs past the last one. The file is damaged.`);
    }
  }
  const used = firstPoint[segments.length]!;
  if (used !== vertices) throw new GroomError('strand', `The strands use ${plural(used, 'point')} of the file's ${grouped(vertices)}: its strand and vertex counts disagree.`);
  return firstPoint;
}

/** Strands as runs of edges each going on from the point before (v, v + 1); every vertex must lie on one. */
function strandsFromEdges(pairs: Int32Array, vertices: number): Uint32Array {
  const starts: number[] = [0];
  let expected = 0;
  for (let e = 0; e < pairs.length / 2; e++) {
    const a = pairs[e * 2]!;
    const b = pairs[e * 2 + 1]!;
    if (b !== a + 1 || a < expected) {
      throw new GroomError(`edge[${e}]`, `Edge ${grouped(e)} joins points ${a} and ${b}; a strand's edges join each point to the next, strand after strand.`);
    }
    if (a !== expected) {
      // A new strand: it starts at a, and the points since the last end (single points) are strands of their own.
      for (let p = expected + 1; p <= a; p++) starts.push(p);
    }
    expected = b;
  }
  for (let p = expected + 1; p < vertices; p++) starts.push(p);
  if (starts.length > GROOM_LIMITS.strands + 1) throw new GroomError('strand count', `The file has more than ${grouped(GROOM_LIMITS.strands)} strands; the app reads up to that many.`);
  starts.push(vertices);
  return Uint32Array.from(starts);
}

/** Leaves out strands of fewer than 2 points (no hair), as the .data reader does. */
function keepHair(groom: Groom): Groom {
  const { firstPoint, points, colours } = groom;
  let kept = 0;
  for (let s = 0; s < groom.strandCount; s++) if (firstPoint[s + 1]! - firstPoint[s]! >= 2) kept++;
  if (kept === 0) throw new GroomError('strand count', 'The file holds no strands of hair: every strand has fewer than 2 points.');
  if (kept === groom.strandCount) return groom;
  const keptFirst = new Uint32Array(kept + 1);
  let total = 0;
  for (let s = 0, k = 0; s < groom.strandCount; s++) {
    const n = firstPoint[s + 1]! - firstPoint[s]!;
    if (n < 2) continue;
    total += n;
    keptFirst[++k] = total;
  }
  const keptPoints = new Float32Array(total * 3);
  const keptColours = colours ? new Float32Array(total * 3) : undefined;
  for (let s = 0, k = 0; s < groom.strandCount; s++) {
    const from = firstPoint[s]!;
    const n = firstPoint[s + 1]! - from;
    if (n < 2) continue;
    keptPoints.set(points.subarray(from * 3, (from + n) * 3), keptFirst[k]! * 3);
    keptColours?.set(colours!.subarray(from * 3, (from + n) * 3), keptFirst[k]! * 3);
    k++;
  }
  return { format: 'ply', strandCount: kept, firstPoint: keptFirst, points: keptPoints, ...(keptColours ? { colours: keptColours } : {}) };
}
