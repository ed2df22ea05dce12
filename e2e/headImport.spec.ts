import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { expect, test, type Page } from '@playwright/test';
import { drag, growWispAt, press } from './editing';
import { canvasPixels, dropFile, idle, meanColour, objFile, openStudio, restarted, studioState } from './studio';

const DATA = resolve(process.cwd(), '../shared/data');
const HEAD = resolve(DATA, 'heads/LeePerrySmith.glb');
if (!existsSync(HEAD)) console.log(`head import tests with the scanned head skip: ${HEAD} is absent`);


/** The Head panel's control named `name`: its menu, or its number field. */
function headControl(page: Page, name: string, kind: 'select' | 'input' = 'select') {
  return page.locator('#head-panel .lil-controller').filter({ has: page.locator('.lil-name', { hasText: name }) }).locator(kind).first();
}

test.describe('your own head', () => {
  test.skip(!existsSync(HEAD), 'needs ../shared/data/heads/LeePerrySmith.glb');
  // Wide enough that the panels leave the middle of the view free to click.
  test.use({ viewport: { width: 800, height: 600 } });

  test('the scanned head imports, its scalp is painted, and a wisp grows on it', async ({ page }) => {
    test.setTimeout(240_000);
    const { errors } = await openStudio(page, '/?style=empty');
    await restarted(page, () => dropFile(page, readFileSync(HEAD), 'LeePerrySmith.glb'));
    const state = await studioState(page);
    expect(state.head.key).toMatch(/^imported-[0-9a-f]{8}-1$/);
    // One studio on the page, the first one gone with everything it built: one view, one of each bar and overlay,
    // and a shortcut acts once (two studios' keys would toggle the hair off and on again).
    for (const selector of ['#viewport canvas', '#help', '#drop-target', '#toolbar button[data-command="hair"]', '#tools button[data-command="wisp-mirror"]']) {
      expect(await page.locator(selector).count(), selector).toBe(1);
    }
    await press(page, 'h');
    await expect(page.locator('#toolbar button[data-command="hair"]')).toHaveAttribute('aria-pressed', 'false');
    await press(page, 'h');
    await expect(page.locator('#toolbar button[data-command="hair"]')).toHaveAttribute('aria-pressed', 'true');
    expect(state.head.triangles).toBeGreaterThan(17_000);
    expect(state.head.scalpTriangles).toBeGreaterThan(1_000);
    await expect(page.locator('#head-panel')).toBeVisible();
    // Its triangles are not laid out in mirror pairs: Mirror is off, and says why.
    const mirror = page.locator('button[data-command="wisp-mirror"]');
    await expect(mirror).toBeDisabled();
    await expect(mirror).toHaveAttribute('title', /no mirror images/);

    // Erase a patch of scalp on the upper left side and keep it: the head comes back with that scalp.
    const left = await page.evaluate(() => window.__hair!.scalp.paint([0.06, 0.09, -0.02], 20, true));
    expect(left).toBeLessThan(state.head.scalpTriangles);
    await restarted(page, () => page.evaluate(() => window.__hair!.scalp.apply()));
    expect((await studioState(page)).head.scalpTriangles).toBe(left);

    // A wisp grown on the side of the head, as on the mannequin.
    await page.evaluate(() => window.__hair!.setView('top'));
    await idle(page);
    const box = (await page.locator('#viewport canvas').boundingBox())!;
    // Scalp seen from above, where no panel covers the view.
    let at: { x: number; y: number } | null = null;
    for (let gy = 0.45; gy < 0.7 && !at; gy += 0.05) {
      for (let gx = 0.45; gx < 0.56 && !at; gx += 0.05) {
        const p = { x: box.x + box.width * gx, y: box.y + box.height * gy };
        if ((await page.evaluate(([x, y]) => window.__hair!.editor.scalpAt(x, y), [p.x, p.y] as const)) !== null) at = p;
      }
    }
    expect(at, 'some scalp in the top view').not.toBeNull();
    // A brush of about 2.5 cm, so the wisp is a tuft one can see.
    await press(page, 's');
    for (let i = 0; i < 12; i++) await press(page, ']');
    await growWispAt(page, at!);
    await idle(page);
    const grown = await studioState(page);
    expect(grown.style.wisps).toBe(1);
    expect(grown.hair.strands).toBeGreaterThan(50);
    expect(await page.evaluate(() => window.__hair!.glError())).toBe(0);
    // The hair itself, not the wisp's handles.
    await press(page, 'Escape');
    await page.evaluate(() => window.__hair!.setView('side'));
    await idle(page);
    await expect(page.locator('#viewport canvas')).toHaveScreenshot('lee-perry-smith-wisp.png');

    // A style made on the mannequin says it was made on another head.
    const problem = await page.evaluate(async () => {
      const doc = await (await fetch('styles/short-crop.json')).json();
      return window.__hair!.openStyle(doc);
    });
    expect(problem).toMatch(/made on head "mannequin" version 1, but the loaded head is "imported-/);
    // Nothing of the studios taken down spoke up after they were gone.
    expect(errors).toEqual([]);
  });
});

test.describe('a head from a z-up tool', () => {
  test.skip(!existsSync(HEAD), 'needs ../shared/data/heads/LeePerrySmith.glb');
  test.use({ viewport: { width: 800, height: 600 } });

  test('stands up on its own, shows its up axis, and the Head panel turns it', async ({ page }) => {
    test.setTimeout(300_000);
    await openStudio(page, '/?style=empty');
    await restarted(page, () => dropFile(page, readFileSync(HEAD), 'LeePerrySmith.glb'));
    const upright = await studioState(page);
    // The same head as a Blender OBJ export writes it by default for z up: (x, y, z) → (x, −z, y), in centimetres.
    const { readHeadFile } = await import('../src/io/head/readHeadFile');
    const raw = await readHeadFile(new Uint8Array(readFileSync(HEAD)), 'LeePerrySmith.glb');
    await restarted(page, () => dropFile(page, objFile(raw, (x, y, z) => [x * 100, -z * 100, y * 100]), 'lee-z-up.obj'));
    const stood = await studioState(page);
    expect(stood.head.key).toMatch(/^imported-[0-9a-f]{8}-pz0-1$/);
    // Placed as the upright file was: the same scalp guessed, triangle for triangle.
    expect([stood.head.triangles, stood.head.scalpTriangles]).toEqual([upright.head.triangles, upright.head.scalpTriangles]);
    const control = (name: string) => headControl(page, name);
    await expect(control('Up axis (file)')).toHaveValue('+z');
    // Turned by hand the wrong way, the head lies on its side and its scalp guess is another; turned back, it is the upright head again.
    await restarted(page, () => control('Turn').selectOption({ label: '90°' }));
    const turned = await studioState(page);
    expect(turned.head.key).toMatch(/-pz90-1$/);
    await expect(control('Turn')).toHaveValue('90°');
    expect(turned.head.scalpTriangles).not.toBe(upright.head.scalpTriangles);
    await restarted(page, () => control('Turn').selectOption({ label: '0°' }));
    expect((await studioState(page)).head.scalpTriangles).toBe(upright.head.scalpTriangles);

    // Sized by hand, a tenth bigger: another head, named so, its triangles and scalp as before and every extent a tenth longer.
    const number = (name: string) => headControl(page, name, 'input');
    await expect(number('Size (%)')).toHaveValue('100');
    await restarted(page, async () => {
      await number('Size (%)').fill('110');
      await number('Size (%)').press('Enter');
    });
    const sized = await studioState(page);
    expect(sized.head.key).toMatch(/^imported-[0-9a-f]{8}-pz0-a1100_0_0-1$/);
    expect([sized.head.triangles, sized.head.scalpTriangles]).toEqual([upright.head.triangles, upright.head.scalpTriangles]);
    sized.head.size.forEach((s, c) => expect(s / upright.head.size[c]!).toBeCloseTo(1.1, 3));
    await expect(number('Size (%)')).toHaveValue('110');

    // With changes not saved to a file, another size asks first; kept, the studio stays and the panel shows the head it is on.
    await page.evaluate(() => window.__hair!.setHair({ seed: 5 }));
    await number('Size (%)').fill('120');
    await number('Size (%)').press('Enter');
    await page.getByRole('button', { name: 'Keep my style' }).click();
    await expect(number('Size (%)')).toHaveValue('110');
    expect((await studioState(page)).head.key).toBe(sized.head.key);
  });
});

test.describe('a head saved with another up axis', () => {
  test.skip(!existsSync(HEAD), 'needs ../shared/data/heads/LeePerrySmith.glb');
  test.use({ viewport: { width: 800, height: 600 } });

  test('comes in upright at the same size, whichever of its axes is up, and says which', async ({ page }) => {
    test.setTimeout(420_000);
    const { readHeadFile } = await import('../src/io/head/readHeadFile');
    const { orientationMatrix } = await import('../src/geometry/head/headOrientation');
    const raw = await readHeadFile(new Uint8Array(readFileSync(HEAD)), 'LeePerrySmith.glb');
    await openStudio(page, '/?style=empty');
    await restarted(page, () => dropFile(page, readFileSync(HEAD), 'LeePerrySmith.glb'));
    const upright = await studioState(page);
    const control = headControl(page, 'Up axis (file)');
    // +y is the file as it is, +z the Blender export above; here the other four, each written as a tool with that axis up would.
    for (const up of ['+x', '-x', '-y', '-z'] as const) {
      const r = orientationMatrix({ up, turn: 0 });
      // The file's coordinates: the inverse (the transpose) of the turn that stands it up.
      const file = objFile(raw, (x, y, z) => [r[0]! * x + r[1]! * y + r[2]! * z, r[4]! * x + r[5]! * y + r[6]! * z, r[8]! * x + r[9]! * y + r[10]! * z]);
      await restarted(page, () => dropFile(page, file, `lee-${up}.obj`));
      const stood = await studioState(page);
      await expect(control, up).toHaveValue(up);
      expect([stood.head.triangles, stood.head.scalpTriangles], up).toEqual([upright.head.triangles, upright.head.scalpTriangles]);
      stood.head.size.forEach((s, c) => expect(Math.abs(s - upright.head.size[c]!), `${up}: extent ${c}`).toBeLessThan(1e-4));
    }
  });
});

test.describe('a head and a groom from one scene', () => {
  test.skip(!existsSync(HEAD), 'needs ../shared/data/heads/LeePerrySmith.glb');
  test.use({ viewport: { width: 800, height: 600 } });

  test('the groom takes the head’s own transform, and the Groom panel can fit it by guesses instead', async ({ page }) => {
    test.setTimeout(240_000);
    const { readHeadFile } = await import('../src/io/head/readHeadFile');
    const { writeHair } = await import('../src/io/groom/writeHair');
    const raw = await readHeadFile(new Uint8Array(readFileSync(HEAD)), 'LeePerrySmith.glb');
    // Both files in one scene's frame: z up, centimetres, 40 cm off the origin.
    const toScene = (x: number, y: number, z: number) => [x * 100 + 40, -z * 100, y * 100];
    // Strands from the top of the head (its highest triangles), 3 cm straight up in the scene, rooted on the skin.
    const points: number[] = [];
    let [low, high] = [Infinity, -Infinity];
    for (let i = 1; i < raw.positions.length; i += 3) [low, high] = [Math.min(low, raw.positions[i]!), Math.max(high, raw.positions[i]!)];
    for (let t = 0; t < raw.indices.length / 3 && points.length < 300 * 6; t++) {
      const c = [0, 1, 2].map((k) => (raw.positions[raw.indices[t * 3]! * 3 + k]! + raw.positions[raw.indices[t * 3 + 1]! * 3 + k]! + raw.positions[raw.indices[t * 3 + 2]! * 3 + k]!) / 3);
      if (c[1]! < high - 0.1 * (high - low)) continue;
      const root = toScene(c[0]!, c[1]!, c[2]!);
      points.push(...root, root[0]!, root[1]!, root[2]! + 3);
    }
    const strands = points.length / 6;
    const hair = writeHair({ strandCount: strands, firstPoint: Uint32Array.from({ length: strands + 1 }, (_, s) => s * 2), points: Float32Array.from(points) });
    await openStudio(page, '/?style=empty');
    await restarted(page, () => dropFile(page, objFile(raw, toScene), 'scene-head.obj'));
    await dropFile(page, hair, 'scene-groom.hair');
    await expect(page.locator('#notice')).toHaveText(/Imported scene-groom\.hair: .* placed in the head’s frame/);
    await idle(page);
    const same = page.locator('#groom-panel .lil-controller').filter({ hasText: 'Same frame as the head' }).locator('input');
    await expect(same).toBeChecked();
    const framed = await page.evaluate(() => window.__hair!.interchange.groom());
    await same.uncheck();
    await idle(page);
    const fitted = await page.evaluate(() => window.__hair!.interchange.groom());
    expect(fitted!.offset).not.toEqual(framed!.offset);
    await same.check();
    await idle(page);
    expect((await page.evaluate(() => window.__hair!.interchange.groom()))!.offset).toEqual(framed!.offset);
    await expect(page.locator('#notice')).not.toHaveText(/do not seem to come from one scene/);

    // A groom from elsewhere, fitted by guesses; put in the head's frame by hand, it may land far off, and the studio says so.
    await dropFile(page, readFileSync(resolve(DATA, 'hair/Bangs_100.hair')), 'Bangs_100.hair');
    await idle(page);
    await expect(same).not.toBeChecked();
    await same.check();
    await idle(page);
    await expect(page.locator('#notice')).toHaveText(/do not seem to come from one scene/);
  });
});

test.describe('painting the scalp', () => {
  test.skip(!existsSync(HEAD), 'needs ../shared/data/heads/LeePerrySmith.glb');
  test.use({ viewport: { width: 800, height: 600 } });

  test('the Head panel\'s brush shows the scalp, erases it under a drag, and ends with another tool', async ({ page }) => {
    test.setTimeout(240_000);
    await openStudio(page, '/?style=empty');
    await restarted(page, () => dropFile(page, readFileSync(HEAD), 'LeePerrySmith.glb'));
    const panel = page.locator('#head-panel');
    const scalpCount = async (): Promise<number> => Number((await panel.getByRole('textbox', { name: 'Scalp', exact: true }).inputValue()).replace(/[^\d]/g, ''));
    const paintBox = panel.getByRole('checkbox', { name: 'Paint the scalp' });
    const before = await scalpCount();
    expect(before).toBe((await studioState(page)).head.scalpTriangles);
    // The top of the head, front view: skin-coloured while no tool shows the scalp.
    const crown = (png: Awaited<ReturnType<typeof canvasPixels>>) => meanColour(png, 0.42, 0.1, 0.58, 0.2);
    const skin = crown(await canvasPixels(page));

    await paintBox.click();
    await idle(page);
    expect((await page.evaluate(() => window.__hair!.editor.state())).tool).toBe('paint-scalp');
    const shown = crown(await canvasPixels(page));
    // The scalp tint is a warm brown: redder against blue than the skin.
    expect(shown[0] - shown[2], 'the scalp is tinted as soon as the brush is on').toBeGreaterThan(skin[0] - skin[2] + 20);

    await panel.getByRole('checkbox', { name: 'Erase' }).click();
    const box = (await page.locator('#viewport canvas').boundingBox())!;
    await drag(page, { x: box.x + box.width * 0.44, y: box.y + box.height * 0.16 }, { x: box.x + box.width * 0.56, y: box.y + box.height * 0.16 });
    const erased = await scalpCount();
    expect(erased).toBeLessThan(before);
    // Nothing is kept until Apply: the head's own scalp and the style are as they were, and there is no undo step.
    expect((await studioState(page)).head.scalpTriangles).toBe(before);
    expect((await page.evaluate(() => window.__hair!.editor.state())).canUndo).toBe(false);

    // A tool's key ends the painting, straight after a click in the panel; the box follows.
    await press(page, 'v');
    expect((await page.evaluate(() => window.__hair!.editor.state())).tool).toBe('style');
    await expect(paintBox).not.toBeChecked();
  });
});

test('a mesh that is not one says what is wrong and keeps the head', async ({ page }) => {
  await openStudio(page, '/?style=empty');
  const before = await studioState(page);
  await dropFile(page, new TextEncoder().encode('v 0 0 0\nv 1 0 0\nf 1 2 9\n'), 'broken.obj');
  const dialog = page.getByTestId('problem');
  await expect(dialog).toBeVisible();
  await expect(dialog.getByTestId('problem-text')).toHaveText(/Your style is unchanged\.$/);
  await dialog.getByRole('button', { name: 'OK' }).click();
  expect((await studioState(page)).head.key).toBe(before.head.key);
});
