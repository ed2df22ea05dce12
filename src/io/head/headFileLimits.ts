/**
 * Sizes a head mesh file may have, checked before it is read: a file past
 * them is refused with a message before anything large is allocated. The
 * largest allowed mesh still builds a head in seconds (see importedHead).
 */
export const HEAD_FILE_LIMITS = Object.freeze({
  /** Bytes of the file (a 1,000,000-triangle binary mesh is about 20–40 MB). */
  fileBytes: 64 * 1024 * 1024,
  /** Vertices in the file, all meshes together, before coincident ones are joined. */
  vertices: 500_000,
  /** Triangles after polygons are split, all meshes together. */
  triangles: 1_000_000,
  /** Fewest triangles a head can have (a tetrahedron). */
  minTriangles: 4,
});
