import * as v from 'valibot';
import type { HeadMesh } from '../geometry/head/HeadMesh';
import { checkStyleOnHead } from './checkStyleOnHead';
import { deepFreeze } from './deepFreeze';
import { describeIssue } from './describeIssue';
import type { HairStyle } from './HairStyle';
import type { StyleError } from './StyleError';
import { styleSchema } from './styleSchema';

export type StyleResult = { ok: true; style: HairStyle } | { ok: false; error: StyleError };

/**
 * Checks a version-1 style from outside (file, link, autosave, paste) against
 * the loaded head: structure and limits first, then the rules that need the
 * head. Returns the first problem, or a fresh, deep-frozen copy of the style
 * that shares nothing with `input` (so a later change to `input` cannot reach
 * the document). Run migrateToCurrent first for older versions.
 *
 * Hostile input is expected: sizes are checked before arrays are read, only
 * own keys of plain objects count, and anything that throws while being read
 * (a getter, a Proxy) is reported rather than thrown.
 */
export function validateStyle(input: unknown, head: HeadMesh): StyleResult {
  let parsed: v.SafeParseResult<typeof styleSchema>;
  try {
    parsed = v.safeParse(styleSchema, input, { abortEarly: true });
  } catch (error) {
    return { ok: false, error: { path: '', message: `the style could not be read: ${error instanceof Error ? error.message : String(error)}`.slice(0, 300) } };
  }
  if (!parsed.success) return { ok: false, error: describeIssue(parsed.issues[0]) };
  // Assigning the schema's output to HairStyle is the compile-time check that the two agree.
  const style: HairStyle = parsed.output;
  const error = checkStyleOnHead(style, head);
  if (error) return { ok: false, error };
  return { ok: true, style: deepFreeze(style) };
}
