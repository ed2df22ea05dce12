import { expect, test } from '@playwright/test';
import { PNG } from 'pngjs';
import { canvasPixels, idle, meanColour, openPreset } from './studio';

/**
 * WebGL2 draws into half-float targets only with EXT_color_buffer_float or
 * EXT_color_buffer_half_float, which some devices lack. This page hides
 * both, as such a device's browser does.
 */
test.describe('a browser whose WebGL cannot draw into float targets', () => {
  test.beforeEach(async ({ page }) => {
    await page.addInitScript(() => {
      const hidden = new Set(['EXT_color_buffer_float', 'EXT_color_buffer_half_float']);
      const proto = WebGL2RenderingContext.prototype;
      const getExtension = proto.getExtension;
      proto.getExtension = function (this: WebGL2RenderingContext, name: string) {
        return hidden.has(name) ? null : getExtension.call(this, name as never);
      } as typeof proto.getExtension;
      const supported = proto.getSupportedExtensions;
      proto.getSupportedExtensions = function (this: WebGL2RenderingContext) {
        return (supported.call(this) ?? []).filter((name) => !hidden.has(name));
      };
    });
  });

  test('still draws the head and the hair, without shadows, and the render panel says why', async ({ page }) => {
    const { errors } = await openPreset(page, 'curly-short', 0.1);
    expect(await page.evaluate(() => window.__hair!.glError()), 'no WebGL error').toBe(0);
    const shot = await canvasPixels(page);
    await test.info().attach('view', { body: await page.locator('#viewport canvas').screenshot(), contentType: 'image/png' });
    // The crown of curly short, in the middle of the view, is hair: dark brown, not the background nor black.
    const crown = meanColour(shot, 0.4, 0.25, 0.6, 0.35);
    const corner = meanColour(shot, 0, 0, 0.08, 0.08);
    expect(Math.max(...crown.map((c, i) => Math.abs(c - corner[i]!))), `the crown ${crown} is not the background ${corner}`).toBeGreaterThan(20);
    expect(Math.max(...crown), `the crown ${crown} is lit`).toBeGreaterThan(25);
    const shadows = page.locator('#render-panel .lil-controller').filter({ hasText: 'Self-shadowing' }).locator('input');
    await expect(shadows).toBeDisabled();
    await expect(shadows).not.toBeChecked();
    await expect(page.locator('#render-panel')).toContainText('cannot draw into floating-point targets');
    expect(errors, 'no console errors').toEqual([]);
  });

  test('every anti-aliasing mode and a PNG export still draw the hair', async ({ page }) => {
    const { errors } = await openPreset(page, 'curly-short', 0.1);
    const corner = meanColour(await canvasPixels(page), 0, 0, 0.08, 0.08);
    const hairShows = (shot: Parameters<typeof meanColour>[0], what: string): void => {
      const crown = meanColour(shot, 0.4, 0.25, 0.6, 0.35);
      expect(Math.max(...crown.map((c, i) => Math.abs(c - corner[i]!))), `${what}: the crown ${crown} is not the background ${corner}`).toBeGreaterThan(20);
    };
    // MSAA and supersampling draw into targets of their own.
    for (const mode of ['msaa4', 'ssaa2', 'fxaa', 'none'] as const) {
      await page.evaluate((m) => window.__hair!.render.setRender({ antiAliasing: m }), mode);
      await idle(page);
      expect(await page.evaluate(() => window.__hair!.glError()), `${mode}: no WebGL error`).toBe(0);
      hairShows(await canvasPixels(page), mode);
    }
    const probe = await page.evaluate(() => window.__hair!.render.exportPng(400, 400, 'solid', { withData: true }));
    expect(await page.evaluate(() => window.__hair!.glError()), 'export: no WebGL error').toBe(0);
    hairShows(PNG.sync.read(Buffer.from(probe.base64!, 'base64')), 'the exported PNG');
    expect(errors, 'no console errors').toEqual([]);
  });
});
