import { expect, test, type Page } from '@playwright/test';
import type { PNG } from 'pngjs';
import { click, doc, editorState, press, toPage, type V3 } from './editing';
import { canvasPixels, differingAround, differingFraction, idle, openPreset } from './studio';

// Small, so that the full redraws each check is compared with stay quick in software.
test.use({ viewport: { width: 480, height: 400 } });

/** The largest change of any channel (0–255) within `r` pixels of (cx, cy), canvas pixels. */
function largestChange(a: PNG, b: PNG, cx: number, cy: number, r: number): number {
  let most = 0;
  for (let y = Math.max(0, Math.round(cy) - r); y <= Math.min(a.height - 1, Math.round(cy) + r); y++) {
    for (let x = Math.max(0, Math.round(cx) - r); x <= Math.min(a.width - 1, Math.round(cx) + r); x++) {
      const o = (y * a.width + x) * 4;
      for (let k = 0; k < 3; k++) most = Math.max(most, Math.abs(a.data[o + k]! - b.data[o + k]!));
    }
  }
  return most;
}

const layerDraws = (page: Page) => page.evaluate(() => window.__hair!.render.layerDraws());

/** The picture now, and the same view drawn again whole (head, hair and handles): they must be the same picture. */
async function againWhole(page: Page) {
  const kept = await canvasPixels(page);
  const before = await layerDraws(page);
  await page.evaluate(() => window.__hair!.render.redrawFull());
  await idle(page);
  const after = await layerDraws(page);
  expect(after.hair, 'the full redraw drew the hair').toBe(before.hair + 1);
  return { kept, whole: await canvasPixels(page) };
}

test.describe('what changes only the handles does not draw the hair again', () => {
  test('the brush ring, a selection and a key strand behind the head are drawn over the kept hair, as a full redraw draws them', async ({ page }) => {
    const { errors } = await openPreset(page, 'smooth-medium', 0.05);
    await page.evaluate(() => window.__hair!.setView('top'));
    await idle(page);
    const box = (await page.locator('#viewport canvas').boundingBox())!;
    const at = { x: box.x + box.width * 0.55, y: box.y + box.height * 0.35 };
    expect(await page.evaluate(([x, y]) => window.__hair!.editor.scalpAt(x, y), [at.x, at.y] as const)).not.toBeNull();
    await press(page, 's');
    const bare = await canvasPixels(page);

    // The ring follows the pointer: each move draws the handles alone.
    let before = await layerDraws(page);
    await page.mouse.move(at.x - 6, at.y);
    await idle(page);
    await page.mouse.move(at.x, at.y);
    await idle(page);
    let after = await layerDraws(page);
    expect(after.hair, 'a ring move drew no hair').toBe(before.hair);
    expect(after.head, 'nor the head').toBe(before.head);
    expect(after.overlay).toBeGreaterThanOrEqual(before.overlay + 1);
    let { kept, whole } = await againWhole(page);
    expect(differingAround(bare, kept, at.x - box.x, at.y - box.y, 30), 'the ring shows').toBeGreaterThan(0);
    expect(differingFraction(kept, whole, 2), 'ring over the kept hair = the whole frame').toBe(0);

    // A click selects a patch: its marks are the head's colours, so the head is drawn again, the hair not.
    before = await layerDraws(page);
    await click(page, at);
    after = await layerDraws(page);
    expect((await editorState(page)).triangles.length).toBeGreaterThan(0);
    expect(after.hair, 'a selection drew no hair').toBe(before.hair);
    expect(after.head).toBe(before.head + 1);
    ({ kept, whole } = await againWhole(page));
    expect(differingFraction(kept, whole, 2), 'marks and ring over the kept hair = the whole frame').toBe(0);

    // A wisp at the back of the head, picked by its key strand seen from behind: seen from the front, the
    // head hides it, and it must stay faint: handles are tested against the kept head's depth.
    await page.evaluate(() => window.__hair!.setView('back'));
    await idle(page);
    await press(page, 'v');
    const centre = { x: box.x + box.width * 0.5, y: box.y + box.height * 0.5 };
    let back: { id: string; at: { x: number; y: number }; off: number } = { id: '', at: centre, off: Infinity };
    for (const wisp of (await doc(page)).wisps) {
      const at = await toPage(page, wisp.keyStrand[1] as V3);
      const off = Math.hypot(at.x - centre.x, at.y - centre.y);
      if (off < back.off) back = { id: wisp.id, at, off };
    }
    await click(page, back.at);
    expect((await editorState(page)).wisps).toHaveLength(1);
    await page.evaluate(() => window.__hair!.setView('front'));
    await idle(page);
    await press(page, 's');
    expect((await editorState(page)).wisps, 'the wisp stays selected').toHaveLength(1);
    before = await layerDraws(page);
    await page.mouse.move(box.x + box.width * 0.5, box.y + box.height * 0.2);
    await idle(page);
    after = await layerDraws(page);
    expect(after.overlay).toBeGreaterThan(before.overlay);
    expect(after.hair, 'a ring move drew no hair').toBe(before.hair);
    ({ kept, whole } = await againWhole(page));
    expect(differingFraction(kept, whole, 2), 'key strand and ring over the kept frame = the whole frame').toBe(0);

    // Where the head hides the key strand it shows faint (BEHIND_HEAD_OPACITY), as before the layers:
    // it changes the picture there by 30–45 levels; drawn in sight, untested against the head's
    // depth, it changed it by 80–110 here.
    const strand = (await doc(page)).wisps.find((w) => w.id === (back.id as string))!;
    await page.mouse.move(box.x + 4, box.y + box.height - 4);
    await idle(page);
    const withStrand = await canvasPixels(page);
    await press(page, 'Escape');
    expect((await editorState(page)).wisps).toEqual([]);
    const without = await canvasPixels(page);
    const changes: number[] = [];
    for (const point of strand.keyStrand.slice(0, 3)) {
      const at = await toPage(page, point as V3);
      changes.push(largestChange(withStrand, without, at.x - box.x, at.y - box.y, 2));
    }
    expect(Math.max(...changes), 'the hidden key strand stays faint').toBeLessThan(60);
    expect(Math.min(...changes), 'but shows').toBeGreaterThan(10);
    expect(await page.evaluate(() => window.__hair!.glError())).toBe(0);
    expect(errors).toEqual([]);
  });
});
