import { expect, test } from '@playwright/test';
import { canvasPixels, differingFraction, idle, openPreset, openStudio, studioState } from './studio';

test('grows the default style in the hair worker', async ({ page }) => {
  const { errors } = await openStudio(page);
  const state = await studioState(page);
  expect(state.style.name).toBe('Smooth medium length');
  expect(state.hair.inWorker).toBe(true);
  expect(state.hair.wisps).toBe(state.style.wisps);
  // A full head: about 150 strands per cm² over 715 cm².
  expect(state.hair.strands).toBeGreaterThan(100_000);
  expect(state.hair.points).toBe(state.hair.strands * 24);
  await expect(page.getByTestId('status')).toContainText('strands');
  expect(await page.evaluate(() => window.__hair!.glError())).toBe(0);
  expect(errors).toEqual([]);
});

test('the worker’s hair is byte for byte what the model makes on the main thread', async ({ page }) => {
  await openPreset(page, 'curly-short', 0.3);
  const wisps = await page.evaluate(() => window.__hair!.style().wisps.map((w) => w.id));
  for (const id of [wisps[0]!, wisps[Math.floor(wisps.length / 2)]!, wisps.at(-1)!]) {
    const [fromWorker, fromMain] = await page.evaluate(
      (wispId) => [window.__hair!.wispPositions(wispId), window.__hair!.wispPositionsOnMainThread(wispId)],
      id,
    );
    expect(fromWorker).not.toBeNull();
    expect(fromWorker!.length).toBeGreaterThan(0);
    expect(fromWorker).toEqual(fromMain);
  }
});

test('opening another built-in style regrows the hair', async ({ page }) => {
  await openPreset(page, 'smooth-medium', 0.1);
  const before = await canvasPixels(page);
  await page.getByRole('button', { name: 'Styles' }).click();
  await page.locator('[data-testid="gallery"] [data-preset="curly-short"]').click();
  await idle(page);
  const state = await studioState(page);
  expect(state.style.name).toBe('Curly short');
  // Curly short's points per strand (40; smooth medium's are 24): the hair regrown with the new style's settings.
  expect(state.hair.points).toBe(state.hair.strands * 40);
  expect(differingFraction(before, await canvasPixels(page))).toBeGreaterThan(0.05);
});

test('the hair toggle hides and shows the hair', async ({ page }) => {
  await openPreset(page, 'curly-short', 0.2);
  const withHair = await canvasPixels(page);
  await page.keyboard.press('h');
  await idle(page);
  await expect(page.getByRole('button', { name: /Hair/ })).toHaveAttribute('aria-pressed', 'false');
  const bald = await canvasPixels(page);
  expect(differingFraction(withHair, bald)).toBeGreaterThan(0.05);
  await page.keyboard.press('h');
  await idle(page);
  expect(differingFraction(withHair, await canvasPixels(page), 1)).toBe(0);
  // Hidden hair casts no shadow either: hidden, the head looks as it does with no hair at all.
  await page.keyboard.press('h');
  await idle(page);
  const hidden = await canvasPixels(page);
  expect(await page.evaluate(() => window.__hair!.openStyle({ ...window.__hair!.style(), wisps: [] }))).toBeNull();
  await idle(page);
  // (The light is still fitted around the hidden hair, which moves the head's own shadow edges a little: 0.1 % here, against 6 % when hidden hair shadowed the skin.)
  expect(differingFraction(hidden, await canvasPixels(page), 8)).toBeLessThan(0.005);
});

test('curly short, seen from the side', async ({ page }) => {
  await openPreset(page, 'curly-short', 0.25);
  await page.getByRole('button', { name: /Side/ }).click();
  await idle(page);
  await expect(page.locator('#viewport canvas')).toHaveScreenshot('curly-short-side.png');
});

test('switching to Choe & Ko offsets regrows every wisp with per-control-point offsets', async ({ page }) => {
  // The two distributions alone, where they part: fuzzy (wide offsets growing to the tip on seven control points)
  // on linear offsets, without its frizz and clump. Curly short no longer shows them: its curls are a modifier now,
  // on five-point key strands (they had 18 control points, each its own offset under Choe & Ko), and its curl and
  // clump move the members more than the 1.8 mm offsets do (1.4 % of the picture changed, 1.9 % without them).
  await openPreset(page, 'fuzzy', 0.2, (style) => ({
    ...style,
    wisps: style.wisps.map((w) => ({ ...w, params: { ...w.params, distribution: 'linear-offset' }, modifiers: [] })),
  }));
  const ours = await canvasPixels(page);
  const offsets = page.getByLabel('Offsets');
  await expect(offsets).toHaveValue('linear-offset');
  await offsets.selectOption('choe-ko');
  await idle(page);
  const distributions = await page.evaluate(() => [...new Set(window.__hair!.style().wisps.map((w) => w.params.distribution))]);
  expect(distributions).toEqual(['choe-ko']);
  // 6 % of the picture on this machine.
  expect(differingFraction(ours, await canvasPixels(page))).toBeGreaterThan(0.04);
});
