import { expect, test, type Page } from '@playwright/test';
import { canvasPixels, differingFraction, idle, openPreset, studioState } from './studio';

declare global {
  interface Window {
    /** The studio canvas's WEBGL_lose_context, kept: a lost context hands out no extensions. */
    __loseContext?: WEBGL_lose_context;
  }
}

/** Loses the studio's context the way a GPU reset does, and resolves once the page has been told. */
async function loseContext(page: Page): Promise<void> {
  await page.evaluate(
    () =>
      new Promise<void>((resolve) => {
        const canvas = document.querySelector<HTMLCanvasElement>('#viewport canvas')!;
        const ext = canvas.getContext('webgl2')!.getExtension('WEBGL_lose_context')!;
        window.__loseContext = ext;
        canvas.addEventListener('webglcontextlost', () => resolve(), { once: true });
        ext.loseContext();
      }),
  );
}

/** Restores it and waits for the studio to have redrawn. */
async function restoreContext(page: Page): Promise<void> {
  const restores = await page.evaluate(() => window.__hair!.render.context().restores);
  await page.evaluate(() => window.__loseContext!.restoreContext());
  await page.waitForFunction((before) => window.__hair!.render.context().restores > before, restores);
  await idle(page);
}

/**
 * Console errors, less one that is not ours to judge here: the page's
 * Content-Security-Policy blocks lil-gui's inline icon font (boot.spec
 * checks the console as a whole).
 */
function ownErrors(errors: readonly string[]): string[] {
  return errors.filter((e) => !e.startsWith("Loading the font 'data:"));
}

/** Wisp ids spread over the style: first, middle, last. */
async function someWisps(page: Page): Promise<string[]> {
  const ids = await page.evaluate(() => window.__hair!.style().wisps.map((w) => w.id));
  return [ids[0]!, ids[Math.floor(ids.length / 2)]!, ids.at(-1)!];
}

async function expectMainThreadHair(page: Page, wispIds: readonly string[]): Promise<void> {
  for (const id of wispIds) {
    const [held, main] = await page.evaluate((w) => [window.__hair!.wispPositions(w), window.__hair!.wispPositionsOnMainThread(w)], id);
    expect(held, id).not.toBeNull();
    expect(held, id).toEqual(main);
  }
}

test('a lost WebGL context comes back showing the same style', async ({ page }) => {
  const { errors } = await openPreset(page, 'curly-short', 0.1);
  const style = await page.evaluate(() => window.__hair!.style());
  const before = await studioState(page);
  const picture = await canvasPixels(page);
  const rebuilds = await page.evaluate(() => window.__hair!.render.shadowRebuilds());
  await page.evaluate(() => window.__hair!.render.takeUploadedBytes());

  await loseContext(page);
  expect(await page.evaluate(() => window.__hair!.render.context())).toEqual({ lost: true, restores: 0 });
  await expect(page.locator('#notice')).toContainText('graphics context was lost');
  // Nothing is drawn while the context is gone, and the studio still goes quiet.
  await page.evaluate(() => window.__hair!.setView('side'));
  await idle(page);
  expect((await studioState(page)).frames).toBe(before.frames);
  await page.evaluate(() => window.__hair!.setView('front'));

  await restoreContext(page);
  expect(await page.evaluate(() => window.__hair!.glError())).toBe(0);
  await expect(page.locator('#notice')).toContainText('view is back');
  const after = await studioState(page);
  expect(after.frames).toBeGreaterThan(before.frames);
  expect(after.hair).toEqual(before.hair);
  expect(after.camera).toEqual(before.camera);
  expect(await page.evaluate(() => window.__hair!.style())).toEqual(style);
  // Every strand sent again from the CPU copy, and the shadow maps built again.
  expect(await page.evaluate(() => window.__hair!.render.takeUploadedBytes())).toBeGreaterThanOrEqual(before.hair.points * 12);
  expect(await page.evaluate(() => window.__hair!.render.shadowRebuilds())).toBe(rebuilds + 1);
  expect(differingFraction(picture, await canvasPixels(page), 2)).toBeLessThan(0.001);

  // An edit after the restore draws as usual.
  const [wisp] = await someWisps(page);
  await page.evaluate((id) => window.__hair!.setWispParams(id, { maxOffset: 0.006 }), wisp!);
  await idle(page);
  expect(differingFraction(picture, await canvasPixels(page), 2)).toBeGreaterThan(0.001);
  expect(await page.evaluate(() => window.__hair!.glError())).toBe(0);
  expect(ownErrors(errors)).toEqual([]);
});

test('an edit made while the context is lost shows once it is back', async ({ page }) => {
  const { errors } = await openPreset(page, 'curly-short', 0.1);
  const [wisp] = await someWisps(page);
  const maxOffset = await page.evaluate((id) => window.__hair!.style().wisps.find((w) => w.id === id)!.params.maxOffset, wisp!);
  // The edit drawn the ordinary way, then taken back (same strand count, so the wisp keeps its rows).
  await page.evaluate((id) => window.__hair!.setWispParams(id, { maxOffset: 0.006 }), wisp!);
  await idle(page);
  const edited = await canvasPixels(page);
  await page.evaluate(([id, m]) => window.__hair!.setWispParams(id, { maxOffset: m }), [wisp!, maxOffset] as const);
  await idle(page);

  await loseContext(page);
  await page.evaluate((id) => window.__hair!.setWispParams(id, { maxOffset: 0.006 }), wisp!);
  await idle(page);
  await restoreContext(page);
  expect(await page.evaluate(() => window.__hair!.glError())).toBe(0);
  await expectMainThreadHair(page, [wisp!]);
  expect(differingFraction(edited, await canvasPixels(page), 2)).toBeLessThan(0.001);
  expect(ownErrors(errors)).toEqual([]);
});

test('a crashed hair worker is started again and the hair regrown', async ({ page }) => {
  const { errors } = await openPreset(page, 'curly-short', 0.1);
  const before = await studioState(page);
  expect(before.hair.inWorker).toBe(true);
  const wisps = await someWisps(page);
  await page.evaluate(() => window.__hair!.render.takeUploadedBytes());

  await page.evaluate(() => window.__hair!.crashWorker());
  await idle(page);
  expect(await page.evaluate(() => window.__hair!.workerRestarts())).toBe(1);
  const after = await studioState(page);
  expect(after.hair).toEqual(before.hair);
  // Regrown, not just kept: every wisp's rows were written again.
  expect(await page.evaluate(() => window.__hair!.render.takeUploadedBytes())).toBeGreaterThanOrEqual(before.hair.points * 12);
  await expectMainThreadHair(page, wisps);
  await expect(page.locator('#notice')).toContainText('started it again');

  // A crash while an edit is being generated: the edit still arrives and the studio goes quiet.
  await page.evaluate((id) => {
    window.__hair!.setWispParams(id, { maxOffset: 0.006 });
    window.__hair!.crashWorker();
  }, wisps[1]!);
  await idle(page);
  expect(await page.evaluate(() => window.__hair!.workerRestarts())).toBe(2);
  await expectMainThreadHair(page, wisps);

  // Later edits go through the new worker.
  const edited = await page.evaluate((id) => window.__hair!.wispPositions(id), wisps[2]!);
  await page.evaluate((id) => window.__hair!.setWispParams(id, { maxOffset: 0.007 }), wisps[2]!);
  await idle(page);
  expect(await page.evaluate((id) => window.__hair!.wispPositions(id), wisps[2]!)).not.toEqual(edited);
  await expectMainThreadHair(page, wisps);
  expect((await studioState(page)).hair.inWorker).toBe(true);
  expect(ownErrors(errors)).toEqual([
    'hair worker failed: crashed (test); started it again and regrowing the hair',
    'hair worker failed: crashed (test); started it again and regrowing the hair',
  ]);
});

test('a worker that keeps crashing gives way to generation on the main thread', async ({ page }) => {
  const { errors } = await openPreset(page, 'curly-short', 0.1);
  const before = await studioState(page);
  const wisps = await someWisps(page);
  await page.evaluate(() => {
    for (let i = 0; i < 4; i++) window.__hair!.crashWorker();
  });
  await idle(page);
  const after = await studioState(page);
  expect(after.hair).toEqual({ ...before.hair, inWorker: false });
  expect(await page.evaluate(() => window.__hair!.workerRestarts())).toBe(3);
  await expectMainThreadHair(page, wisps);
  await expect(page.locator('#notice')).toContainText('main thread');
  expect(ownErrors(errors).at(-1)).toMatch(/grows on the main thread/);
  // Editing still works.
  await page.evaluate((id) => window.__hair!.setWispParams(id, { maxOffset: 0.006 }), wisps[0]!);
  await idle(page);
  await expectMainThreadHair(page, wisps);
});
