import { MESH_LIMITS } from '../../geometry/mesh/rawMesh';

/**
 * Sizes a head mesh file may have, checked before it is read: a file past
 * them is refused with a message before anything large is allocated. The
 * largest allowed mesh still builds a head in seconds (see importedHead).
 */
export const HEAD_FILE_LIMITS = Object.freeze({
  /** Bytes of the file (a 1,000,000-triangle binary mesh is about 20–40 MB). */
  fileBytes: 64 * 1024 * 1024,
  ...MESH_LIMITS,
});
