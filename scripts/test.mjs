// npm test: install what is missing, then typecheck, unit tests (Vitest),
// browser tests (Playwright, Chromium) and the Firefox smoke tests; ends with
// one line `tests: N passed, M failed` over all of them, and a non-zero exit
// code if anything failed. Where Firefox cannot be had, its tests are
// skipped (said so, counted neither way).
import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { ensureChromium, ensureDependencies } from './install.mjs';
import { firefoxStep } from '../e2e-firefox/step.mjs';

const root = new URL('..', import.meta.url).pathname;
const bin = (name) => join(root, 'node_modules', '.bin', name);
const reports = join(root, 'test-output');

function step(title, command, args) {
  console.log(`\n=== ${title} ===`);
  const result = spawnSync(command, args, { cwd: root, stdio: 'inherit' });
  return result.status === 0;
}

function readJson(path) {
  try {
    return JSON.parse(readFileSync(path, 'utf8'));
  } catch {
    return null;
  }
}

let passed = 0;
let failed = 0;
const problems = [];

try {
  ensureDependencies();
  const chromium = ensureChromium();
  console.log(`Browser tests use ${chromium}`);
} catch (error) {
  problems.push(String(error instanceof Error ? error.message : error));
}
rmSync(reports, { recursive: true, force: true });
mkdirSync(reports, { recursive: true });

// 1. Typecheck counts as one test.
if (step('typecheck (tsc --noEmit)', bin('tsc'), ['--noEmit'])) passed++;
else {
  failed++;
  problems.push('typecheck failed');
}

// 2. Unit tests.
const vitestJson = join(reports, 'vitest.json');
const unitOk = step('unit tests (vitest)', bin('vitest'), ['run', '--reporter=default', '--reporter=json', `--outputFile.json=${vitestJson}`]);
const unit = readJson(vitestJson);
if (unit) {
  passed += unit.numPassedTests ?? 0;
  failed += unit.numFailedTests ?? 0;
  if (!unitOk && (unit.numFailedTests ?? 0) === 0) {
    failed++;
    problems.push('vitest failed outside any test (see above)');
  }
} else {
  failed++;
  problems.push('vitest wrote no report');
}

// 3. Browser tests.
const playwrightJson = join(reports, process.env.E2E_PORT ? `playwright-${process.env.E2E_PORT}.json` : 'playwright.json');
const e2eOk = step('browser tests (playwright)', bin('playwright'), ['test']);
const e2e = existsSync(playwrightJson) ? readJson(playwrightJson) : null;
if (e2e?.stats) {
  passed += (e2e.stats.expected ?? 0) + (e2e.stats.flaky ?? 0);
  failed += e2e.stats.unexpected ?? 0;
  if (!e2eOk && (e2e.stats.unexpected ?? 0) === 0) {
    failed++;
    problems.push('playwright failed outside any test (see above)');
  }
  if (e2e.stats.skipped) console.log(`(${e2e.stats.skipped} browser tests skipped)`);
} else {
  failed++;
  problems.push('playwright wrote no report');
}

// 4. Firefox smoke tests (e2e-firefox/): Firefox ESR under xvfb-run, its pictures against Chromium's.
let firefoxSkipped = null;
try {
  const firefox = await firefoxStep();
  passed += firefox.passed;
  failed += firefox.failed;
  problems.push(...firefox.problems);
  firefoxSkipped = firefox.skipped;
} catch (error) {
  failed++;
  problems.push(`the Firefox step failed outside any test: ${error instanceof Error ? error.message : error}`);
}

for (const problem of problems) console.log(`! ${problem}`);
if (firefoxSkipped) console.log(`Firefox smoke tests skipped: ${firefoxSkipped}`);
console.log(`tests: ${passed} passed, ${failed} failed`);
process.exit(failed > 0 ? 1 : 0);
