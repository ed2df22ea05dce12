/**
 * `npm run bench`: every speed and memory figure the issues name, measured
 * in one run (compare rows of the same run, never across machines), printed
 * as a table and written to bench-results.json.
 *
 * It runs as a Vite SSR bundle (see package.json), not through tsx: tsx's
 * loader makes this numeric code run about 2.5 times slower than the same
 * code bundled, which is what the browser and the worker run.
 */
import { writeFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { benchInBrowser } from './browser/studioBench';
import { benchHeadBuild } from './model/headBuild';
import { printTable, type BenchResults } from './table';

const notes: Record<string, string> = {
  'head.build_cold_ms': 'mannequin build, first in a fresh Node process',
  'head.build_ms': 'mannequin build, median of 8 warm builds (Node); goal < 300',
  'head.build_browser_ms': 'mannequin build in Chromium, median of 7',
  'boot.first_frame_ms': 'page load to first frame at 1024x768, median of 3 loads',
};

const results: BenchResults = { ...benchHeadBuild() };
if (!process.argv.includes('--node-only')) Object.assign(results, await benchInBrowser());
printTable(results, notes);
writeFileSync('bench-results.json', `${JSON.stringify(results, null, 2)}\n`);
console.log(`\nwritten to bench-results.json (${new Date().toISOString().slice(0, 10)}, ${cpus()[0]?.model ?? 'unknown CPU'} x${cpus().length})`);
