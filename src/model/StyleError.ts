/** Why a style could not be read: where (a path such as `wisps[3].keyStrand[2][1]`, '' for the whole document) and what, in plain English. */
export interface StyleError {
  readonly path: string;
  readonly message: string;
}

/** A path segment: an object key or an array index. */
export type PathKey = string | number;

const IDENTIFIER = /^[A-Za-z_$][A-Za-z0-9_$]*$/;

/** `['wisps', 3, 'keyStrand', 2, 1]` → `wisps[3].keyStrand[2][1]`; odd keys are quoted and cut short. */
export function formatPath(keys: readonly PathKey[]): string {
  let out = '';
  for (const key of keys) {
    if (typeof key === 'number') out += `[${key}]`;
    else if (IDENTIFIER.test(key) && key.length <= 40) out += out === '' ? key : `.${key}`;
    else out += `[${JSON.stringify(key.length > 40 ? `${key.slice(0, 40)}…` : key)}]`;
  }
  return out;
}

/** A short description of a value for a message: `NaN`, `"abc"`, `an array of 3 items`. Never prints big inputs. */
export function describeValue(value: unknown): string {
  if (typeof value === 'number') return Object.is(value, -0) ? '-0' : String(value);
  if (typeof value === 'string') return value.length <= 40 ? JSON.stringify(value) : `a string of ${value.length} characters`;
  if (value === null) return 'null';
  if (value === undefined) return 'nothing';
  if (typeof value === 'boolean' || typeof value === 'bigint') return String(value);
  if (Array.isArray(value)) return `an array of ${value.length} item${value.length === 1 ? '' : 's'}`;
  if (typeof value === 'object') return 'an object';
  return `a ${typeof value}`;
}

export function styleError(path: readonly PathKey[] | string, message: string): { ok: false; error: StyleError } {
  return { ok: false, error: { path: typeof path === 'string' ? path : formatPath(path), message } };
}
