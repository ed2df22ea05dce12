// npm run fuzz: the unit tests' fast-check properties with a fresh seed and
// ten times the runs (npm test uses a fixed seed and 1x; tests/fuzzSettings.ts).
//
//   npm run fuzz                        every test file that uses fast-check, a fresh seed, 10x runs
//   npm run fuzz -- --seed 123          the same run again (the seed is printed at the start and the end)
//   npm run fuzz -- --scale 3           3x runs instead of 10x
//   npm run fuzz -- tests/io/groom      only these test files (Vitest filters); --all for the whole unit suite
//   npm run fuzz -- -t "readHair"       anything else is passed on to `vitest run`
//
// The seed and scale reach the tests as FUZZ_SEED and FUZZ_SCALE, read by
// tests/fuzzSetup.ts (fc.configureGlobal). A failure prints fast-check's
// seed and path as well; with --seed N and the same scale it replays.
import { spawnSync } from 'node:child_process';
import { randomInt } from 'node:crypto';
import { readdirSync, readFileSync } from 'node:fs';
import { join, relative } from 'node:path';

const root = new URL('..', import.meta.url).pathname;
const vitest = join(root, 'node_modules', '.bin', 'vitest');
/** Vitest's testTimeout in vite.config.ts; a property's time grows with the scale. */
const TEST_TIMEOUT_MS = 60_000;

function usage(message) {
  console.error(`fuzz: ${message}\nusage: npm run fuzz -- [--seed N] [--scale K] [--all] [test files or vitest options...]`);
  process.exit(2);
}

function integerArg(name, text) {
  if (text === undefined || !/^-?\d+$/.test(text) || !Number.isSafeInteger(Number(text))) usage(`${name} takes a whole number (got ${text ?? 'nothing'})`);
  return Number(text);
}

let seed;
let scale = 10;
let all = false;
const passOn = [];
const args = process.argv.slice(2);
for (let i = 0; i < args.length; i++) {
  const arg = args[i];
  const [flag, inline] = arg.startsWith('--') && arg.includes('=') ? [arg.slice(0, arg.indexOf('=')), arg.slice(arg.indexOf('=') + 1)] : [arg, undefined];
  if (flag === '--seed') seed = integerArg('--seed', inline ?? args[++i]);
  else if (flag === '--scale') {
    const text = inline ?? args[++i];
    scale = Number(text);
    if (!Number.isFinite(scale) || scale <= 0) usage(`--scale takes a positive number (got ${text ?? 'nothing'})`);
  } else if (flag === '--all') all = true;
  else passOn.push(arg);
}
// fast-check takes any 32-bit integer as a seed.
seed ??= randomInt(0, 2 ** 31 - 1);

/** Test files that use fast-check, from the repository root. */
function propertyFiles(dir = join(root, 'tests')) {
  return readdirSync(dir, { withFileTypes: true })
    .flatMap((entry) => {
      const path = join(dir, entry.name);
      if (entry.isDirectory()) return propertyFiles(path);
      return entry.name.endsWith('.test.ts') && /from 'fast-check'/.test(readFileSync(path, 'utf8')) ? [relative(root, path)] : [];
    })
    .sort();
}

// Vitest options passed on that take a value as the next argument (others: --option=value).
const TAKES_VALUE = new Set(['-t', '--testNamePattern', '--project', '--reporter', '--outputFile']);
// Arguments that are neither options nor their values are file filters; without any, the property files run.
const hasFilter = passOn.some((arg, i) => !arg.startsWith('-') && !(i > 0 && TAKES_VALUE.has(passOn[i - 1])));
const files = all || hasFilter ? [] : propertyFiles();
const what = all ? 'the whole unit suite' : hasFilter ? 'the files asked for' : `${files.length} test files with properties`;
const replay = `npm run fuzz -- --seed ${seed}${scale === 10 ? '' : ` --scale ${scale}`}`;

console.log(`fuzz: seed ${seed}, ${scale}x runs, ${what} (replay: ${replay})`);
const started = Date.now();
const result = spawnSync(vitest, ['run', `--testTimeout=${Math.round(TEST_TIMEOUT_MS * Math.max(1, scale))}`, ...files, ...passOn], {
  cwd: root,
  stdio: 'inherit',
  env: { ...process.env, FUZZ_SEED: String(seed), FUZZ_SCALE: String(scale) },
});
const seconds = ((Date.now() - started) / 1000).toFixed(0);
const ok = result.status === 0;
console.log(`fuzz: ${ok ? 'passed' : 'FAILED'} in ${seconds} s with seed ${seed}, ${scale}x runs (replay: ${replay})`);
process.exit(result.status ?? 1);
