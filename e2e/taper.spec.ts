import { expect, test, type Page } from '@playwright/test';
import { canvasPixels, differingFraction, idle, openStudio } from './studio';

type Knot = [number, number];

/**
 * One long wisp of the long-straight style, seen from the side against the
 * background, drawn with the taper modifier's profile (`null`: no taper
 * modifier, the renderer's default 1 → 0.35). The hair is near white and
 * unshadowed, so the light it adds to the background is its coverage.
 */
async function showWisp(page: Page, taper: Knot[] | null, strandWidth: number, densityScale: number): Promise<void> {
  const problem = await page.evaluate(
    async ([profile, width, scale]) => {
      const doc = await (await fetch('styles/long-straight.json')).json();
      doc.wisps = doc.wisps.filter((w: { id: string }) => w.id === 'w99');
      doc.wisps[0].modifiers = profile ? [{ type: 'taper', profile }] : [];
      doc.hair = { ...doc.hair, strandWidth: width, densityScale: scale, colour: '#f0f0f0' };
      return window.__hair!.openStyle(doc);
    },
    [taper, strandWidth, densityScale] as const,
  );
  expect(problem).toBeNull();
  await idle(page);
  // The wisp hangs straight from above the ear (y = 6 cm) to below the jaw (y = −34 cm).
  await page.evaluate(() => window.__hair!.render.setCamera([0.67, -0.25, -0.06], [0.07, -0.25, -0.06]));
  await idle(page);
}

/** Mean linear light of the scene over the rows where the wisp's last third hangs (nothing else is there). */
async function lowerThird(page: Page): Promise<number> {
  return page.evaluate(() => {
    const render = window.__hair!.render;
    const top = Math.round(render.project([0.07, -0.2, -0.06])[1]);
    const bottom = Math.max(0, Math.round(render.project([0.07, -0.37, -0.06])[1]));
    const [r, g, b] = render.sceneMean({ x: 0, y: bottom, width: 400, height: top - bottom });
    return (r + g + b) / 3;
  });
}

/** The same rows with the hair hidden: the background alone. */
async function background(page: Page): Promise<number> {
  await page.keyboard.press('h');
  await idle(page);
  const light = await lowerThird(page);
  await page.keyboard.press('h');
  await idle(page);
  return light;
}

const FLAT: Knot[] = [
  [0, 1],
  [1, 1],
];
const FINE: Knot[] = [
  [0, 1],
  [1, 0.05],
];

test.describe('per-wisp taper', () => {
  for (const [primitive, width, density] of [
    // The style's own width: every strand under a pixel, drawn as lines whose coverage follows the taper.
    ['lines', 8e-5, 0.5],
    // The coarsest strand a style may have, over a pixel wide at the root here: ribbons, whose width follows the taper.
    ['ribbons', 1e-3, 0.1],
  ] as const) {
    test(`a wisp is drawn with its taper modifier's profile (${primitive})`, async ({ page }) => {
      const { errors } = await openStudio(page, '/?style=empty');
      await page.evaluate(() => window.__hair!.render.setRender({ antiAliasing: 'none', shadows: false }));

      await showWisp(page, FLAT, width, density);
      expect(await page.evaluate(() => window.__hair!.render.primitive())).toBe(primitive);
      const flatPicture = await canvasPixels(page);
      const flat = await lowerThird(page);
      const empty = await background(page);
      await showWisp(page, null, width, density);
      const standard = await lowerThird(page);
      await showWisp(page, FINE, width, density);
      const fine = await lowerThird(page);
      const finePicture = await canvasPixels(page);

      // Fine tips leave the lower part of the wisp dim: visibly different pictures.
      expect(differingFraction(flatPicture, finePicture, 4)).toBeGreaterThan(0.005);
      // The light the hair adds follows its width toward the tips: flat (1 → 1) > the default (1 → 0.35) > fine (1 → 0.05).
      expect(fine - empty).toBeGreaterThan(0);
      expect(flat - empty).toBeGreaterThan((standard - empty) * 1.15);
      expect(standard - empty).toBeGreaterThan((fine - empty) * 1.15);
      expect(await page.evaluate(() => window.__hair!.glError())).toBe(0);
      expect(errors).toEqual([]);
    });
  }
});
