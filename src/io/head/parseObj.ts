import { count, HeadFileError } from '../../geometry/head/HeadFileError';
import { checkCounts, coordinateProblem, tooFewTriangles, type RawMesh } from '../../geometry/mesh/rawMesh';

/**
 * Wavefront OBJ: `v` lines and `f` lines, polygons split into fans as
 * three's OBJLoader does; everything else (normals, texture coordinates,
 * groups, materials, lines, points) is skipped. Our own reader rather than
 * OBJLoader: that one unindexes the mesh, warns on the console for every
 * line it does not know, and cannot say which vertex of the file is bad.
 *
 * Two passes over the lines: the first only counts vertices and triangles,
 * so an oversized file is refused before anything is stored.
 */
export function parseObj(text: string): RawMesh {
  let source = text;
  if (source.includes('\r')) source = source.replace(/\r\n?/g, '\n');
  if (source.includes('\\')) source = source.replace(/\\\n/g, ' ');

  let vertexCount = 0;
  let triangleCount = 0;
  forEachLine(source, (line) => {
    const kind = statement(line);
    if (kind === VERTEX) vertexCount++;
    else if (kind === FACE) triangleCount += Math.max(0, tokens(line).length - 3);
  });
  checkCounts(vertexCount, triangleCount);
  if (triangleCount < 4) throw tooFewTriangles(triangleCount);

  const positions = new Float32Array(vertexCount * 3);
  const indices = new Uint32Array(triangleCount * 3);
  let v = 0;
  let t = 0;
  const corners: number[] = [];
  forEachLine(source, (line, lineNumber) => {
    const kind = statement(line);
    if (kind === VERTEX) {
      const parts = tokens(line);
      if (parts.length < 4) {
        throw new HeadFileError(`Vertex ${count(v + 1)} (line ${count(lineNumber)}) has fewer than three coordinates.`);
      }
      for (let k = 0; k < 3; k++) {
        const value = Number(parts[k + 1]);
        const problem = coordinateProblem(value);
        if (problem !== null) throw new HeadFileError(`Vertex ${count(v + 1)} (line ${count(lineNumber)}) has ${problem}.`);
        positions[v * 3 + k] = value;
      }
      v++;
    } else if (kind === FACE) {
      const parts = tokens(line);
      corners.length = 0;
      for (let k = 1; k < parts.length; k++) {
        const part = parts[k]!;
        const slash = part.indexOf('/');
        const number = Number(slash < 0 ? part : part.slice(0, slash));
        if (!Number.isInteger(number) || number === 0) {
          throw new HeadFileError(`The face on line ${count(lineNumber)} has a corner (“${clip(part)}”) that is not a vertex number.`);
        }
        // Negative numbers count back from the last vertex so far; positive ones from the first.
        const index = number > 0 ? number - 1 : v + number;
        if (index < 0 || index >= vertexCount) {
          throw new HeadFileError(
            `The face on line ${count(lineNumber)} refers to vertex ${count(number)}, but the file has ${count(vertexCount)} vertices.`,
          );
        }
        corners.push(index);
      }
      for (let k = 1; k + 1 < corners.length; k++) {
        indices[t * 3] = corners[0]!;
        indices[t * 3 + 1] = corners[k]!;
        indices[t * 3 + 2] = corners[k + 1]!;
        t++;
      }
    }
  });
  return { positions, indices };
}

const VERTEX = 1;
const FACE = 2;
const OTHER = 0;

/** `v` or `f` followed by a space or tab (so `vn`, `vt`, `fo` are other statements). */
function statement(line: string): number {
  let i = 0;
  while (i < line.length && (line.charCodeAt(i) === 32 || line.charCodeAt(i) === 9)) i++;
  const c = line.charCodeAt(i);
  const next = line.charCodeAt(i + 1);
  if (next !== 32 && next !== 9) return OTHER;
  if (c === 118) return VERTEX; // v
  if (c === 102) return FACE; // f
  return OTHER;
}

function tokens(line: string): string[] {
  return line.trim().split(/\s+/);
}

function forEachLine(text: string, visit: (line: string, lineNumber: number) => void): void {
  let start = 0;
  let lineNumber = 1;
  while (start <= text.length) {
    let end = text.indexOf('\n', start);
    if (end < 0) end = text.length;
    visit(text.slice(start, end), lineNumber);
    start = end + 1;
    lineNumber++;
  }
}

/** A token for a message, shortened. */
function clip(token: string): string {
  return token.length > 20 ? `${token.slice(0, 20)}…` : token;
}

/**
 * Whether text looks like an OBJ file: its first statements (comments and
 * blank lines aside) are all OBJ keywords, and there is a vertex among them.
 */
export function looksLikeObj(head: string): boolean {
  const lines = head.split(/\r\n|\r|\n/);
  let seen = 0;
  let vertex = false;
  for (let i = 0; i < lines.length - 1 && seen < 200; i++) {
    const line = lines[i]!.trim();
    if (line === '' || line.startsWith('#')) continue;
    const keyword = line.split(/\s+/, 1)[0]!;
    if (!OBJ_KEYWORDS.has(keyword)) return false;
    if (keyword === 'v') vertex = true;
    seen++;
  }
  return vertex;
}

const OBJ_KEYWORDS = new Set([
  'v', 'vt', 'vn', 'vp', 'f', 'l', 'p', 'o', 'g', 's', 'mg', 'usemtl', 'mtllib', 'cstype', 'deg', 'curv', 'curv2', 'surf', 'parm', 'end',
]);
