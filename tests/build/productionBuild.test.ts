import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { buildStudio, type BuiltScript } from '../../scripts/productionBuild';

/**
 * What ships carries no test code: no `window.__hair` handle, no in-page
 * benchmark (its result keys), no three.js fat lines (the benchmark's peer).
 * The same markers are looked for in a test-mode build, which must have
 * them, so the check cannot pass by looking for the wrong thing.
 */
const MARKERS: ReadonlyArray<[string, RegExp]> = [
  ['the test handle', /__hair/],
  ['an in-page benchmark', /\b(?:render|edit|worker)\.[a-z0-9]+(?:_[a-z0-9]+)*_ms\b/],
  ["three.js's LineSegments2", /LineSegments2/],
];

const folder = mkdtempSync(join(tmpdir(), 'hair-studio-build-'));
afterAll(() => rmSync(folder, { recursive: true, force: true }));

function found(scripts: readonly BuiltScript[]): string[] {
  return MARKERS.filter(([, pattern]) => scripts.some((s) => pattern.test(s.text))).map(([what]) => what);
}

describe('the production build', () => {
  it('holds none of the test handles and benchmarks', async () => {
    const scripts = await buildStudio(join(folder, 'production'));
    expect(scripts.length).toBeGreaterThan(2);
    expect(found(scripts)).toEqual([]);
  });

  it('splits off what first paint does not need (importers, exporters, their dialogs)', async () => {
    const scripts = await buildStudio(join(folder, 'split'));
    const names = scripts.map((s) => s.name).join(' ');
    for (const chunk of ['GroomImport', 'headImport', 'exportPng', 'ExportPngDialog', 'InterchangeDialogs', 'shareLink']) expect(names).toContain(chunk);
  });

  it('while a test build has them all (the markers are the right ones)', async () => {
    const scripts = await buildStudio(join(folder, 'test'), 'test');
    expect(found(scripts)).toEqual(MARKERS.map(([what]) => what));
  });
});
