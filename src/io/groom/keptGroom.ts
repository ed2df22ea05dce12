import { isPlainObject } from '../../model/isPlainObject';
import { GROOM_LIMITS } from './Groom';
import { DRAWN_WIDTH_SCALE } from './groomCoverage';
import { GROOM_UNITS, GROOM_UPS, type GroomPlacement, type GroomUnit, type GroomUp } from './groomPlacement';

/**
 * The imported groom as this browser keeps it between visits: the file
 * itself (written once, when it is imported) and how it is shown (written
 * on every change of placement, width or view). Both come back from
 * storage that anything may have written, so both are read as untrusted.
 */
export const KEPT_GROOM_FILE_KEY = 'groom-file';
export const KEPT_GROOM_VIEW_KEY = 'groom-view';

/** Characters of a kept file name at most (a name is shown, never opened). */
const MAX_NAME = 255;
/** |value| at most for a placement's numbers: far beyond any head, short of overflow in the maths after. */
const MAX_PLACEMENT = 1e6;

export interface KeptGroomFile {
  readonly name: string;
  /** The file as it was imported (the browser keeps a Blob on disk, not in the page's memory). */
  readonly blob: Blob;
}

export interface KeptGroomView {
  /** The head it was placed on: on another head it is fitted again. */
  readonly headId: string;
  readonly placement: GroomPlacement;
  readonly widthScale: number;
  readonly widthChosen: boolean;
  readonly styledShown: boolean;
}

export type KeptRead<T> = { readonly ok: true; readonly value: T } | { readonly ok: false; readonly message: string };

const fail = <T>(message: string): KeptRead<T> => ({ ok: false, message });

export function readKeptGroomFile(input: unknown): KeptRead<KeptGroomFile> {
  if (!isPlainObject(input)) return fail('the kept groom file is not a record');
  const { name, blob } = input;
  if (typeof name !== 'string' || name.length === 0 || name.length > MAX_NAME) return fail(`the kept groom file's name must be 1 to ${MAX_NAME} characters`);
  if (!(blob instanceof Blob)) return fail('the kept groom file holds no file');
  if (blob.size > GROOM_LIMITS.fileBytes) return fail('the kept groom file is larger than the studio reads');
  return { ok: true, value: { name, blob } };
}

export function readKeptGroomView(input: unknown): KeptRead<KeptGroomView> {
  if (!isPlainObject(input)) return fail('the kept groom view is not a record');
  const { headId, placement, widthScale, widthChosen, styledShown } = input;
  if (typeof headId !== 'string' || headId.length === 0 || headId.length > MAX_NAME) return fail('the kept groom view names no head');
  if (typeof widthScale !== 'number' || !(widthScale >= DRAWN_WIDTH_SCALE[0] && widthScale <= DRAWN_WIDTH_SCALE[1])) return fail(`the kept groom's width scale must be ${DRAWN_WIDTH_SCALE[0]} to ${DRAWN_WIDTH_SCALE[1]}`);
  if (typeof widthChosen !== 'boolean' || typeof styledShown !== 'boolean') return fail('the kept groom view has no width choice or style view');
  const read = readPlacement(placement);
  if (!read.ok) return read;
  return { ok: true, value: { headId, placement: read.value, widthScale, widthChosen, styledShown } };
}

function readPlacement(input: unknown): KeptRead<GroomPlacement> {
  if (!isPlainObject(input)) return fail('the kept groom has no placement');
  const { scale, offset, up, turn, unit, frame } = input;
  const finite = (v: unknown): v is number => typeof v === 'number' && Number.isFinite(v) && Math.abs(v) <= MAX_PLACEMENT;
  if (!finite(scale) || !(scale > 0)) return fail('the kept groom’s scale must be a positive number');
  if (!Array.isArray(offset) || offset.length !== 3 || !offset.every(finite)) return fail('the kept groom’s offset must be three numbers');
  if (typeof up !== 'string' || !(GROOM_UPS as readonly string[]).includes(up)) return fail(`the kept groom’s up axis must be one of ${GROOM_UPS.join(', ')}`);
  if (!finite(turn)) return fail('the kept groom’s turn must be a number');
  if (typeof unit !== 'string' || !(unit === 'fitted' || Object.hasOwn(GROOM_UNITS, unit))) return fail('the kept groom’s unit is not one the studio knows');
  if (frame !== undefined && (!Array.isArray(frame) || frame.length !== 16 || !frame.every(finite))) return fail('the kept groom’s frame must be sixteen numbers');
  const placement: GroomPlacement = {
    scale,
    offset: [offset[0], offset[1], offset[2]],
    up: up as GroomUp,
    turn,
    unit: unit as GroomUnit | 'fitted',
    ...(frame !== undefined ? { frame: [...(frame as number[])] } : {}),
  };
  return { ok: true, value: placement };
}
