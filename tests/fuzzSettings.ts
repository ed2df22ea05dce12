/**
 * How fast-check runs in this suite. One seed for every property and a run
 * count that scales, both set once (tests/fuzzSetup.ts applies them with
 * fc.configureGlobal before each test file):
 *
 * - `npm test` / `vitest run`: the fixed seed below and the counts the tests
 *   ask for, so a run is the same every time and a failure is a real one.
 * - `npm run fuzz` (scripts/fuzz.mjs): a fresh seed and ten times the runs,
 *   passed in FUZZ_SEED and FUZZ_SCALE; `npm run fuzz -- --seed N` replays one.
 *
 * A property asks for its count through `runs(n)` ({ numRuns: runs(10_000) })
 * and never passes a seed of its own: the global seed then reaches it, and a
 * failure prints that seed and the counterexample's path, which replay it
 * (add `seed` and `path` to that one fc.assert while debugging, then take
 * them out: tests/fuzzSettings.test.ts refuses them). A path replays the
 * failing run alone; a failure that state left by earlier runs brought about
 * replays only from the seed with the same count (FUZZ_SEED=N FUZZ_SCALE=K).
 */

/** The seed `npm test` uses. Any fixed number will do; it changes only on purpose. */
export const FIXED_SEED = 20_240_611;

function fromEnv(name: string, fallback: number, valid: (n: number) => boolean): number {
  const text = process.env[name];
  if (text === undefined || text.trim() === '') return fallback;
  const n = Number(text);
  if (!valid(n)) throw new Error(`${name}=${text} is not valid (fast-check settings for the tests: see tests/fuzzSettings.ts)`);
  return n;
}

/** The seed every property in this run uses. */
export const FUZZ_SEED = fromEnv('FUZZ_SEED', FIXED_SEED, (n) => Number.isSafeInteger(n));
/** How many times the asked-for runs each property makes (1 in `npm test`, 10 in `npm run fuzz`). */
export const FUZZ_SCALE = fromEnv('FUZZ_SCALE', 1, (n) => Number.isFinite(n) && n > 0);

/** fast-check's own default, scaled: what a property that names no count gets. */
export const DEFAULT_RUNS = 100;

/** `n` runs, scaled for this run (at least 1). */
export function runs(n: number): number {
  return Math.max(1, Math.round(n * FUZZ_SCALE));
}

/** A test's timeout (ms) for a property of scaled runs: it grows with the scale. */
export function scaledTimeout(ms: number): number {
  return Math.round(ms * Math.max(1, FUZZ_SCALE));
}
