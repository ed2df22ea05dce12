import { defineConfig } from '@playwright/test';
import { CHROMIUM_ARGS, chromiumExecutable } from './scripts/chromium';

/** E2E_PORT lets two runs share a machine: each gets its own port and build folder. */
const PORT = Number(process.env.E2E_PORT ?? 4173);
const OUT_DIR = process.env.E2E_PORT ? `dist-test-${PORT}` : 'dist-test';

/**
 * Browser tests run against a production build made in "test" mode (it keeps
 * the `window.__hair` handle), in headless Chromium with WebGL2 on
 * SwiftShader. Software rendering is slow, so viewports are small and tests
 * wait for the studio's idle signal rather than for time.
 */
export default defineConfig({
  testDir: 'e2e',
  outputDir: process.env.E2E_PORT ? `test-results-${PORT}` : 'test-results',
  snapshotPathTemplate: '{testDir}/__screenshots__/{testFilePath}/{arg}{ext}',
  timeout: 90_000,
  expect: {
    timeout: 30_000,
    // Baselines show the 3D view alone: fonts in the panels differ between machines.
    toHaveScreenshot: { maxDiffPixelRatio: 0.01, threshold: 0.2, stylePath: './e2e/view-only.css' },
  },
  fullyParallel: false,
  workers: 1,
  retries: 0,
  reporter: [['list'], ['json', { outputFile: process.env.E2E_PORT ? `test-output/playwright-${PORT}.json` : 'test-output/playwright.json' }]],
  use: {
    baseURL: `http://127.0.0.1:${PORT}/`,
    viewport: { width: 400, height: 400 },
    deviceScaleFactor: 1,
    launchOptions: {
      executablePath: chromiumExecutable(),
      args: [...CHROMIUM_ARGS],
    },
  },
  webServer: {
    command: `node node_modules/vite/bin/vite.js build --mode test --outDir ${OUT_DIR} --logLevel warn${process.env.E2E_PORT ? ' --bypass-lock' : ''} && node node_modules/vite/bin/vite.js preview --mode test --outDir ${OUT_DIR} --port ${PORT} --strictPort${process.env.E2E_PORT ? ' --bypass-lock' : ''}`,
    url: `http://127.0.0.1:${PORT}/`,
    reuseExistingServer: false,
    timeout: 180_000,
    stdout: 'ignore',
    stderr: 'pipe',
  },
});
