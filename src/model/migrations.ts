import { CURRENT_SCHEMA_VERSION } from './HairStyle';
import { isPlainObject } from './isPlainObject';
import { LIMITS } from './limits';
import type { StyleError } from './StyleError';

/**
 * One step of the document's history: turns a style of schema version
 * `from` into version `from + 1`. Named after what it changes (e.g.
 * 'RenameColorToColour'). The list is append-only: a released migration is
 * never edited or removed, because files made with it are out there. Add one
 * fixture per past version in tests/model/fixtures and test it loads.
 *
 * `up` gets a plain object it may not mutate and returns a new one; the
 * mechanism sets schemaVersion afterwards, so a migration cannot forget to.
 */
export interface Migration {
  readonly from: number;
  readonly name: string;
  readonly up: (doc: Record<string, unknown>) => Record<string, unknown>;
}

/** Every migration ever released, oldest first. */
export const MIGRATIONS: readonly Migration[] = [
  {
    // Version 2 gives every wisp a modifier stack and the style the stack new wisps start with: both empty, so the hair grows to the bit as before.
    from: 1,
    name: 'AddModifierStacks',
    up: (doc) => ({
      ...doc,
      // Past the wisp limit the validator refuses the list anyway: it is not copied first.
      wisps: Array.isArray(doc['wisps']) && doc['wisps'].length <= LIMITS.wisps ? doc['wisps'].map((w: unknown) => (isPlainObject(w) ? { ...w, modifiers: [] } : w)) : doc['wisps'],
      defaultModifiers: [],
    }),
  },
];

export type MigrationResult = { ok: true; doc: unknown } | { ok: false; error: StyleError };

const fail = (path: string, message: string): MigrationResult => ({ ok: false, error: { path, message } });

/**
 * Brings a raw style (e.g. from JSON.parse) up to CURRENT_SCHEMA_VERSION by
 * applying each migration from its version upward, in order. Checks only the
 * version; validateStyle checks the rest. A current-version document is
 * returned as is. `current` is only for tests of longer histories.
 */
export function migrateToCurrent(raw: unknown, migrations: readonly Migration[] = MIGRATIONS, current: number = CURRENT_SCHEMA_VERSION): MigrationResult {
  try {
    if (!isPlainObject(raw)) return fail('', 'the style must be an object');
    if (!Object.prototype.hasOwnProperty.call(raw, 'schemaVersion')) {
      return fail('schemaVersion', 'schemaVersion is missing: this does not look like a hair style');
    }
    const version = raw['schemaVersion'];
    if (typeof version !== 'number' || !Number.isInteger(version) || version < 0) {
      return fail('schemaVersion', `schemaVersion must be a whole number from 0 up (got ${typeof version === 'number' ? String(version) : typeof version})`);
    }
    if (version > current) {
      return fail(
        'schemaVersion',
        `schemaVersion is ${version}: this style was made by a newer version of the studio (this one reads up to version ${current}); update the studio to open it`,
      );
    }
    let doc: Record<string, unknown> = raw;
    for (let from = version; from < current; from++) {
      const migration = migrations.find((m) => m.from === from);
      if (!migration) return fail('schemaVersion', `schemaVersion is ${version}, and there is no migration from version ${from}`);
      let next: unknown;
      try {
        next = migration.up(doc);
      } catch (error) {
        return fail('', `migration ${migration.name} (version ${from} → ${from + 1}) failed: ${error instanceof Error ? error.message : String(error)}`);
      }
      if (!isPlainObject(next)) return fail('', `migration ${migration.name} (version ${from} → ${from + 1}) did not return an object`);
      doc = { ...next, schemaVersion: from + 1 };
    }
    return { ok: true, doc };
  } catch (error) {
    // A hostile object (a throwing getter or Proxy trap) lands here instead of escaping.
    return fail('', `the style could not be read: ${error instanceof Error ? error.message : String(error)}`.slice(0, 300));
  }
}
