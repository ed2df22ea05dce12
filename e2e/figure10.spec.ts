import { expect, test, type Page } from '@playwright/test';
import { arrowPoint, click, doc, drag, dragAlongArrow, editorState, press, toPage, type V3 } from './editing';
import { idle, openStudio } from './studio';

// The paper's figure 10 styles made the way a person would: with the tools, by mouse and keyboard.
test.use({ viewport: { width: 760, height: 560 } });
test.setTimeout(240_000);

/** Covers the right half of the scalp with wisps: from each view, the Scalp tool clicks a grid of points and grows a wisp at each. */
async function growRightHalf(page: Page): Promise<void> {
  await press(page, 's');
  // A brush of about 2.5 cm: a wisp the size of the paper's.
  for (let i = 0; i < 5; i++) await press(page, ']');
  const box = (await page.locator('#viewport canvas').boundingBox())!;
  // The back view last: the wisp grown last, selected when the grid is done, falls down the back of the head.
  for (const view of ['top', 'front', 'side', 'back'] as const) {
    await page.evaluate((v) => window.__hair!.setView(v), view);
    await idle(page);
    for (let gy = 0.15; gy <= 0.76; gy += 0.12) {
      for (let gx = 0.3; gx <= 0.71; gx += 0.1) {
        const at = { x: box.x + box.width * gx, y: box.y + box.height * gy };
        const t = await page.evaluate(([x, y]) => window.__hair!.editor.scalpAt(x, y), [at.x, at.y] as const);
        if (t === null) continue;
        const c = await page.evaluate((tt) => window.__hair!.editor.centroid(tt), t);
        // This half, a brush's width from the parting (the other half comes by
        // mirroring); where every triangle under the brush has a wisp already,
        // New wisp just says so.
        if (c[0] < 0.02) continue;
        const owned = (await doc(page)).wisps.some((w) => w.triangles.includes(t));
        if (owned) continue;
        await press(page, 's');
        await click(page, at);
        await press(page, 'g');
      }
    }
  }
}

/** The parting: wisps along x = 0 from above with a smaller brush (they straddle the plane, so they are not mirrored). */
async function fillParting(page: Page): Promise<void> {
  await press(page, 's');
  for (let i = 0; i < 3; i++) await press(page, '[');
  const probes: V3[] = [];
  for (let z = -0.1; z <= 0.08; z += 0.02) probes.push([0, 0.2, z]);
  for (const [view, points] of [['top', probes], ['back', [0.12, 0.08, 0.04, 0, -0.04].map((y): V3 => [0, y, -0.2])]] as const) {
    await page.evaluate((v) => window.__hair!.setView(v), view);
    await idle(page);
    for (const p of points) await partingWisp(page, p);
  }
}

/** A wisp where head-space point p appears on screen, unless that scalp already grows hair. */
async function partingWisp(page: Page, p: V3): Promise<void> {
  const at = await toPage(page, p);
  const t = await page.evaluate(([x, y]) => window.__hair!.editor.scalpAt(x, y), [at.x, at.y] as const);
  if (t === null || (await doc(page)).wisps.some((w) => w.triangles.includes(t))) return;
  await press(page, 's');
  await click(page, at);
  await press(page, 'g');
}

async function selectPoint(page: Page, index: number): Promise<void> {
  const id = (await editorState(page)).wisps[0]!;
  const strand = (await doc(page)).wisps.find((w) => w.id === id)!.keyStrand;
  const at = await toPage(page, strand[index] as V3);
  await click(page, at);
  expect((await editorState(page)).point).toBe(index);
}

/**
 * Comb strokes over the head: from each view, strokes in screen space
 * (fractions of the view, start and end), each starting on the scalp so the
 * comb takes the drag rather than the camera.
 */
async function comb(page: Page, strokes: ReadonlyArray<readonly ['top' | 'side' | 'back' | 'front', number, number, number, number]>): Promise<void> {
  await press(page, 'c');
  const box = (await page.locator('#viewport canvas').boundingBox())!;
  let view = '';
  for (const [v, x0, y0, x1, y1] of strokes) {
    if (v !== view) {
      await page.evaluate((name) => window.__hair!.setView(name), v);
      await idle(page);
      view = v;
    }
    const from = { x: box.x + box.width * x0, y: box.y + box.height * y0 };
    if ((await page.evaluate(([x, y]) => window.__hair!.editor.scalpAt(x, y), [from.x, from.y] as const)) === null) continue;
    await drag(page, from, { x: box.x + box.width * x1, y: box.y + box.height * y1 }, 8);
  }
}

test('smooth medium length, made with the tools', async ({ page }) => {
  test.setTimeout(420_000);
  await openStudio(page, '/?style=empty');
  // Software rendering: a fifth of the strands, the same shapes.
  await page.evaluate(() => window.__hair!.setHair({ densityScale: 0.2 }));
  await growRightHalf(page);
  const wisps = (await doc(page)).wisps.length;
  expect(wisps).toBeGreaterThan(8);
  await press(page, 'v');
  // The wisp grown last is still selected: its tip pulled further down, so the hair is long enough to reach the jaw.
  const shaped = (await editorState(page)).wisps[0]!;
  const tip = async () => (await doc(page)).wisps.find((w) => w.id === shaped)!.keyStrand.at(-1) as V3;
  await selectPoint(page, 4);
  await dragAlongArrow(page, await toPage(page, await tip()), 0, 60);
  // That length for every wisp, then the left half by mirroring and the parting filled.
  await press(page, 'Control+c');
  await press(page, 'Control+a');
  await press(page, 'Control+v');
  await press(page, 'm');
  await press(page, 'Escape');
  expect((await doc(page)).wisps.length).toBeGreaterThan(wisps * 1.8);
  await fillParting(page);
  await press(page, 'Control+a');
  await press(page, 'Control+v');
  await press(page, 'Escape');
  // Combed into place with symmetry on (each stroke combs the other side too):
  // from the parting out and down over the top, down the sides, down the back.
  await press(page, 'l');
  for (let i = 0; i < 6; i++) await press(page, ']');
  const strokes: Array<['top' | 'side' | 'back', number, number, number, number]> = [];
  for (let y = 0.28; y <= 0.72; y += 0.11) strokes.push(['top', 0.5, y, 0.85, y + 0.02]);
  for (let x = 0.32; x <= 0.72; x += 0.1) strokes.push(['side', x, 0.2, x + 0.02, 0.6]);
  for (let x = 0.36; x <= 0.64; x += 0.07) strokes.push(['back', x, 0.18, x + (x - 0.5) * 0.3, 0.65]);
  await comb(page, strokes);
  await press(page, 'l');
  // The Style tool again: the comb's brush ring leaves the picture.
  await press(page, 'v');
  for (const view of ['side', 'back'] as const) {
    await page.evaluate((v) => window.__hair!.setView(v), view);
    await idle(page);
    await expect(page.locator('#viewport canvas')).toHaveScreenshot(`smooth-medium-by-tools-${view}.png`);
  }
});

test('curly short, made with the tools', async ({ page }) => {
  await openStudio(page, '/?style=empty');
  await page.evaluate(() => window.__hair!.setHair({ densityScale: 0.2 }));
  await growRightHalf(page);
  const wisps = (await doc(page)).wisps.length;
  await press(page, 'v');
  const shaped = (await editorState(page)).wisps[0]!;
  const strand = async () => (await doc(page)).wisps.find((w) => w.id === shaped)!.keyStrand;
  // Short hair sits on the head: the strand laid down first, point by point along the scalp normal
  // (each stops at the clearance above the skin), so the curls pasted everywhere hug the scalp.
  for (const index of [1, 2, 3]) {
    await selectPoint(page, index);
    await click(page, await arrowPoint(page, 1));
    await dragAlongArrow(page, await toPage(page, (await strand())[index] as V3), 1, -60);
  }
  // A curl: more control points, pushed alternately either way across the strand.
  // From the tip back, so the points already placed keep their numbers.
  for (const after of [3, 2, 1, 0]) {
    await selectPoint(page, after);
    await press(page, 'i');
  }
  const points = (await strand()).length;
  expect(points).toBe(9);
  for (let j = 2; j < points; j++) {
    await selectPoint(page, j);
    await dragAlongArrow(page, await arrowPoint(page, 2), 2, j % 2 ? 14 : -14);
  }
  // Short: the tip pulled back toward the root.
  await selectPoint(page, points - 1);
  await dragAlongArrow(page, await toPage(page, (await strand()).at(-1) as V3), 0, -20);
  await press(page, 'Control+c');
  await press(page, 'Control+a');
  await press(page, 'Control+v');
  await press(page, 'm');
  await press(page, 'Escape');
  await fillParting(page);
  await press(page, 'Control+a');
  await press(page, 'Control+v');
  await press(page, 'Escape');
  // Choe & Ko's offsets: curly wisps break up into curls.
  await page.locator('select[data-choice="distribution"]').selectOption('choe-ko');
  await idle(page);
  expect((await doc(page)).wisps.length).toBeGreaterThan(wisps * 1.8);
  for (const view of ['side', 'back'] as const) {
    await page.evaluate((v) => window.__hair!.setView(v), view);
    await idle(page);
    await expect(page.locator('#viewport canvas')).toHaveScreenshot(`curly-short-by-tools-${view}.png`);
  }
});
