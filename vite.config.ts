import { defineConfig } from 'vitest/config';

export default defineConfig({
  // Relative asset paths: the built app runs from any folder or static host.
  base: './',
  build: {
    target: 'es2022',
    chunkSizeWarningLimit: 1500,
  },
  worker: {
    format: 'es',
  },
  server: {
    host: '127.0.0.1',
    port: 5173,
  },
  preview: {
    host: '127.0.0.1',
  },
  test: {
    include: ['tests/**/*.test.ts'],
    environment: 'node',
    // fast-check's seed and run count for every property (tests/fuzzSettings.ts; `npm run fuzz` varies them).
    setupFiles: ['tests/fuzzSetup.ts'],
    // Geometry tests build the mannequin and sample 100k roots: seconds, not milliseconds.
    testTimeout: 60_000,
    hookTimeout: 60_000,
  },
});
