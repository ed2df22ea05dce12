import type { HeadMesh } from '../geometry/head/HeadMesh';
import type { HairStyle } from '../model/HairStyle';
import { migrateToCurrent } from '../model/migrations';
import { validateStyle, type StyleResult } from '../model/validateStyle';
import { IO_LIMITS } from './ioLimits';

/** A style read from outside, or why it could not be: `error.message` is shown to the person as it is. */
export type ReadResult = StyleResult;

/** Brings a raw document of any released version up to date and validates it on `head`. */
export function checkRawStyle(raw: unknown, head: HeadMesh): ReadResult {
  const migrated = migrateToCurrent(raw);
  if (!migrated.ok) return migrated;
  return validateStyle(migrated.doc, head);
}

function failure(message: string): ReadResult {
  return { ok: false, error: { path: '', message } };
}

/** A style from the text of a `.json` file or from pasted text: size, JSON, version, then the validator. */
export function readStyleText(text: string, head: HeadMesh, source = 'The text'): ReadResult {
  if (typeof text !== 'string') return failure(`${source} is not text.`);
  // Each UTF-16 unit is at least one byte in the file, so this is checked before parsing.
  if (text.length > IO_LIMITS.styleFileBytes) return failure(`${source} is larger than ${IO_LIMITS.styleFileBytes / 1048576} MB, more than any style holds.`);
  const trimmed = text.trimStart();
  if (trimmed === '') return failure(`${source} is empty.`);
  if (!trimmed.startsWith('{')) return failure(`${source} is not a hair style: a style is a JSON object, starting with "{".`);
  let raw: unknown;
  try {
    raw = JSON.parse(text);
  } catch (error) {
    const detail = error instanceof Error ? error.message : String(error);
    return failure(`${source} is not valid JSON (${detail.slice(0, 160)}).`);
  }
  const checked = checkRawStyle(raw, head);
  if (!checked.ok) {
    const { path, message } = checked.error;
    return { ok: false, error: { path, message: `${source} is not a style the studio can open: ${message}` } };
  }
  return checked;
}

/** A `.json` file picked or dropped: its size is checked before it is read. */
export async function readStyleFile(file: Blob & { readonly name?: string }, head: HeadMesh): Promise<ReadResult> {
  const source = file.name ? `“${file.name.slice(0, 80)}”` : 'The file';
  if (file.size > IO_LIMITS.styleFileBytes) return failure(`${source} is ${(file.size / 1048576).toFixed(1)} MB, larger than the ${IO_LIMITS.styleFileBytes / 1048576} MB a style may be.`);
  let text: string;
  try {
    text = await file.text();
  } catch (error) {
    return failure(`${source} could not be read (${error instanceof Error ? error.message : String(error)}).`);
  }
  return readStyleText(text, head, source);
}

/** The document as the text of a `.json` file. */
export function styleToText(style: HairStyle): string {
  return `${JSON.stringify(style)}\n`;
}

/** A file name for the style: its name in safe characters, or "hair-style". */
export function styleFileName(style: HairStyle): string {
  const base = style.name
    .normalize('NFKD')
    .replace(/[^A-Za-z0-9 _-]+/g, '')
    .trim()
    .replace(/\s+/g, '-')
    .toLowerCase()
    .slice(0, 60);
  return `${base || 'hair-style'}.json`;
}
