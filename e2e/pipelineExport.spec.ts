import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { expect, test, type Page } from '@playwright/test';
import { readUsda } from '../src/io/groom/readUsda';
import { exported, openPreset, studioState } from './studio';

/**
 * Export → USD and Alembic. The USD file is read by TinyUSDZ (the npm `tinyusdz` WASM
 * build, a USD reader nobody here wrote) in a page of its own: it must
 * parse the layer as a stage, and the counts and points it prints back
 * must be ours.
 */
const TINYUSDZ = dirname(createRequire(import.meta.url).resolve('tinyusdz/tinyusdz.js'));

/** The layer as TinyUSDZ reads it: whether the stage loaded, its error, and the layer printed back by its own writer. */
async function tinyusdz(page: Page, layer: Uint8Array): Promise<{ stage: boolean; error: string; printed: string }> {
  await page.route('http://tinyusdz.test/**', async (route) => {
    const name = new URL(route.request().url()).pathname.slice(1);
    if (name === 'index.html') return route.fulfill({ contentType: 'text/html', body: '<!doctype html><title>tinyusdz</title>' });
    return route.fulfill({ contentType: name.endsWith('.wasm') ? 'application/wasm' : 'text/javascript', body: readFileSync(join(TINYUSDZ, name)) });
  });
  await page.goto('http://tinyusdz.test/index.html');
  return page.evaluate(async (bytes) => {
    const { default: init } = await import('http://tinyusdz.test/tinyusdz.js' as string);
    const native = await init({});
    const data = new Uint8Array(bytes);
    const stage = new native.TinyUSDZLoaderNative();
    const loaded = stage.loadFromBinary(data, 'style.usda') as boolean;
    const layer = new native.TinyUSDZLoaderNative();
    layer.loadAsLayerFromBinary(data, 'style.usda');
    return { stage: loaded, error: String(stage.error() ?? ''), printed: String(layer.layerToString()) };
  }, Array.from(layer));
}

/** The numbers of an attribute as TinyUSDZ printed it: `name = [...]`. */
function printedNumbers(printed: string, prim: string, attribute: string): number[] {
  const body = printed.slice(printed.indexOf(`BasisCurves "${prim}"`));
  const at = body.indexOf(`${attribute} = [`);
  expect(at, `${prim}.${attribute} in TinyUSDZ's print`).toBeGreaterThan(0);
  const from = at + attribute.length + 4;
  const list = body.slice(from, body.indexOf(']', from));
  return list.split(/[^0-9eE+.-]+/).filter(Boolean).map(Number);
}

test('Export → USD writes strands and guides that TinyUSDZ reads with our counts and points', async ({ page, context }) => {
  await openPreset(page, 'short-crop', 0.02);
  const state = await studioState(page);
  const bytes = await exported(page, 'USD (.usda)', 'short-crop.usda', 'cm');
  await expect(page.locator('#notice')).toHaveText(new RegExp(`^Exported short-crop\\.usda: ${state.hair.strands.toLocaleString('en')} strands and their key strands as guides, in centimetres, [\\d.]+ MB\\.$`));

  // Our reader: the strands as drawn, in centimetres, and one guide per wisp.
  const ours = readUsda(bytes);
  const guides = ours.guide!.reduce((n, g) => n + g, 0);
  expect(guides).toBe(state.style.wisps);
  expect(ours.strandCount - guides).toBe(state.hair.strands);
  expect(ours.metresPerUnit).toBe(0.01);

  const reader = await context.newPage();
  const theirs = await tinyusdz(reader, bytes);
  expect(theirs.error).toBe('');
  expect(theirs.stage).toBe(true);
  expect(theirs.printed).toContain('upAxis = "Y"');
  expect(theirs.printed).toContain('metersPerUnit = 0.01');
  const counts = printedNumbers(theirs.printed, 'Strands', 'int[] curveVertexCounts');
  expect(counts.length).toBe(state.hair.strands);
  expect(counts.reduce((a, b) => a + b, 0)).toBe(state.hair.points);
  const points = printedNumbers(theirs.printed, 'Strands', 'point3f[] points');
  expect(points.length).toBe(state.hair.points * 3);
  const renderPoints = ours.points.subarray(0, state.hair.points * 3);
  let worst = 0;
  for (let i = 0; i < points.length; i++) worst = Math.max(worst, Math.abs(points[i]! - renderPoints[i]!));
  expect(worst, 'cm between TinyUSDZ\'s points and ours').toBeLessThan(1e-4);
  expect(printedNumbers(theirs.printed, 'Guides', 'int[] curveVertexCounts').length).toBe(state.style.wisps);
  expect(theirs.printed).toMatch(/def BasisCurves "Guides"[\s\S]*uniform token purpose = "guide"/);
});

test('Export → Alembic writes the strands and guides in Unreal\'s groom schema, in the unit chosen, and reads back', async ({ page }) => {
  const { readAlembic } = await import('../src/io/groom/readAlembic');
  await openPreset(page, 'short-crop', 0.02);
  const state = await studioState(page);
  const read = readAlembic(await exported(page, 'Alembic (.abc)', 'short-crop.abc', 'm'));
  const guides = read.guide!.reduce((n, g) => n + g, 0);
  expect(guides).toBe(state.style.wisps);
  expect(read.strandCount - guides).toBe(state.hair.strands);
  expect(Array.from(new Set(read.groupId!))).toEqual([0]);
  // Metres on the mannequin: every point within half a metre of the head's centre, with a width per point.
  let farthest = 0;
  for (let i = 0; i < read.points.length; i++) farthest = Math.max(farthest, Math.abs(read.points[i]!));
  expect(farthest).toBeLessThan(0.5);
  expect(read.thickness!.length).toBe(read.points.length / 3);
});
