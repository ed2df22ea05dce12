import type { HeadMesh } from '../geometry/head/HeadMesh';
import type { HairStyle } from '../model/HairStyle';
import { readStyleText } from './readStyle';

/** A built-in style, as listed in public/styles/index.json. */
export interface PresetEntry {
  readonly id: string;
  readonly name: string;
  readonly file: string;
  /** URL of its picture in the gallery, or '' when it has none. */
  readonly thumbnail: string;
}

/** Built-in styles are our own files, but still read with a size limit and validated. */
const MAX_PRESET_BYTES = 8 * 1024 * 1024;

async function fetchText(url: URL): Promise<string> {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`${url.pathname} could not be loaded (HTTP ${response.status})`);
  const length = Number(response.headers.get('content-length') ?? 0);
  if (length > MAX_PRESET_BYTES) throw new Error(`${url.pathname} is larger than ${MAX_PRESET_BYTES} bytes`);
  const text = await response.text();
  if (text.length > MAX_PRESET_BYTES) throw new Error(`${url.pathname} is larger than ${MAX_PRESET_BYTES} bytes`);
  return text;
}

function stylesFolder(): URL {
  return new URL('styles/', document.baseURI);
}

/** The list of built-in styles. */
export async function loadPresetIndex(): Promise<PresetEntry[]> {
  const parsed: unknown = JSON.parse(await fetchText(new URL('index.json', stylesFolder())));
  if (!Array.isArray(parsed)) throw new Error('styles/index.json is not a list');
  return parsed
    .filter(
      (entry): entry is Omit<PresetEntry, 'thumbnail'> & { thumbnail?: unknown } =>
        typeof entry === 'object' && entry !== null && typeof entry.id === 'string' && typeof entry.name === 'string' &&
        typeof entry.file === 'string' && /^[a-z0-9-]+\.json$/.test(entry.file),
    )
    .map((entry) => ({
      id: entry.id,
      name: entry.name,
      file: entry.file,
      thumbnail: typeof entry.thumbnail === 'string' && /^thumbs\/[a-z0-9-]+\.(png|webp|jpg)$/.test(entry.thumbnail) ? new URL(entry.thumbnail, stylesFolder()).href : '',
    }));
}

/** Loads one built-in style for `head`, read like any style file (size, JSON, version, validator). */
export async function loadPreset(entry: PresetEntry, head: HeadMesh): Promise<HairStyle> {
  const result = readStyleText(await fetchText(new URL(entry.file, stylesFolder())), head, entry.file);
  if (!result.ok) throw new Error(result.error.message);
  return result.style;
}
