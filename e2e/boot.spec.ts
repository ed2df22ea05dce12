import { expect, test } from '@playwright/test';
import { MANNEQUIN_FINGERPRINT } from '../src/geometry/head/mannequin';
import { openPreset, openStudio, studioState } from './studio';

test('boots on the mannequin with no console or WebGL errors', async ({ page }) => {
  const { errors } = await openStudio(page);
  const state = await studioState(page);
  expect(state.head.key).toBe('mannequin-1');
  // The browser builds the very mesh Node builds: styles index its triangles.
  expect(state.head.fingerprint).toBe(MANNEQUIN_FINGERPRINT);
  expect(state.frames).toBeGreaterThan(0);
  expect(await page.evaluate(() => window.__hair!.glError())).toBe(0);
  await expect(page.getByTestId('status')).toContainText('triangles');
  expect(errors).toEqual([]);
});

test('draws on demand: an idle studio renders no frames', async ({ page }) => {
  await openPreset(page, 'curly-short', 0.2);
  const before = (await studioState(page)).frames;
  // Let several animation frames pass: a render loop would draw in each.
  await page.evaluate(
    () => new Promise<void>((resolve) => {
      let left = 6;
      const tick = (): void => (--left === 0 ? resolve() : void requestAnimationFrame(tick));
      requestAnimationFrame(tick);
    }),
  );
  expect((await studioState(page)).frames).toBe(before);
});

test('says so when WebGL2 is unavailable', async ({ page }) => {
  await page.addInitScript(() => {
    const original = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
      if (type === 'webgl2') return null;
      return (original as (...args: unknown[]) => unknown).call(this, type, ...rest);
    } as typeof original;
  });
  await page.goto('/');
  await page.waitForFunction(() => window.__hair !== undefined);
  await page.evaluate(() => window.__hair!.ready);
  const message = page.getByRole('alert');
  await expect(message).toBeVisible();
  await expect(message).toContainText('WebGL2');
  expect(await page.evaluate(() => window.__hair!.state())).toBeNull();
  await expect(page.locator('#viewport canvas')).toHaveCount(0);
});
