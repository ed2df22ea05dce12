import { count, HeadFileError } from '../head/HeadFileError';

/**
 * The largest and smallest meshes a head can be made of. The largest still
 * builds a head in seconds (see importedHead); the file readers check them
 * before they allocate anything.
 */
export const MESH_LIMITS = Object.freeze({
  /** Vertices in the file, all meshes together, before coincident ones are joined. */
  vertices: 500_000,
  /** Triangles after polygons are split, all meshes together. */
  triangles: 1_000_000,
  /** Fewest triangles a head can have (a tetrahedron). */
  minTriangles: 4,
});

/** Triangles as read from a file: every mesh of it merged, in the file's units and frame. */
export interface RawMesh {
  /** xyz per vertex, finite. */
  readonly positions: Float32Array;
  /** Three vertex indices per triangle, each < positions.length / 3. */
  readonly indices: Uint32Array;
}

export function tooManyVertices(n: number): HeadFileError {
  return new HeadFileError(`The mesh has ${count(n)} vertices; the studio takes at most ${count(MESH_LIMITS.vertices)}.`);
}

export function tooManyTriangles(n: number, exact = true): HeadFileError {
  const has = exact ? count(n) : `more than ${count(n)}`;
  return new HeadFileError(`The mesh has ${has} triangles; the studio takes at most ${count(MESH_LIMITS.triangles)}.`);
}

export function tooFewTriangles(n: number): HeadFileError {
  if (n === 0) return new HeadFileError('The file has no triangles: a head needs a surface, not only points or lines.');
  return new HeadFileError(
    `The mesh has only ${count(n)} triangle${n === 1 ? '' : 's'}; a head needs at least ${MESH_LIMITS.minTriangles}.`,
  );
}

/** Throws unless `vertices` and `triangles` (counted before reading) are within the limits. */
export function checkCounts(vertices: number, triangles: number): void {
  if (vertices > MESH_LIMITS.vertices) throw tooManyVertices(vertices);
  if (triangles > MESH_LIMITS.triangles) throw tooManyTriangles(triangles);
}

/**
 * What is wrong with a coordinate once stored as a float32, or null if
 * nothing: NaN, ±Infinity and numbers past float32's range (3.4e38) are
 * all refused.
 */
export function coordinateProblem(value: number): string | null {
  if (Number.isNaN(value)) return 'a coordinate that is not a number';
  if (!Number.isFinite(value)) return 'an infinite coordinate';
  if (!Number.isFinite(Math.fround(value))) return `a coordinate too large to use (${value})`;
  return null;
}

/**
 * Checks what every reader must hand on: whole triangles, within the
 * limits, enough of them, finite coordinates and indices in range. The
 * readers check the same as they read, with messages that name the place
 * in the file; this is the last word.
 */
export function checkRawMesh(mesh: RawMesh): RawMesh {
  const { positions, indices } = mesh;
  if (positions.length % 3 !== 0 || indices.length % 3 !== 0) throw new HeadFileError('The mesh has a partial vertex or triangle.');
  const vertices = positions.length / 3;
  const triangles = indices.length / 3;
  checkCounts(vertices, triangles);
  if (triangles < MESH_LIMITS.minTriangles) throw tooFewTriangles(triangles);
  for (let i = 0; i < positions.length; i++) {
    if (!Number.isFinite(positions[i]!)) {
      throw new HeadFileError(`Vertex ${count(Math.floor(i / 3))} has ${coordinateProblem(positions[i]!) ?? 'a bad coordinate'}.`);
    }
  }
  for (let i = 0; i < indices.length; i++) {
    if (indices[i]! >= vertices) {
      throw new HeadFileError(
        `Triangle ${count(Math.floor(i / 3))} refers to vertex ${count(indices[i]!)}, but the mesh has only ${count(vertices)} vertices.`,
      );
    }
  }
  return mesh;
}
