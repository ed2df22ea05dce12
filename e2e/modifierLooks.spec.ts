import { expect, test, type Page } from '@playwright/test';
import { canvasPixels, differingFraction, idle, openStudio } from './studio';

/**
 * What each modifier looks like on a whole head: the smooth medium style
 * at a quarter of its density, every wisp given one modifier. Each picture is
 * a baseline (and the README's picture of that modifier), and each must
 * differ clearly from the same hair without it.
 */
test.use({ viewport: { width: 400, height: 400 } });
test.setTimeout(480_000);

const LOOKS: Record<string, unknown[]> = {
  plain: [],
  clump: [{ type: 'clump', amount: 0.9, variation: 0.1, profile: [[0, 0], [0.3, 0.6], [1, 1]] }],
  curl: [{ type: 'curl', radius: 0.008, turnsPer10cm: 2.5, phaseSpread: 0.1, fadeIn: 0.02, profile: [[0, 1], [1, 1]] }],
  wave: [{ type: 'wave', amplitude: 0.008, wavelength: 0.06, direction: 90, profile: [[0, 0.3], [1, 1]] }],
  frizz: [{ type: 'frizz', amplitude: 0.01, frequency: 6, fraction: 1, profile: [[0, 0], [0.5, 0.6], [1, 1]] }],
  cut: [{ type: 'cut', mode: 'plane', length: 0.1, plane: { origin: [0, 0.0, 0], normal: [0, -1, 0] } }],
  taper: [{ type: 'taper', profile: [[0, 1], [0.5, 0.9], [1, 0.05]] }],
};

/** The canvas after opening the style with `stack` on every wisp, seen from the side. */
async function look(page: Page, stack: unknown[]) {
  const problem = await page.evaluate(async (modifiers) => {
    const doc = await (await fetch('styles/smooth-medium.json')).json();
    doc.hair.densityScale = 0.25;
    // Enough points for a curl to be round (about six a turn).
    doc.hair.pointsPerStrand = 48;
    for (const wisp of doc.wisps) wisp.modifiers = modifiers;
    return window.__hair!.openStyle(doc);
  }, stack);
  expect(problem).toBeNull();
  await page.evaluate(() => window.__hair!.setView('side'));
  await idle(page);
  return canvasPixels(page);
}

test('each modifier changes the look of the whole head, as its picture shows', async ({ page }) => {
  await openStudio(page, '/?style=empty');
  const plain = await look(page, LOOKS.plain!);
  for (const [name, stack] of Object.entries(LOOKS)) {
    if (name === 'plain') continue;
    const shot = await look(page, stack);
    // Every modifier moves a visible share of the hair's pixels (frizz and taper change texture more than shape: less).
    expect(differingFraction(plain, shot), name).toBeGreaterThan(name === 'taper' || name === 'frizz' ? 0.01 : 0.04);
    await expect(page.locator('#viewport canvas')).toHaveScreenshot(`${name}.png`);
  }
});
