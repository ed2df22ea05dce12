import { expect, test } from '@playwright/test';
import { doc, growWispAt, press, toPage, type V3 } from './editing';
import { canvasPixels, differingFraction, idle, meanColour, openStudio, studioState } from './studio';

test('the head from the front', async ({ page }) => {
  await openStudio(page, '/?style=empty');
  await expect(page.locator('#viewport canvas')).toHaveScreenshot('head-front.png');
});

test('the head from the side', async ({ page }) => {
  await openStudio(page, '/?style=empty');
  await page.getByRole('button', { name: /Side/ }).click();
  await idle(page);
  const { camera } = await studioState(page);
  expect(camera.position[0]).toBeGreaterThan(0.5);
  await expect(page.locator('#viewport canvas')).toHaveScreenshot('head-side.png');
});

test('an orbit drag turns the view', async ({ page }) => {
  await openStudio(page, '/?style=empty');
  const before = await studioState(page);
  const pixelsBefore = await canvasPixels(page);
  const box = (await page.locator('#viewport canvas').boundingBox())!;
  await page.mouse.move(box.x + box.width * 0.3, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.3 + 120, box.y + box.height / 2, { steps: 6 });
  await page.mouse.up();
  await idle(page);
  const after = await studioState(page);
  // Dragging right swings the camera round to the head's right (−x) side.
  expect(after.camera.position[0]).toBeLessThan(before.camera.position[0] - 0.1);
  const distance = (p: number[]) => Math.hypot(p[0]! - after.camera.target[0], p[1]! - after.camera.target[1], p[2]! - after.camera.target[2]);
  expect(distance(after.camera.position)).toBeCloseTo(distance(before.camera.position), 3);
  expect(differingFraction(pixelsBefore, await canvasPixels(page))).toBeGreaterThan(0.05);
});

test('the wheel zooms toward the point under the pointer, not the middle of the view', async ({ page }) => {
  // Room beside the head, clear of the bars and panels.
  await page.setViewportSize({ width: 760, height: 560 });
  await openStudio(page, '/?style=empty');
  const box = (await page.locator('#viewport canvas').boundingBox())!;
  // A point on the cheek, off the middle of the view: it stays under the pointer as the view closes in.
  const point: [number, number, number] = [0.06, -0.03, 0.08];
  const before = await page.evaluate((p) => window.__hair!.editor.toPage(p), point);
  expect(Math.hypot(before.x - (box.x + box.width / 2), before.y - (box.y + box.height / 2))).toBeGreaterThan(40);
  const distance = async () => {
    const { camera } = await studioState(page);
    return Math.hypot(...camera.position.map((c, i) => c - camera.target[i]!));
  };
  const far = await distance();
  await page.mouse.move(before.x, before.y);
  for (let i = 0; i < 3; i++) await page.mouse.wheel(0, -200);
  await idle(page);
  expect(await distance()).toBeLessThan(far * 0.9);
  const after = await page.evaluate((p) => window.__hair!.editor.toPage(p), point);
  // Zoomed toward the middle, it would have moved outward by about as much as the view closed in.
  expect(Math.hypot(after.x - before.x, after.y - before.y)).toBeLessThan(12);
});

test('the orbit cannot lose the head', async ({ page }) => {
  await openStudio(page, '/?style=empty');
  const canvas = page.locator('#viewport canvas');
  const box = (await canvas.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  for (let i = 0; i < 30; i++) await page.mouse.wheel(0, 400);
  await idle(page);
  const far = await studioState(page);
  const distance = (s: typeof far) =>
    Math.hypot(...s.camera.position.map((p, i) => p - s.camera.target[i]!) as [number, number, number]);
  expect(distance(far)).toBeLessThanOrEqual(1.4 + 1e-6);
  for (let i = 0; i < 60; i++) await page.mouse.wheel(0, -400);
  await idle(page);
  expect(distance(await studioState(page))).toBeGreaterThanOrEqual(0.2 - 1e-6);
});

test('the scalp toggle tints the triangles hair grows on', async ({ page }) => {
  await openStudio(page, '/?style=empty');
  const crown = (png: Awaited<ReturnType<typeof canvasPixels>>) => meanColour(png, 0.46, 0.16, 0.54, 0.2);
  const chin = (png: Awaited<ReturnType<typeof canvasPixels>>) => meanColour(png, 0.47, 0.8, 0.53, 0.83);
  const before = await canvasPixels(page);
  await page.keyboard.press('t');
  await idle(page);
  expect((await studioState(page)).scalpTint).toBe(true);
  await expect(page.getByRole('button', { name: /^Tint/ })).toHaveAttribute('aria-pressed', 'true');
  const after = await canvasPixels(page);
  // The crown turns brown (red well above blue, darker); the chin stays skin.
  const [r0, , b0] = crown(before);
  const [r1, , b1] = crown(after);
  expect(r1 - b1).toBeGreaterThan(r0 - b0 + 20);
  expect(r1).toBeLessThan(r0);
  const chinBefore = chin(before);
  const chinAfter = chin(after);
  for (let c = 0; c < 3; c++) expect(Math.abs(chinAfter[c]! - chinBefore[c]!)).toBeLessThan(2);
  await page.getByRole('button', { name: /^Tint/ }).click();
  await idle(page);
  expect(differingFraction(before, await canvasPixels(page), 1)).toBe(0);
});

test('with wisps grown, the tint marks their triangles, so bare scalp stands out in it', async ({ page }) => {
  await openStudio(page, '/?style=empty');
  await page.evaluate(() => window.__hair!.setView('top'));
  await idle(page);
  const box = (await page.locator('#viewport canvas').boundingBox())!;
  const id = await growWispAt(page, { x: box.x + box.width * 0.5, y: box.y + box.height * 0.5 });
  const root = (await doc(page)).wisps.find((w) => w.id === id)!.keyStrand[0] as V3;
  // Hair hidden and nothing selected: only the tint and the marks colour the scalp.
  await press(page, 'h');
  await press(page, 'Escape');
  await press(page, 't');
  const png = await canvasPixels(page);
  const at = await toPage(page, root);
  const fx = (at.x - box.x) / box.width;
  const fy = (at.y - box.y) / box.height;
  const covered = meanColour(png, fx - 0.004, fy - 0.004, fx + 0.004, fy + 0.004);
  // Bare scalp: well away from the one wisp, toward the forehead.
  const bare = meanColour(png, 0.49, fy + 0.18, 0.51, fy + 0.2);
  // The tint is a warm brown (red well above green); a wisp's triangles are marked green-grey (green above red).
  expect(bare[0] - bare[1], 'bare scalp in the tint').toBeGreaterThan(20);
  expect(covered[1] - covered[0], "the wisp's triangles marked").toBeGreaterThan(5);
});

test('the view lies below the top bar at every window size, so no handle can hide under it', async ({ browser }) => {
  for (const [width, height] of [[1280, 800], [1024, 768], [760, 560], [400, 300]] as const) {
    const context = await browser.newContext({ viewport: { width, height } });
    const page = await context.newPage();
    await openStudio(page, '/?style=empty');
    const { bar, view } = await page.evaluate(() => ({
      bar: document.querySelector('#toolbar')!.getBoundingClientRect().bottom,
      view: document.querySelector('#viewport canvas')!.getBoundingClientRect().top,
    }));
    expect(view, `${width} x ${height}: the view's top against the bar's bottom`).toBeGreaterThanOrEqual(bar);
    // The head's crown is drawn in the view, below the bar.
    const crown = await page.evaluate(() => window.__hair!.editor.toPage([0, 0.118, 0]));
    expect(crown.y).toBeGreaterThan(bar);
    await context.close();
  }
});

test('follows the window size and caps the pixel ratio at 2', async ({ browser }) => {
  const context = await browser.newContext({ viewport: { width: 300, height: 200 }, deviceScaleFactor: 3 });
  const page = await context.newPage();
  await openStudio(page, '/?style=empty');
  const size = () =>
    page.evaluate(() => {
      const canvas = document.querySelector('#viewport canvas') as HTMLCanvasElement;
      // The view starts below the top bar.
      const below = Math.round(canvas.getBoundingClientRect().top);
      return { width: canvas.width, height: canvas.height, cssWidth: canvas.clientWidth, cssHeight: canvas.clientHeight + below, below };
    });
  const first = await size();
  expect(first.below).toBeGreaterThan(20);
  expect(first).toEqual({ width: 600, height: (200 - first.below) * 2, cssWidth: 300, cssHeight: 200, below: first.below });
  await page.setViewportSize({ width: 360, height: 240 });
  // Drawing-buffer height with the bar's rows added back: the window's height at twice the pixels.
  const whole = async () => {
    const now = await size();
    return { ...now, height: now.height + now.below * 2 };
  };
  await expect.poll(whole).toMatchObject({ width: 720, height: 480, cssWidth: 360, cssHeight: 240 });
  await idle(page);
  expect(await page.evaluate(() => window.__hair!.glError())).toBe(0);
  await context.close();
});
