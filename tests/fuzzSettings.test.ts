import { readdirSync, readFileSync } from 'node:fs';
import path from 'node:path';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { DEFAULT_RUNS, FIXED_SEED, FUZZ_SCALE, FUZZ_SEED, runs } from './fuzzSettings';

const TESTS = path.dirname(new URL(import.meta.url).pathname);

/** Every .ts file under tests/, by its path from there. */
function testSources(dir = TESTS): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((entry) => {
    const file = path.join(dir, entry.name);
    if (entry.isDirectory()) return testSources(file);
    return entry.name.endsWith('.ts') ? [file] : [];
  });
}

describe('fast-check settings', () => {
  it('are applied before every test file: one seed and the scaled default count', () => {
    expect(fc.readConfigureGlobal()).toMatchObject({ seed: FUZZ_SEED, numRuns: runs(DEFAULT_RUNS) });
    // `vitest run` without FUZZ_SEED / FUZZ_SCALE (npm test) is the fixed run.
    if (process.env.FUZZ_SEED === undefined) expect(FUZZ_SEED).toBe(FIXED_SEED);
    if (process.env.FUZZ_SCALE === undefined) expect(FUZZ_SCALE).toBe(1);
  });

  it('reach every property: counts through runs(), no seed, path or global settings of their own', () => {
    const problems: string[] = [];
    for (const file of testSources()) {
      if (file.endsWith(path.join('tests', 'fuzzSetup.ts'))) continue;
      if (file === new URL(import.meta.url).pathname) continue;
      const text = readFileSync(file, 'utf8');
      const name = path.relative(TESTS, file);
      // A constant (RUNS) counts when it is itself made with runs().
      const scaled = new Set(Array.from(text.matchAll(/const (\w+) = runs\(/g), (m) => m[1]!));
      for (const m of text.matchAll(/numRuns:\s*([^,}\s]+)/g)) {
        if (!m[1]!.startsWith('runs(') && !scaled.has(m[1]!)) problems.push(`${name}: numRuns: ${m[1]} (use runs(n) from tests/fuzzSettings)`);
      }
      // A parameters object that names a seed or a replay path would pin that property outside the scheme.
      for (const m of text.matchAll(/\{[^{}]*\bnumRuns\b[^{}]*\}/g)) {
        if (/\b(seed|path|replayPath)\s*:/.test(m[0])) problems.push(`${name}: ${m[0].replace(/\s+/g, ' ')}`);
      }
      if (/\bfc\.configureGlobal\(/.test(text)) problems.push(`${name}: fc.configureGlobal (only tests/fuzzSetup.ts sets it)`);
    }
    expect(problems).toEqual([]);
  });
});
