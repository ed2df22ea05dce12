// What `npm start` and `npm test` install before they run: the npm
// dependencies, for the browser tests a Chromium, and for the Firefox smoke
// tests Firefox ESR with a virtual X server. Plain Node, no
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

export const SYSTEM_FIREFOX = '/usr/bin/firefox-esr';
/** What the Firefox smoke tests need besides Node: Firefox, a virtual X server (xvfb-run needs xauth) and Mesa's software GL for WebGL2. */
const FIREFOX_PACKAGES = ['firefox-esr', 'xvfb', 'xauth', 'libgl1-mesa-dri'];

const listed = (items) => (items.length < 2 ? items.join('') : `${items.slice(0, -1).join(', ')} and ${items.at(-1)}`);

/** What of the Firefox tests' needs is missing here: a list of descriptions, empty when all is there. */
function missingForFirefox(firefox) {
  const missing = [];
  if (!existsSync(firefox)) missing.push(`Firefox (${firefox})`);
  if (!commandExists('xvfb-run')) missing.push('xvfb-run');
  if (!commandExists('xauth')) missing.push('xauth');
  // Mesa's drivers (llvmpipe) give WebGL2 without a GPU; asked of dpkg where there is one (Debian, Ubuntu).
  if (commandExists('dpkg-query')) {
    const dri = spawnSync('dpkg-query', ['-W', '-f=${Status}', 'libgl1-mesa-dri'], { encoding: 'utf8' });
    if (!String(dri.stdout).includes('install ok installed')) missing.push('libgl1-mesa-dri');
  }
  return missing;
}

/**
 * Makes sure the Firefox smoke tests can run: Firefox ESR (FIREFOX_PATH,
 * else Debian's /usr/bin/firefox-esr), xvfb-run and Mesa, installed from
 * the Debian packages where apt and root are available. Returns
 * `{ path }` (the Firefox to drive), or `{ path: null, reason }` saying
 * why the tests cannot run here. A FIREFOX_PATH that does not exist is
 * reported as such rather than replaced by another Firefox.
 */
export function ensureFirefox() {
  const fromEnv = process.env.FIREFOX_PATH;
  if (fromEnv && !existsSync(fromEnv)) return { path: null, reason: `FIREFOX_PATH is ${fromEnv}, which does not exist` };
  const firefox = fromEnv || SYSTEM_FIREFOX;
  let missing = missingForFirefox(firefox);
  if (missing.length === 0) return { path: firefox, reason: null };
  const isRoot = typeof process.getuid === 'function' && process.getuid() === 0;
  if (isRoot && commandExists('apt-get')) {
    console.log(`Installing ${FIREFOX_PACKAGES.join(', ')} from the Debian packages (missing: ${missing.join(', ')})`);
    const env = { ...process.env, DEBIAN_FRONTEND: 'noninteractive' };
    run('apt-get', ['update', '-qq'], { env });
    run('apt-get', ['install', '-y', '-qq', ...FIREFOX_PACKAGES], { env });
    missing = missingForFirefox(firefox);
    if (missing.length === 0) return { path: firefox, reason: null };
    return { path: null, reason: `apt-get could not install ${listed(missing)} (see above)` };
  }
  const how = isRoot ? 'there is no apt-get to install them' : 'not root, so they cannot be installed here';
  return { path: null, reason: `no ${listed(missing)}: ${how} (apt-get install ${FIREFOX_PACKAGES.join(' ')}, or set FIREFOX_PATH)` };
}
