import { expect, test } from '@playwright/test';
import { median, neighbourLieAngles } from '../tests/model/keyStrandLie';
import { arrowPoint, click, doc, docText, dragAlongArrow, editorState, growWispAt, press, toPage, type V3 } from './editing';
import { canvasPixels, differingFraction, idle, openStudio, studioState } from './studio';
import { addModifier, openWispPanel } from './wispPanel';

// The tools need room beside the head, as in edit.spec.ts.
test.use({ viewport: { width: 760, height: 560 } });

test('Fill covers the bald scalp with wisps lying like the ones grown by hand, in one undo step', async ({ page }) => {
  test.setTimeout(240_000);
  const { errors } = await openStudio(page, '/?style=empty');
  // Software rendering: half the strands, the same shapes (enough to see the scalp covered); points enough for
  // the curl added after the Fill to be round (about eight a turn: at the default 24 it draws a zigzag hatch).
  await page.evaluate(() => window.__hair!.setHair({ densityScale: 0.5, pointsPerStrand: 48 }));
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

  // A curl on every wisp at once: all selected (Ctrl+A), curl picked from the Wisp panel's Add menu.
  const filledText = await docText(page);
  const straight = await canvasPixels(page);
  const probes = [3, 3 + Math.floor(made / 3), 3 + Math.floor((2 * made) / 3), filled.wisps.length - 1].map((i) => filled.wisps[i]!.id);
  const uncurled = await page.evaluate((ids) => ids.map((id) => window.__hair!.wispPositions(id)!), probes);
  await press(page, 'Control+a');
  expect((await editorState(page)).wisps).toHaveLength(filled.wisps.length);
  await addModifier(page, await openWispPanel(page), 'curl');
  const curled = await doc(page);
  const curl = curled.wisps[0]!.modifiers.at(-1)!;
  if (curl.type !== 'curl') throw new Error(`the Add menu gave a ${curl.type}, not a curl`);
  expect(curled.wisps.every((w) => w.modifiers.length === 1 && JSON.stringify(w.modifiers[0]) === JSON.stringify(curl))).toBe(true);
  expect(await page.evaluate(() => window.__hair!.documents.steps())).toMatchObject({ undo: steps.undo + 2, redo: 0 });
  // The selection's key strands and marks off the picture, as before the curl.
  await press(page, 'Escape');
  // The strands wind round where they ran before: each point a curl radius off its old place, the offset turning all the way round.
  const after = await page.evaluate((ids) => ids.map((id) => window.__hair!.wispPositions(id)!), probes);
  const helices = probes.map((_, k) => curlAgainstPlain(uncurled[k]!, after[k]!, curled.hair.pointsPerStrand, curl.fadeIn, 0.1 / curl.turnsPer10cm));
  for (const h of helices) {
    expect(h.strands).toBeGreaterThan(50);
    expect(h.medianOffset / curl.radius).toBeGreaterThan(0.9);
    expect(h.medianOffset / curl.radius).toBeLessThan(1.1);
    expect(h.winding).toBeGreaterThan(0.95);
  }
  const changed = differingFraction(straight, await canvasPixels(page));
  expect(changed).toBeGreaterThan(0.1);
  test.info().annotations.push({ type: 'curl', description: `picture ${(changed * 100).toFixed(1)} % changed; ${helices.map((h) => `${(h.medianOffset * 1000).toFixed(2)} mm off, ${h.winding * h.strands} of ${h.strands} strands wind`).join('; ')}` });
  await expect(page.locator('#viewport canvas')).toHaveScreenshot('fill-curl.png');

  // Undo twice (the curl, then the Fill): the document exactly as it was before the Fill.
  await press(page, 'Control+z');
  expect(await docText(page)).toBe(filledText);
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

/**
 * How the strands of one wisp (`pointsPerStrand` points each, head space)
 * moved from `plain` to `curled`, past the curl's fade-in (m): the median
 * distance of a point from its old place, and the share of the strands
 * curled over a whole `turn` (m) or more whose offsets wind round (some
 * point opposite another, some square to it: a helix, not a planar wave or
 * a shift).
 */
function curlAgainstPlain(
  plain: readonly number[],
  curled: readonly number[],
  pointsPerStrand: number,
  fadeIn: number,
  turn: number,
): { strands: number; medianOffset: number; winding: number } {
  expect(curled.length).toBe(plain.length);
  const offsets: number[] = [];
  let strands = 0;
  let winding = 0;
  for (let s = 0; s < plain.length / (3 * pointsPerStrand); s++) {
    const directions: V3[] = [];
    let along = 0;
    for (let j = 1; j < pointsPerStrand; j++) {
      const o = (s * pointsPerStrand + j) * 3;
      along += Math.hypot(plain[o]! - plain[o - 3]!, plain[o + 1]! - plain[o - 2]!, plain[o + 2]! - plain[o - 1]!);
      if (along < fadeIn * 1.25) continue;
      const d: V3 = [curled[o]! - plain[o]!, curled[o + 1]! - plain[o + 1]!, curled[o + 2]! - plain[o + 2]!];
      const l = Math.hypot(...d);
      offsets.push(l);
      if (l > 0) directions.push([d[0] / l, d[1] / l, d[2] / l]);
    }
    // A short strand (the length variation, the hairline) may curl less than a turn.
    if (along < fadeIn * 1.25 + turn) continue;
    strands++;
    let opposite = false;
    let square = false;
    for (let a = 0; a < directions.length; a++) {
      for (let b = a + 1; b < directions.length; b++) {
        const c = directions[a]![0] * directions[b]![0] + directions[a]![1] * directions[b]![1] + directions[a]![2] * directions[b]![2];
        opposite ||= c < -0.8;
        square ||= Math.abs(c) < 0.25;
      }
    }
    if (opposite && square) winding++;
  }
  return { strands, medianOffset: median(offsets), winding: winding / strands };
}
