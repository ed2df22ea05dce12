// The Firefox step of `npm test` (and `npm run test:firefox` alone): makes
// sure Firefox, xvfb-run and Mesa are there (installing them where it can),
// runs the smoke suite (run.ts, with tsx) under xvfb-run, and returns its
// counts. Plain Node: it runs before anything is known about the machine.
import { spawn } from 'node:child_process';
import { existsSync, readFileSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { ensureFirefox } from '../scripts/install.mjs';

const root = new URL('..', import.meta.url).pathname;
// run.ts writes its report here (a port of one's own, FIREFOX_E2E_PORT, gets a report of its own).
const report = join(root, 'test-output', process.env.FIREFOX_E2E_PORT ? `firefox-${process.env.FIREFOX_E2E_PORT}.json` : 'firefox.json');
/**
 * Hard limit for the whole step: the suite stops itself well before this
 * (run.ts's watchdog); this is for a suite that cannot even do that.
 */
const STEP_LIMIT_MS = 330_000;

function signalGroup(pid, signal) {
  try {
    process.kill(-pid, signal);
  } catch {
    // none of the group left
  }
}

function groupAlive(pid) {
  try {
    process.kill(-pid, 0);
    return true;
  } catch {
    return false;
  }
}

/**
 * Runs `command` in a process group of its own (xvfb-run, Xvfb, Node, the
 * browsers). Past `ms` the group gets SIGTERM (the suite then kills its
 * browsers and removes their profiles) and 10 s later SIGKILL. Ctrl+C or
 * SIGTERM of this process is passed on to the group the same way.
 */
function runGroup(command, args, env, ms) {
  return new Promise((resolve) => {
    const child = spawn(command, args, { cwd: root, env, stdio: 'inherit', detached: true });
    let timedOut = false;
    let killer;
    const terminate = () => {
      signalGroup(child.pid, 'SIGTERM');
      killer ??= setTimeout(() => signalGroup(child.pid, 'SIGKILL'), 10_000);
    };
    const timer = setTimeout(() => {
      timedOut = true;
      terminate();
    }, ms);
    process.on('SIGINT', terminate);
    process.on('SIGTERM', terminate);
    const done = (result) => {
      clearTimeout(timer);
      clearTimeout(killer);
      process.off('SIGINT', terminate);
      process.off('SIGTERM', terminate);
      resolve(result);
    };
    child.on('error', (error) => done({ code: null, timedOut, error }));
    child.on('exit', (code, signal) => {
      const result = { code: code ?? (signal ? 128 : 1), timedOut };
      if (!killer) {
        // Whatever of the group is left (a browser that outlived its parent) goes too.
        signalGroup(child.pid, 'SIGKILL');
        done(result);
        return;
      }
      // Stopped by us: xvfb-run goes first; give the suite its moment to kill its browsers and write its report.
      const until = Date.now() + 10_000;
      const check = () => {
        if (groupAlive(child.pid) && Date.now() < until) return void setTimeout(check, 100);
        signalGroup(child.pid, 'SIGKILL');
        done(result);
      };
      check();
    });
  });
}

/**
 * Returns { passed, failed, problems, skipped }: `skipped` is the reason
 * when Firefox cannot run here (then nothing is counted); a failure of
 * the step outside any test counts as one failed test.
 */
export async function firefoxStep() {
  console.log('\n=== Firefox smoke tests (puppeteer-core, xvfb-run) ===');
  const found = ensureFirefox();
  if (!found.path) {
    console.log(`Firefox smoke tests skipped: ${found.reason}`);
    return { passed: 0, failed: 0, problems: [], skipped: found.reason };
  }
  console.log(`Firefox smoke tests use ${found.path}`);
  rmSync(report, { force: true });
  const tsx = join(root, 'node_modules', 'tsx', 'dist', 'cli.mjs');
  const started = Date.now();
  const run = await runGroup(
    'xvfb-run',
    ['-a', '-s', '-screen 0 1280x1024x24 -nolisten tcp', process.execPath, tsx, join(root, 'e2e-firefox', 'run.ts')],
    { ...process.env, FIREFOX_PATH: found.path },
    STEP_LIMIT_MS,
  );
  const problems = [];
  let result = null;
  try {
    result = existsSync(report) ? JSON.parse(readFileSync(report, 'utf8')) : null;
  } catch {
    result = null;
  }
  const passed = result?.passed ?? 0;
  let failed = result?.failed ?? 0;
  if (run.timedOut) problems.push(`the Firefox step ran past ${STEP_LIMIT_MS / 1000} s and was killed`);
  if (run.error) problems.push(`the Firefox step could not start: ${run.error.message}`);
  if (!result) problems.push('the Firefox suite wrote no report');
  else if (result.problem) problems.push(`Firefox suite: ${result.problem}`);
  if (run.code !== 0 && failed === 0) {
    // Nothing failed inside a test, yet the step did: a crash, a hang, or xvfb-run not starting.
    failed++;
    if (problems.length === 0) problems.push(`the Firefox step failed outside any test (exit code ${run.code}, see above)`);
  }
  console.log(`(Firefox step: ${((Date.now() - started) / 1000).toFixed(0)} s)`);
  return { passed, failed, problems, skipped: null };
}

// Run on its own: `node e2e-firefox/step.mjs`.
if (import.meta.url === pathToFileURL(process.argv[1] ?? '').href) {
  const { passed, failed, problems } = await firefoxStep();
  for (const problem of problems) console.log(`! ${problem}`);
  console.log(`tests: ${passed} passed, ${failed} failed`);
  process.exit(failed > 0 ? 1 : 0);
}
