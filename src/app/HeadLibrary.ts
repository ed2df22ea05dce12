import type { HeadMesh } from '../geometry/head/HeadMesh';
import type { ImportReport } from '../geometry/head/importedHead';
import { buildMannequinHead } from '../geometry/head/mannequin';
import { headRecordKey, IMPORTED_HEAD_PREFIX, readHeadRecord, type HeadRecord } from '../io/head/headRecord';
import type { LocalStore } from '../io/localStore';
import { sessionHead } from '../io/savedSession';
import { SESSION_KEY } from './Autosaver';

/** A head to style on, with what its import found (null for the mannequin). */
export interface LoadedHead {
  readonly head: HeadMesh;
  readonly record: HeadRecord | null;
  readonly report: ImportReport | null;
  /** Why the head the kept work names could not be loaded (the mannequin stands in), or null. */
  readonly problem: string | null;
}

export const HEAD_FILE_EXTENSIONS = ['.glb', '.gltf', '.obj', '.ply'] as const;

export function isHeadFile(name: string): boolean {
  const lower = name.toLowerCase();
  return HEAD_FILE_EXTENSIONS.some((ext) => lower.endsWith(ext));
}

/**
 * The head the kept work was made on: an imported head kept in this browser,
 * or the mannequin. Where the imported head cannot be read back, the
 * mannequin stands in and `problem` says why (the kept work is then kept
 * aside by its own check, not lost).
 */
export async function headForKeptWork(store: LocalStore): Promise<LoadedHead> {
  const mannequin = (problem: string | null): LoadedHead => ({ head: buildMannequinHead(), record: null, report: null, problem });
  let wanted: { id: string } | null = null;
  try {
    wanted = sessionHead(await store.get(SESSION_KEY));
  } catch {
    return mannequin(null);
  }
  if (!wanted || !wanted.id.startsWith(IMPORTED_HEAD_PREFIX)) return mannequin(null);
  try {
    const read = readHeadRecord(await store.get(headRecordKey(wanted.id)));
    if (!read.ok) return mannequin(read.message);
    const { buildFromRecord } = await import('./headImport');
    const built = buildFromRecord(read.record);
    return { head: built.head, record: read.record, report: built.report, problem: null };
  } catch (error) {
    return mannequin(`The imported head your work was made on could not be built again: ${error instanceof Error ? error.message : String(error)}`);
  }
}

export async function saveHeadRecord(store: LocalStore, record: HeadRecord): Promise<void> {
  await store.put(headRecordKey(record.id), record);
}
