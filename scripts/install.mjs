// What `npm start` and `npm test` install before they run: the npm
// dependencies, and for the browser tests a Chromium. Plain Node, no
// dependencies of its own: it runs before node_modules exists.
import { spawnSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';

const root = new URL('..', import.meta.url).pathname;

function run(command, args, options = {}) {
  console.log(`> ${command} ${args.join(' ')}`);
  const result = spawnSync(command, args, { cwd: root, stdio: 'inherit', ...options });
  return result.status === 0;
}

function commandExists(name) {
  return spawnSync('sh', ['-c', `command -v ${name}`], { stdio: 'ignore' }).status === 0;
}

/** Installs the npm dependencies when any of them is missing from node_modules. */
export function ensureDependencies() {
  const pkg = JSON.parse(readFileSync(join(root, 'package.json'), 'utf8'));
  const names = [...Object.keys(pkg.dependencies ?? {}), ...Object.keys(pkg.devDependencies ?? {})];
  const missing = names.filter((name) => !existsSync(join(root, 'node_modules', name, 'package.json')));
  if (missing.length === 0) return;
  console.log(`Installing dependencies (missing: ${missing.join(', ')})`);
  const lock = existsSync(join(root, 'package-lock.json'));
  if (!run('npm', [lock ? 'ci' : 'install', '--no-audit', '--no-fund'])) {
    throw new Error('npm could not install the dependencies (see above)');
  }
}

export const SYSTEM_CHROMIUM = '/usr/bin/chromium';

/**
 * Makes sure the browser tests have a Chromium: the system's if there is
 * one, else Debian's package where apt and root are available, else
 * Playwright's own download. Returns a description of the one chosen.
 */
export function ensureChromium() {
  const fromEnv = process.env.CHROMIUM_PATH;
  if (fromEnv && existsSync(fromEnv)) return fromEnv;
  if (existsSync(SYSTEM_CHROMIUM)) return SYSTEM_CHROMIUM;
  const isRoot = typeof process.getuid === 'function' && process.getuid() === 0;
  if (isRoot && commandExists('apt-get')) {
    console.log('Installing Chromium from the Debian packages');
    const env = { ...process.env, DEBIAN_FRONTEND: 'noninteractive' };
    run('apt-get', ['update', '-qq'], { env });
    run('apt-get', ['install', '-y', '-qq', 'chromium'], { env });
    if (existsSync(SYSTEM_CHROMIUM)) return SYSTEM_CHROMIUM;
  }
  console.log("No system Chromium: installing Playwright's own");
  if (!run(join(root, 'node_modules', '.bin', 'playwright'), ['install', 'chromium'])) {
    throw new Error('no Chromium for the browser tests: install one (apt-get install chromium) or set CHROMIUM_PATH');
  }
  return "Playwright's Chromium";
}
