// The Firefox smoke suite's runner (run it under xvfb-run; `node
// e2e-firefox/step.mjs` or `npm test` do): builds the studio in test mode
// into a folder of its own, serves it on a port of its own, starts Firefox
// (and Chromium, for the picture comparison) and runs the tests in
// smoke.ts, each under a time limit. Writes test-output/firefox.json
// ({ passed, failed, tests }) and pictures and the browsers' logs under
// test-output/firefox/; exits non-zero when anything failed.
import { mkdirSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build, preview, type PreviewServer } from 'vite';
import { launchChromium, launchFirefox, type Launched } from './browsers';
import { savePng, tests, type BrowserName, type SmokeEnv } from './smoke';
import type { StudioPage } from './studio';
import { newStudioPage } from './studio';

const root = fileURLToPath(new URL('..', import.meta.url));
/** A port and build folder of its own, so that it never meets the Playwright suite's (4173, dist-test). */
const PORT = Number(process.env.FIREFOX_E2E_PORT ?? 4273);
const OUT_DIR = join(root, process.env.FIREFOX_E2E_PORT ? `dist-firefox-${PORT}` : 'dist-firefox');
const REPORT = join(root, 'test-output', process.env.FIREFOX_E2E_PORT ? `firefox-${PORT}.json` : 'firefox.json');
const ARTIFACTS = join(root, 'test-output', process.env.FIREFOX_E2E_PORT ? `firefox-${PORT}` : 'firefox');
const FIREFOX = process.env.FIREFOX_PATH || '/usr/bin/firefox-esr';
/** The whole suite, build included, ends by then whatever hangs: it takes about a minute and a half here. */
const SUITE_LIMIT_MS = Number(process.env.FIREFOX_E2E_LIMIT_MS ?? 270_000);

interface Result {
  name: string;
  ok: boolean;
  seconds: number;
  error?: string;
  notes: string[];
}

const results: Result[] = [];
const started = Date.now();
/** The test running now, if any. */
let current: Result | null = null;
const serving: { server: PreviewServer | null } = { server: null };
const browsers: Partial<Record<BrowserName, Launched>> = {};

function writeReport(extra: { problem?: string } = {}): void {
  const passed = results.filter((r) => r.ok).length;
  const failed = results.length - passed;
  mkdirSync(join(root, 'test-output'), { recursive: true });
  writeFileSync(REPORT, `${JSON.stringify({ passed, failed, seconds: (Date.now() - started) / 1000, ...extra, tests: results }, null, 2)}\n`);
}

function killAll(): void {
  for (const b of Object.values(browsers)) b?.kill();
}

/** Stops everything now: the test running counts as failed, the browsers are killed and their profiles removed. */
function stop(problem: string): never {
  console.log(`! ${problem}`);
  if (current) results.push({ ...current, ok: false, seconds: 0, error: `${problem} during this test` });
  writeReport({ problem });
  killAll();
  process.exit(1);
}

// A hung browser or server must fail the step, never hold up CI: past the limit, everything is killed.
const watchdog = setTimeout(() => stop(`the Firefox suite ran past ${SUITE_LIMIT_MS / 1000} s: stopped`), SUITE_LIMIT_MS);
for (const signal of ['SIGINT', 'SIGTERM'] as const) process.on(signal, () => stop(`the Firefox suite was stopped (${signal})`));

async function browser(name: BrowserName): Promise<Launched> {
  const running = browsers[name];
  if (running?.browser.connected) return running;
  running?.kill();
  const t = Date.now();
  const launched = name === 'firefox' ? await launchFirefox(FIREFOX, join(ARTIFACTS, 'firefox.log')) : await launchChromium();
  browsers[name] = launched;
  console.log(`  (${name} ${await launched.browser.version()} started in ${((Date.now() - t) / 1000).toFixed(1)} s)`);
  return launched;
}

class TimedOut extends Error {}

async function withTimeout<T>(promise: Promise<T>, ms: number, what: string): Promise<T> {
  let timer: NodeJS.Timeout | undefined;
  try {
    return await Promise.race([promise, new Promise<never>((_, reject) => (timer = setTimeout(() => reject(new TimedOut(`${what} took longer than ${ms / 1000} s`)), ms)))]);
  } finally {
    clearTimeout(timer);
  }
}

async function main(): Promise<void> {
  rmSync(ARTIFACTS, { recursive: true, force: true });
  mkdirSync(ARTIFACTS, { recursive: true });
  let t = Date.now();
  await build({ root, mode: 'test', logLevel: 'warn', build: { outDir: OUT_DIR, emptyOutDir: true } });
  serving.server = await preview({ root, mode: 'test', logLevel: 'warn', build: { outDir: OUT_DIR }, preview: { host: '127.0.0.1', port: PORT, strictPort: true } });
  const base = `http://127.0.0.1:${PORT}/`;
  console.log(`  (built and serving ${base} in ${((Date.now() - t) / 1000).toFixed(1)} s)`);

  for (const test of tests) {
    const pages: StudioPage[] = [];
    const result: Result = { name: test.name, ok: false, seconds: 0, notes: [] };
    current = result;
    let over = false;
    const env: SmokeEnv = {
      base,
      async page(name, viewport = { width: 400, height: 400 }) {
        // A test that timed out may still be running: it gets no more pages.
        if (over) throw new Error('the test is over');
        const p = await newStudioPage((await browser(name)).browser, name, viewport);
        pages.push(p);
        return p;
      },
      save: (name, png) => savePng(ARTIFACTS, name, png),
      note: (line) => {
        result.notes.push(line);
        console.log(`    ${line}`);
      },
    };
    t = Date.now();
    const logFrom = browsers.firefox?.log().length ?? 0;
    try {
      await withTimeout(test.run(env), test.timeoutMs, 'the test');
      result.ok = true;
    } catch (error) {
      result.error = error instanceof Error ? (error.stack ?? error.message) : String(error);
      if (error instanceof TimedOut) result.error = `${error.message} (timed out)`;
      // A picture of where Firefox was, to see what went wrong.
      const last = [...pages].reverse().find((p) => p.browserName === 'firefox');
      if (last) {
        const shot = join(ARTIFACTS, `failed-${results.length + 1}.png`);
        await withTimeout(last.page.screenshot({ path: shot }), 15_000, 'the failure screenshot').then(
          () => result.notes.push(`screenshot: ${shot}`),
          () => undefined,
        );
      }
    }
    over = true;
    // Warnings say something about Firefox even when nothing failed.
    for (const p of pages) for (const w of new Set(p.warnings)) result.notes.push(`${p.browserName} console warning: ${w}`);
    const logAtClose = browsers.firefox?.log().length ?? 0;
    // Close the test's pages; a browser that does not answer is killed (and started afresh for the next test).
    for (const p of pages) {
      await withTimeout(p.context.close(), 15_000, 'closing the page').catch(() => {
        const name = p.browserName as BrowserName;
        console.log(`  (${name} did not close a page: killed)`);
        browsers[name]?.kill();
        delete browsers[name];
      });
    }
    // What Firefox logged about the studio's own scripts during the test, and while its pages closed.
    const log = browsers.firefox?.log() ?? '';
    const origin = base.slice(0, -1);
    const scriptLines = (text: string): string[] => {
      const logged = text.split('\n');
      const lines = logged.flatMap((l, i) => (/^JavaScript (error|warning)/.test(l) && l.includes(origin) ? [l.endsWith(' at:') ? `${l} ${logged[i + 1] ?? ''} …` : l] : []));
      return [...new Set(lines.map((l) => l.replace(/assets\/index-[\w-]+\.js/g, 'assets/index-….js')))];
    };
    for (const line of scriptLines(log.slice(logFrom, logAtClose))) result.notes.push(`Firefox log: ${line}`);
    for (const line of scriptLines(log.slice(logAtClose))) result.notes.push(`Firefox log, closing the pages: ${line}`);
    if (result.error?.endsWith('(timed out)')) {
      // What timed out may be a hung browser, and the test may still be driving it: the next test gets fresh ones.
      for (const name of Object.keys(browsers) as BrowserName[]) {
        browsers[name]?.kill();
        delete browsers[name];
      }
    }
    result.seconds = (Date.now() - t) / 1000;
    results.push(result);
    current = null;
    console.log(`  ${result.ok ? '✓' : '✗'} ${test.name} (${result.seconds.toFixed(1)} s)`);
    if (!result.ok) console.log(`${result.error}\n${result.notes.map((n) => `    ${n}`).join('\n')}`.replace(/^/gm, '      '));
    else for (const n of result.notes.filter((n) => n.includes('console warning') || n.startsWith('Firefox log'))) console.log(`      ${n}`);
    writeReport();
  }
}

let crashed: string | undefined;
try {
  await main();
} catch (error) {
  crashed = error instanceof Error ? (error.stack ?? error.message) : String(error);
  console.log(`! the Firefox suite failed outside any test: ${crashed}`);
} finally {
  for (const b of Object.values(browsers)) await b?.close();
  if (serving.server) await withTimeout(serving.server.close(), 10_000, 'stopping the server').catch(() => undefined);
  clearTimeout(watchdog);
}
writeReport(crashed ? { problem: `failed outside any test: ${crashed.split('\n')[0]}` } : {});
const failed = results.filter((r) => !r.ok).length;
console.log(`Firefox smoke tests: ${results.length - failed} passed, ${failed} failed (${((Date.now() - started) / 1000).toFixed(0)} s)`);
process.exit(crashed || failed > 0 ? 1 : 0);
