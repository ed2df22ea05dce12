import type * as v from 'valibot';
import { describeValue, formatPath, type PathKey, type StyleError } from './StyleError';

/**
 * Turns valibot's first issue into a StyleError whose message names the
 * field: "wisps[3].keyStrand[2][1] must be a finite number (got NaN)".
 * The schema's messages are the rest of that sentence.
 */
export function describeIssue(issue: v.BaseIssue<unknown>): StyleError {
  const keys: PathKey[] = [];
  for (const item of issue.path ?? []) {
    const key: unknown = item.key;
    keys.push(typeof key === 'number' ? key : String(key));
  }
  const path = formatPath(keys);
  const subject = path === '' ? 'the style' : path;
  // strictObject only reports missing and unknown keys (record() checks the type first):
  // the key is in the path and there is no value worth printing.
  const isKeyIssue = issue.type === 'strict_object';
  // A message that ends in parentheses already says what it found (e.g. "(they hold 600000)").
  const got = isKeyIssue || issue.message.endsWith(')') ? '' : ` (got ${describeValue(issue.input)})`;
  return { path, message: `${subject} ${issue.message}${got}` };
}
