import type { HeadMesh } from '../geometry/head/HeadMesh';
import type { HeadAdjust } from '../geometry/head/headAdjust';
import { detectHeadOrientation, type HeadOrientation } from '../geometry/head/headOrientation';
import { buildImportedHead, type ImportReport } from '../geometry/head/importedHead';
import { importedHeadId, type HeadRecord } from '../io/head/headRecord';
import { readHeadFile } from '../io/head/readHeadFile';

export { HeadFileError } from '../geometry/head/HeadFileError';

/**
 * Reading and building imported heads: the mesh readers and the head
 * builder, loaded when a head is imported or a kept one is opened, not with
 * the studio.
 */

/** Builds an imported head from its record (the same record gives the same head, triangle for triangle). */
export function buildFromRecord(record: HeadRecord): { head: HeadMesh; report: ImportReport } {
  return buildImportedHead(
    { positions: record.positions, indices: record.indices },
    { id: record.id, ...(record.scalp ? { scalpMask: record.scalp } : {}), ...(record.orientation ? { orientation: record.orientation } : {}), ...(record.adjust ? { adjust: record.adjust } : {}) },
  );
}

/** Reads and builds a head from a mesh file, stood up as its shape says; throws a HeadFileError with a message for people. */
export async function importHeadFile(file: File): Promise<{ record: HeadRecord; head: HeadMesh; report: ImportReport }> {
  const bytes = new Uint8Array(await file.arrayBuffer());
  const raw = await readHeadFile(bytes, file.name);
  const orientation = detectHeadOrientation(raw.positions, raw.indices);
  const record: HeadRecord = { format: 'hair-studio-head', version: 1, id: importedHeadId(raw, orientation), name: file.name.slice(0, 300), positions: raw.positions, indices: raw.indices, scalp: null, orientation };
  const built = buildFromRecord(record);
  return { record, ...built };
}

/** The same mesh stood up another way: another head (its own id), with the scalp guessed again, since its triangles are numbered anew. */
export function reorientedHead(record: HeadRecord, orientation: HeadOrientation): { record: HeadRecord; head: HeadMesh; report: ImportReport } {
  const next: HeadRecord = { ...record, id: importedHeadId(record, orientation, record.adjust), scalp: null, orientation };
  return { record: next, ...buildFromRecord(next) };
}

/**
 * The same mesh at another size or shifted: another head (its own id). The
 * triangles keep their numbers (they are numbered along the head's shape,
 * which a similarity keeps), so the painted scalp stays where it was.
 */
export function adjustedHead(record: HeadRecord, adjust: HeadAdjust): { record: HeadRecord; head: HeadMesh; report: ImportReport } {
  const next: HeadRecord = { ...record, id: importedHeadId(record, record.orientation, adjust), adjust };
  return { record: next, ...buildFromRecord(next) };
}
