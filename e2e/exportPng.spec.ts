import { mkdirSync, writeFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { PNG } from 'pngjs';
import { canvasPixels, differingFraction, idle, meanColour, openPreset } from './studio';

// Software WebGL: a small view and sparse hair keep each export to a second or two.
test.use({ viewport: { width: 320, height: 240 } });

type Background = 'transparent' | 'solid';

async function exportPng(page: Page, width: number, height: number, background: Background, extra: { withData?: boolean; tileLimit?: number } = {}) {
  return page.evaluate(([w, h, b, e]) => window.__hair!.render.exportPng(w, h, b, e), [width, height, background, extra] as const);
}

/** The exported file, decoded; also kept in scratch/ (ignored by git) for looking at. */
function decode(base64: string | undefined, keepAs: string): PNG {
  // A PNG file's first eight bytes (its signature), in base64.
  expect(base64, 'the export handed back a PNG file').toMatch(/^iVBORw0KGgo/);
  const bytes = Buffer.from(base64!, 'base64');
  mkdirSync('scratch/export-png', { recursive: true });
  writeFileSync(`scratch/export-png/${keepAs}`, bytes);
  return PNG.sync.read(bytes);
}

/** The view, after the export's own redraw has settled: it must be what it was. */
async function expectScreenUnchanged(page: Page, before: PNG): Promise<void> {
  await idle(page);
  expect(await page.evaluate(() => window.__hair!.glError())).toBe(0);
  expect(differingFraction(await canvasPixels(page), before, 0)).toBe(0);
}

test.describe('PNG export', () => {
  test.beforeEach(async ({ page }) => {
    await openPreset(page, 'smooth-medium', 0.1);
  });

  test('a solid export has the size asked for, opaque, and looks like the view', async ({ page }) => {
    const before = await canvasPixels(page);
    // Twice the view's size (the view is the window less the top bar): the same framing.
    const width = before.width * 2;
    const height = before.height * 2;
    const probe = await exportPng(page, width, height, 'solid', { withData: true });
    expect(probe).toMatchObject({ width, height, pngSignature: true, cornerAlpha: 255, centreAlpha: 255 });
    expect(probe.bytes).toBeGreaterThan(1000);
    const png = decode(probe.base64, 'solid-twice.png');
    for (let i = 3; i < png.data.length; i += 4) if (png.data[i] !== 255) throw new Error(`alpha ${png.data[i]} at pixel ${(i - 3) / 4}`);
    // The same picture as the screen at twice its size: background, face and hair where they are on screen.
    // (Means over regions: the export resolves single strands the screen blurs together.)
    for (const [x0, y0, x1, y1] of [[0, 0, 0.15, 0.15], [0.45, 0.45, 0.55, 0.55], [0.4, 0.12, 0.6, 0.22], [0.3, 0.3, 0.36, 0.8], [0.64, 0.3, 0.7, 0.8]] as const) {
      const shown = meanColour(before, x0, y0, x1, y1);
      const exported = meanColour(png, x0, y0, x1, y1);
      for (let c = 0; c < 3; c++) expect(Math.abs(shown[c]! - exported[c]!), `channel ${c} of [${x0}, ${y0}, ${x1}, ${y1}]`).toBeLessThan(6);
    }
    await expectScreenUnchanged(page, before);
  });

  test('a transparent export is clear around the head and opaque on it', async ({ page }) => {
    const before = await canvasPixels(page);
    const probe = await exportPng(page, 300, 500, 'transparent', { withData: true });
    expect(probe).toMatchObject({ width: 300, height: 500, pngSignature: true, cornerAlpha: 0, centreAlpha: 255 });
    const png = decode(probe.base64, 'transparent-300x500.png');
    let clear = 0;
    let partial = 0;
    for (let i = 3; i < png.data.length; i += 4) {
      if (png.data[i] === 0) clear++;
      else if (png.data[i]! < 255) partial++;
    }
    // Background around the head, and strands and edges partly covering their pixels.
    expect(clear / (300 * 500)).toBeGreaterThan(0.3);
    expect(partial).toBeGreaterThan(500);
    await expectScreenUnchanged(page, before);
  });

  test('a picture drawn in tiles is the picture drawn whole', async ({ page }) => {
    const whole = decode((await exportPng(page, 210, 155, 'transparent', { withData: true })).base64, 'whole-210x155.png');
    // Scene tiles of at most 128 px: 4 x 3 tiles of 53 x 52 pictures, the last column and row cut to the picture.
    const tiled = decode((await exportPng(page, 210, 155, 'transparent', { withData: true, tileLimit: 128 })).base64, 'tiled-210x155.png');
    // Only rounding apart: no seams, no tile drawn at another scale (strand widths follow each tile's projection).
    let largest = 0;
    for (let i = 0; i < whole.data.length; i++) largest = Math.max(largest, Math.abs(whole.data[i]! - tiled.data[i]!));
    expect(largest).toBeLessThanOrEqual(16);
  });

  test('strands are sized in the export’s own pixels: ribbons where they are wider than one of its pixels', async ({ page }) => {
    // Close behind the head: the strands are under a pixel wide on the 320 x 240 screen, over one at 640 x 480 supersampled.
    await page.evaluate(() => window.__hair!.render.setCamera([0, 0.05, -0.26], [0, 0.05, 0]));
    await idle(page);
    expect(await page.evaluate(() => window.__hair!.render.primitive())).toBe('lines');
    const before = await canvasPixels(page);
    expect((await exportPng(page, 640, 480, 'solid')).primitive).toBe('ribbons');
    expect((await exportPng(page, 160, 120, 'solid')).primitive).toBe('lines');
    await expectScreenUnchanged(page, before);
    expect(await page.evaluate(() => window.__hair!.render.primitive())).toBe('lines');
  });

  test('a size out of range is refused with its reason; the view goes on', async ({ page }) => {
    const before = await canvasPixels(page);
    const refused = await page.evaluate(() => window.__hair!.render.exportPng(5000, 480, 'solid').then(() => null, (error: Error) => error.message));
    expect(refused).toBe('A PNG export is 16 to 4096 pixels on each side, in whole pixels; 5000 × 480 is not.');
    await expectScreenUnchanged(page, before);
    await page.evaluate(() => window.__hair!.setView('side'));
    await idle(page);
    expect(differingFraction(await canvasPixels(page), before)).toBeGreaterThan(0.01);
    expect(await page.evaluate(() => window.__hair!.glError())).toBe(0);
  });
});
