/*
 * Small settings kept in localStorage (render choices, brush and Fill
 * sizes): read as a bounded JSON object, written without ever failing the
 * caller. Storage can be missing, disabled, full or hold anything at all.
 */

export type PreferenceReader = Pick<Storage, 'getItem'>;
export type PreferenceWriter = Pick<Storage, 'setItem'>;

/** The page's localStorage, or null where the browser has none or refuses it. */
export function safeStorage(): Storage | null {
  try {
    return typeof localStorage === 'undefined' ? null : localStorage;
  } catch {
    return null;
  }
}

/** The JSON object stored under `key`, or null: nothing there, over `maxLength` characters, not JSON, or not an object. */
export function readPreferenceObject(storage: PreferenceReader | null, key: string, maxLength: number): Record<string, unknown> | null {
  let raw: unknown;
  try {
    const text = storage?.getItem(key);
    if (!text || text.length > maxLength) return null;
    raw = JSON.parse(text);
  } catch {
    return null;
  }
  return typeof raw === 'object' && raw !== null && !Array.isArray(raw) ? (raw as Record<string, unknown>) : null;
}

/** Stores `text` under `key`; a full or disabled storage just does not remember. */
export function writePreference(storage: PreferenceWriter | null, key: string, text: string): void {
  try {
    storage?.setItem(key, text);
  } catch {
    // Storage full or disabled: the setting simply is not remembered.
  }
}

/** `v` where it is a finite number within [min, max], else undefined. */
export function numberWithin(v: unknown, min: number, max: number): number | undefined {
  return typeof v === 'number' && Number.isFinite(v) && v >= min && v <= max ? v : undefined;
}
