import { expect, test } from '@playwright/test';
import { median, neighbourLieAngles } from '../tests/model/keyStrandLie';
import { arrowPoint, click, doc, docText, dragAlongArrow, editorState, growWispAt, press, toPage, type V3 } from './editing';
import { idle, openStudio, studioState } from './studio';

// The tools need room beside the head, as in edit.spec.ts.
test.use({ viewport: { width: 760, height: 560 } });

test('Fill covers the bald scalp with wisps lying like the ones grown by hand, in one undo step', async ({ page }) => {
  test.setTimeout(240_000);
  const { errors } = await openStudio(page, '/?style=empty');
  // Software rendering: half the strands, the same shapes (enough to see the scalp covered).
  await page.evaluate(() => window.__hair!.setHair({ densityScale: 0.5 }));
  await page.evaluate(() => window.__hair!.setView('top'));
  await idle(page);

  // Three wisps grown by hand behind the crown, right of the parting (Scalp tool, click, G), where these head points are on screen.
  for (const p of [[0.035, 0.115, -0.03], [0.055, 0.1, -0.06], [0.015, 0.105, -0.065]] as V3[]) await growWispAt(page, await toPage(page, p));
  expect((await doc(page)).wisps).toHaveLength(3);

  // The last one shaped: its tip selected with the Style tool and dragged along the gizmo arrow drawn longest (the way it moves most on screen).
  await page.evaluate(() => window.__hair!.setView('back'));
  await idle(page);
  const shaped = (await editorState(page)).wisps[0]!;
  const strand = async () => (await doc(page)).wisps.find((w) => w.id === shaped)!.keyStrand;
  const tip = (await strand()).length - 1;
  await click(page, await toPage(page, (await strand())[tip] as V3));
  expect((await editorState(page)).point).toBe(tip);
  const g = (await page.evaluate(() => window.__hair!.editor.gizmo()))!;
  const origin = await toPage(page, g.at as V3);
  const onScreen = g.tips.map((t) => Math.hypot(t.x - origin.x, t.y - origin.y));
  const axis = onScreen.indexOf(Math.max(...onScreen));
  if (axis !== 0) await click(page, await arrowPoint(page, axis));
  expect((await editorState(page)).axis).toBe(axis);
  const before = (await strand())[tip]!;
  await dragAlongArrow(page, await toPage(page, before as V3), axis, 60);
  expect(Math.hypot(...(((await strand())[tip]!).map((x, k) => x - before[k]!) as V3))).toBeGreaterThan(0.01);
  await press(page, 'Escape');

  const unfilled = await docText(page);
  const steps = await page.evaluate(() => window.__hair!.documents.steps());
  const ownedBefore = JSON.parse(unfilled).wisps.reduce((n: number, w: { triangles: number[] }) => n + w.triangles.length, 0);
  await page.keyboard.press('f');
  // The notice goes after six seconds: read it before the new hair is drawn.
  const notice = (await editorState(page)).notice;
  await idle(page);
  const filled = await doc(page);
  const scalp = (await studioState(page)).head.scalpTriangles;
  const covered = new Set(filled.wisps.flatMap((w) => w.triangles)).size;
  expect(covered / scalp).toBeGreaterThanOrEqual(0.99);
  const made = filled.wisps.length - 3;
  expect(notice).toBe(`Filled ${(covered - ownedBefore).toLocaleString('en')} triangles with ${made} wisps.`);
  // Neighbouring key strands lie alike: degrees between tangents 2 cm from the root, each new wisp and its nearest.
  const angles = neighbourLieAngles(filled, new Set(filled.wisps.slice(3).map((w) => w.id)));
  expect(median(angles)).toBeLessThan(20);
  test.info().annotations.push({ type: 'fill', description: `${made} wisps, coverage ${((covered / scalp) * 100).toFixed(2)} %, lie median ${median(angles).toFixed(1)}°` });
  expect(await page.evaluate(() => window.__hair!.documents.steps())).toMatchObject({ undo: steps.undo + 1, redo: 0 });

  // A full head of hair from the side: no bald strips, nothing standing out.
  await page.evaluate(() => window.__hair!.setView('side'));
  await idle(page);
  await expect(page.locator('#viewport canvas')).toHaveScreenshot('fill.png');

  // One undo step: the document exactly as it was before the Fill.
  await press(page, 'Control+z');
  expect(await docText(page)).toBe(unfilled);

  // With scalp triangles selected, Fill covers only the free ones among them, in wisps of the size chosen.
  await page.locator('select[data-choice="fill-size"]').selectOption('1');
  await press(page, 's');
  await click(page, await toPage(page, [0.03, 0.1, 0.07]));
  const selected = (await editorState(page)).triangles;
  expect(selected.length).toBeGreaterThan(20);
  await press(page, 'f');
  const some = await doc(page);
  expect(new Set(some.wisps.slice(3).flatMap((w) => w.triangles))).toEqual(new Set(selected));
  expect(some.wisps.length).toBeGreaterThan(4);
  expect((await editorState(page)).triangles).toEqual([]);
  expect(errors).toEqual([]);
});
