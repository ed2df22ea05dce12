import { expect, test, type Locator, type Page } from '@playwright/test';
import { click, doc, docText, editorState, press, toPage, type V3 } from './editing';
import { idle, openStudio } from './studio';
import { addModifier, openWispPanel, settled } from './wispPanel';

// Room for the Wisp panel beside the head: a small laptop window.
test.use({ viewport: { width: 760, height: 560 } });

const steps = (page: Page) => page.evaluate(() => window.__hair!.documents.steps());
const positions = (page: Page, id: string) => page.evaluate((w) => window.__hair!.wispPositions(w), id);
const arrivals = (page: Page) => page.evaluate(() => window.__hair!.takeStrandArrivals());
const stackOf = async (page: Page, id: string) => (await doc(page)).wisps.find((w) => w.id === id)!.modifiers;

/** Side view, two wisps grown with the Scalp tool, then the Style tool: their ids, the first grown first. */
async function twoWisps(page: Page): Promise<[string, string]> {
  await page.evaluate(() => window.__hair!.setView('side'));
  await idle(page);
  const box = (await page.locator('#viewport canvas').boundingBox())!;
  const ids: string[] = [];
  for (const [x, y] of [[0.5, 0.28], [0.65, 0.28]] as const) {
    await press(page, 's');
    await click(page, { x: box.x + box.width * x, y: box.y + box.height * y });
    await press(page, 'g');
    ids.push((await editorState(page)).wisps[0]!);
  }
  // New wisp leaves the Scalp tool on: the Style tool picks wisps.
  await press(page, 'v');
  expect(new Set(ids).size).toBe(2);
  return ids as [string, string];
}

/** Clicks a control point of the wisp's key strand with the Style tool (Shift adds the wisp to the selection). */
async function selectWisp(page: Page, id: string, shift = false): Promise<void> {
  const strand = (await doc(page)).wisps.find((w) => w.id === id)!.keyStrand;
  await click(page, await toPage(page, strand[2] as V3), shift ? ['Shift'] : []);
}

/** The folder of the modifier at `index` (0 first). */
const modifierFolder = (panel: Locator, index: number) => panel.locator(`.modifier-stack [data-modifier="${index}"]`);

/** A slider of a modifier, by its exact name in the panel. */
const slider = (folder: Locator, name: string) => folder.locator('.lil-controller').filter({ has: folder.page().locator('.lil-name', { hasText: new RegExp(`^${name.replace(/[()]/g, '\\$&')}$`) }) }).locator('.lil-slider');

test('a curl added in the Wisp panel, its radius dragged: only the selected wisp grows again, live, in one undo step', async ({ page }) => {
  const { errors } = await openStudio(page, '/?style=empty');
  const [selected, other] = await twoWisps(page);
  await selectWisp(page, selected);
  expect((await editorState(page)).wisps).toEqual([selected]);
  await arrivals(page); // starts listening
  const panel = await openWispPanel(page);
  const bare = await docText(page);

  await addModifier(page, panel, 'curl');
  expect(await stackOf(page, selected)).toEqual([{ type: 'curl', radius: 0.006, turnsPer10cm: 3, phaseSpread: 0.1, fadeIn: 0.02, profile: [[0, 1], [1, 1]] }]);
  expect(await stackOf(page, other)).toEqual([]);
  expect((await steps(page)).undoLabel).toBe('Add curl');
  expect(new Set(await arrivals(page))).toEqual(new Set([selected]));

  const folder = modifierFolder(panel, 0);
  await expect(folder.locator('.lil-title')).toHaveText('1 · curl');
  const radius = await settled(page, slider(folder, 'radius (mm)'));
  const before = { text: await docText(page), steps: await steps(page), selected: await positions(page, selected), other: await positions(page, other) };
  expect(before.selected).not.toBeNull();
  expect(before.other).not.toBeNull();

  // A real drag along the slider, from a fifth to three fifths of its width (0 … 30 mm).
  const y = radius.y + radius.height / 2;
  const x0 = radius.x + radius.width * 0.2;
  const x1 = radius.x + radius.width * 0.6;
  await page.mouse.move(x0, y);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(x0 + ((x1 - x0) * i) / 8, y);
  await idle(page);
  // Mid-drag: the selected wisp has grown again with the new radius; no undo step yet.
  const live = await positions(page, selected);
  expect(live).not.toEqual(before.selected);
  expect(await steps(page)).toEqual(before.steps);
  await page.mouse.up();
  await idle(page);

  const curl = (await stackOf(page, selected))[0] as { radius: number };
  expect(curl.radius).toBeGreaterThan(0.014);
  expect(curl.radius).toBeLessThan(0.022);
  expect(await stackOf(page, other)).toEqual([]);
  // Only the selected wisp's strands came back from the worker, while the slider moved; the other's are as they were, bit for bit.
  const came = await arrivals(page);
  expect(came.length).toBeGreaterThan(1);
  expect(new Set(came)).toEqual(new Set([selected]));
  expect(await positions(page, other)).toEqual(before.other);
  const after = await positions(page, selected);
  expect(after).toEqual(live);
  expect(after).toEqual(await page.evaluate((w) => window.__hair!.wispPositionsOnMainThread(w), selected));
  // The whole drag is one step.
  expect(await steps(page)).toEqual({ undo: before.steps.undo + 1, redo: 0, undoLabel: 'Curl radius' });

  await press(page, 'Control+z');
  expect(await docText(page)).toBe(before.text);
  expect(await positions(page, selected)).toEqual(before.selected);
  expect(new Set(await arrivals(page))).toEqual(new Set([selected]));
  await press(page, 'Control+z');
  expect(await docText(page)).toBe(bare);
  expect(errors).toEqual([]);
});

test('with two wisps selected: add, reorder, remove and the default stack, each one undo step', async ({ page }) => {
  const { errors } = await openStudio(page, '/?style=empty');
  const [first, second] = await twoWisps(page);
  await selectWisp(page, first);
  const panel = await openWispPanel(page);
  await addModifier(page, panel, 'curl');
  await addModifier(page, panel, 'wave');
  // The open panel covers the second wisp: fold it away to Shift+click that wisp, then open it again.
  await panel.locator('.lil-title').first().click();
  await expect(panel).toHaveClass(/lil-closed/);
  await settled(page, panel); // it folds with a transition
  await selectWisp(page, second, true);
  expect((await editorState(page)).wisps).toEqual([first, second]);
  await openWispPanel(page);
  const note = panel.locator('.modifier-note');
  await expect(note).toContainText('1 other selected wisp has another stack');
  const start = await docText(page);
  const undoSteps = (await steps(page)).undo;

  // Added to both; the first wisp's stack is shown.
  await addModifier(page, panel, 'clump');
  expect((await stackOf(page, first)).map((m) => m.type)).toEqual(['curl', 'wave', 'clump']);
  expect((await stackOf(page, second)).map((m) => m.type)).toEqual(['clump']);
  await expect(panel.locator('.modifier-stack > .lil-title')).toHaveText('Modifiers (3)');

  // ↑ on the wave: it runs before the curl (the second wisp has no wave there, and keeps its stack).
  await modifierFolder(panel, 1).getByRole('button', { name: /^Move wave up/ }).click();
  await idle(page);
  expect((await stackOf(page, first)).map((m) => m.type)).toEqual(['wave', 'curl', 'clump']);
  await expect(modifierFolder(panel, 0).locator('.lil-title')).toHaveText('1 · wave');
  expect((await steps(page)).undoLabel).toBe('Move wave up');

  // ✕ on the third modifier, a clump: the second wisp's clump is first in its stack, so it stays.
  await modifierFolder(panel, 2).getByRole('button', { name: 'Remove clump' }).click();
  await idle(page);
  expect((await stackOf(page, first)).map((m) => m.type)).toEqual(['wave', 'curl']);
  expect((await stackOf(page, second)).map((m) => m.type)).toEqual(['clump']);

  await panel.getByRole('button', { name: 'Use for new wisps' }).click();
  await idle(page);
  expect((await doc(page)).defaultModifiers).toEqual(await stackOf(page, first));
  await expect(panel.getByRole('button', { name: 'Use for new wisps' })).toBeDisabled();

  expect((await steps(page)).undo).toBe(undoSteps + 4);
  for (let i = 0; i < 4; i++) await press(page, 'Control+z');
  expect(await docText(page)).toBe(start);
  expect(errors).toEqual([]);
});

test('the wheel over the panels scrolls them and never changes a value', async ({ page }) => {
  await openStudio(page, '/?style=empty');
  const [selected] = await twoWisps(page);
  await selectWisp(page, selected);
  const panel = await openWispPanel(page);
  await addModifier(page, panel, 'curl');
  const before = await docText(page);
  const stepsBefore = (await steps(page)).undo;
  // Over every slider of the panels in turn, a notch each way, as a person scrolling past them would.
  const sliders = page.locator('#panels .lil-slider');
  const count = await sliders.count();
  expect(count).toBeGreaterThan(4);
  for (let i = 0; i < count; i++) {
    const box = await sliders.nth(i).boundingBox();
    if (!box || box.width === 0) continue;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.wheel(0, 120);
    await page.mouse.wheel(0, -120);
  }
  await idle(page);
  expect(await docText(page)).toBe(before);
  expect((await steps(page)).undo).toBe(stepsBefore);
});
