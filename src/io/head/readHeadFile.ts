import { count, HeadFileError } from '../../geometry/head/HeadFileError';
import { HEAD_FILE_LIMITS } from './headFileLimits';
import { parseGlb, parseGltfJson } from './parseGltf';
import { looksLikeObj, parseObj } from './parseObj';
import { parsePly } from './parsePly';
import { checkRawMesh, type RawMesh } from '../../geometry/mesh/rawMesh';

export { HeadFileError } from '../../geometry/head/HeadFileError';
export { HEAD_FILE_LIMITS } from './headFileLimits';
export type { RawMesh } from '../../geometry/mesh/rawMesh';

export type HeadFileFormat = 'glb' | 'gltf' | 'obj' | 'ply';

const NOT_A_MESH = 'This file is not a GLB, glTF, OBJ or PLY mesh.';

/**
 * Which format `bytes` hold: by their first bytes (GLB's magic, PLY's
 * "ply" line, glTF's opening brace, OBJ's statements), then by the name's
 * extension for text that starts oddly; null if neither.
 */
export function headFileFormat(bytes: Uint8Array, fileName: string): HeadFileFormat | null {
  if (bytes.length >= 4 && bytes[0] === 0x67 && bytes[1] === 0x6c && bytes[2] === 0x54 && bytes[3] === 0x46) return 'glb';
  if (bytes.length >= 4 && bytes[0] === 0x70 && bytes[1] === 0x6c && bytes[2] === 0x79 && (bytes[3] === 0x0a || bytes[3] === 0x0d)) {
    return 'ply';
  }
  // Text formats: no NUL byte near the start.
  const head = bytes.subarray(0, 64 * 1024);
  if (head.includes(0)) return null;
  let text = new TextDecoder().decode(head);
  if (text.charCodeAt(0) === 0xfeff) text = text.slice(1);
  const start = text.trimStart();
  if (start.startsWith('{')) return 'gltf';
  // A cut-off last line is left out (it may be half a statement).
  if (looksLikeObj(bytes.length > head.length ? text : `${text}\n`)) return 'obj';
  if (/\.obj$/i.test(fileName)) return 'obj';
  return null;
}

/**
 * Reads a head mesh file (GLB, glTF with embedded buffers, OBJ, PLY ASCII
 * or binary) into one triangle mesh: all its meshes merged, in the file's
 * own units and frame (buildImportedHead places and scales it). Refuses,
 * with a HeadFileError whose message says what is wrong, a file over the
 * limits (HEAD_FILE_LIMITS: checked from sizes and counts before anything
 * large is read), of no known format, damaged, with fewer than 4 triangles,
 * a coordinate that is not a finite number or an index past the vertices.
 *
 * `fileName` is only a hint, for OBJ text that does not start like OBJ.
 */
export async function readHeadFile(bytes: Uint8Array, fileName: string): Promise<RawMesh> {
  if (bytes.length > HEAD_FILE_LIMITS.fileBytes) {
    // Rounded up, so a file just over the limit does not read as the limit.
    const mb = (Math.ceil((bytes.length / (1024 * 1024)) * 10) / 10).toFixed(1);
    throw new HeadFileError(`The file is ${mb} MB; the studio takes head meshes of at most ${count(HEAD_FILE_LIMITS.fileBytes / (1024 * 1024))} MB.`);
  }
  if (bytes.length === 0) throw new HeadFileError('The file is empty.');
  const format = headFileFormat(bytes, fileName);
  let mesh: RawMesh;
  switch (format) {
    case 'glb':
      mesh = parseGlb(bytes);
      break;
    case 'gltf':
      mesh = parseGltfJson(new TextDecoder().decode(bytes));
      break;
    case 'obj':
      mesh = parseObj(new TextDecoder().decode(bytes));
      break;
    case 'ply':
      mesh = parsePly(bytes);
      break;
    case null:
      throw new HeadFileError(NOT_A_MESH);
  }
  return checkRawMesh(mesh);
}
