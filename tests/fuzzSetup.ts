// Vitest setup file (vite.config.ts test.setupFiles): runs before each test
// file, so every fast-check property in it gets this run's seed and scaled
// default count. See tests/fuzzSettings.ts.
import fc from 'fast-check';
import { DEFAULT_RUNS, FUZZ_SEED, runs } from './fuzzSettings';

fc.configureGlobal({ seed: FUZZ_SEED, numRuns: runs(DEFAULT_RUNS) });
