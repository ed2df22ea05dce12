/**
 * Freezes a plain-data tree in place and returns it. Documents are frozen in
 * production too: it costs one pass over objects that were just made (an op
 * makes a handful), and a mutation bug then throws in strict mode instead of
 * silently corrupting history or a shared wisp.
 *
 * An object that is already frozen is taken to be frozen all the way down
 * (everything here freezes bottom-up), so freezing a new document after an
 * op visits only the objects the op made, not the wisps it shares.
 */
export function deepFreeze<T>(value: T): T {
  if (typeof value !== 'object' || value === null || Object.isFrozen(value)) return value;
  for (const key of Object.keys(value)) deepFreeze((value as Record<string, unknown>)[key]);
  return Object.freeze(value);
}
