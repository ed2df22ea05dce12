import { HEAD_FILE_LIMITS } from './headFileLimits';
import type { RawMesh } from '../../geometry/mesh/rawMesh';
import { crc32 } from '../crc32';
import { adjustIdSuffix, checkedAdjust, UNADJUSTED, type HeadAdjust } from '../../geometry/head/headAdjust';
import { SIGNED_AXES, TURNS, UPRIGHT, type HeadOrientation } from '../../geometry/head/headOrientation';

/** An imported head as kept in the browser: the mesh as read, and the scalp painted on it. */
export interface HeadRecord {
  readonly format: 'hair-studio-head';
  readonly version: 1;
  /** The head's id, as styles name it (derived from the mesh: the same file is the same head). */
  readonly id: string;
  /** The file it came from, for people. */
  readonly name: string;
  readonly positions: Float32Array;
  readonly indices: Uint32Array;
  /** 1 per scalp triangle of the built head (its numbering), or null: the guessed scalp. */
  readonly scalp: Uint8Array | null;
  /** How the file's axes are stood up (absent in heads kept before there was a choice: upright, as they were built). */
  readonly orientation?: HeadOrientation;
  /** A person's correction to its placement (absent: as placed from its shape). */
  readonly adjust?: HeadAdjust;
}

/** Ids of imported heads start so: the mannequin's never does. */
export const IMPORTED_HEAD_PREFIX = 'imported-';

/** The storage key of a head record. */
export function headRecordKey(id: string): string {
  return `head:${id}`;
}

/**
 * The id of a mesh stood up so: its name would collide, its content does
 * not (a CRC-32 over positions and indices). Upright (y up, no turn), the
 * id is the mesh's alone, as before there was a choice; another
 * orientation builds another head, whose triangles styles cannot share, so
 * it is named in the id.
 */
export function importedHeadId(raw: RawMesh, orientation: HeadOrientation = UPRIGHT, adjust: HeadAdjust = UNADJUSTED): string {
  const turned = orientation.up === UPRIGHT.up && orientation.turn === UPRIGHT.turn ? '' : `-${orientation.up === '+y' ? 'y' : orientation.up.replace('+', 'p').replace('-', 'n')}${orientation.turn}`;
  return `${meshId(raw)}${turned}${adjustIdSuffix(adjust)}`;
}

function meshId(raw: RawMesh): string {
  const bytes = new Uint8Array(raw.positions.byteLength + raw.indices.byteLength);
  bytes.set(new Uint8Array(raw.positions.buffer, raw.positions.byteOffset, raw.positions.byteLength));
  bytes.set(new Uint8Array(raw.indices.buffer, raw.indices.byteOffset, raw.indices.byteLength), raw.positions.byteLength);
  return `${IMPORTED_HEAD_PREFIX}${crc32(bytes).toString(16).padStart(8, '0')}`;
}

/**
 * Reads a stored head record back, checking everything (it is saved state,
 * so outside input): a record, or the reason it is not one.
 */
export function readHeadRecord(value: unknown): { ok: true; record: HeadRecord } | { ok: false; message: string } {
  const fail = (why: string) => ({ ok: false as const, message: `The imported head kept in this browser cannot be used: ${why}.` });
  if (typeof value !== 'object' || value === null) return fail('it is not a record');
  const r = value as Record<string, unknown>;
  if (r['format'] !== 'hair-studio-head' || r['version'] !== 1) return fail('it is not a head record this studio reads');
  if (typeof r['id'] !== 'string' || !r['id'].startsWith(IMPORTED_HEAD_PREFIX) || r['id'].length > 64) return fail('its id is not an imported head’s');
  if (typeof r['name'] !== 'string' || r['name'].length > 300) return fail('its name is not text');
  const { positions, indices, scalp } = r;
  if (!(positions instanceof Float32Array) || positions.length % 3 !== 0 || positions.length / 3 > HEAD_FILE_LIMITS.vertices) return fail('its vertices are not a list of points');
  if (!(indices instanceof Uint32Array) || indices.length % 3 !== 0 || indices.length / 3 > HEAD_FILE_LIMITS.triangles) return fail('its triangles are not a list of corners');
  for (let i = 0; i < positions.length; i++) if (!Number.isFinite(positions[i]!)) return fail(`vertex ${Math.floor(i / 3)} is not a point`);
  const vertices = positions.length / 3;
  for (let i = 0; i < indices.length; i++) if (indices[i]! >= vertices) return fail(`triangle ${Math.floor(i / 3)} names a vertex it does not have`);
  if (scalp !== null && (!(scalp instanceof Uint8Array) || scalp.length > HEAD_FILE_LIMITS.triangles || scalp.some((v) => v > 1))) return fail('its scalp is not a mask of triangles');
  let orientation: HeadOrientation | undefined;
  if (r['orientation'] !== undefined) {
    const o = r['orientation'] as Record<string, unknown> | null;
    if (typeof o !== 'object' || o === null || !SIGNED_AXES.includes(o['up'] as HeadOrientation['up']) || !TURNS.includes(o['turn'] as HeadOrientation['turn'])) return fail('its orientation is not an up axis and a turn');
    orientation = { up: o['up'] as HeadOrientation['up'], turn: o['turn'] as HeadOrientation['turn'] };
  }
  let adjust: HeadAdjust | undefined;
  if (r['adjust'] !== undefined) {
    const a = r['adjust'] as Record<string, unknown> | null;
    const checked = typeof a === 'object' && a !== null ? checkedAdjust({ size: a['size'], raise: a['raise'], forward: a['forward'] }) : null;
    if (!checked || checked.size !== a!['size'] || checked.raise !== a!['raise'] || checked.forward !== a!['forward']) return fail('its size and shift are not numbers within their limits');
    adjust = checked;
  }
  if (importedHeadId({ positions, indices }, orientation, adjust) !== r['id']) return fail('its mesh does not match its id (it was changed)');
  return {
    ok: true,
    record: { format: 'hair-studio-head', version: 1, id: r['id'], name: r['name'], positions, indices, scalp: scalp as Uint8Array | null, ...(orientation ? { orientation } : {}), ...(adjust ? { adjust } : {}) },
  };
}
