import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { expect, test, type Page } from '@playwright/test';
import { PNG } from 'pngjs';
import { readHair } from '../src/io/groom/readHair';
import { canvasPixels, downloaded, dropFile, exported, idle, openPreset, openStudio, studioState, problemText } from './studio';

const DATA = resolve(process.cwd(), '../shared/data');
const HAVE_DATA = existsSync(DATA);
if (!HAVE_DATA) console.log(`interchange tests with real files skip: ${DATA} is absent`);


async function groom(page: Page) {
  return page.evaluate(() => window.__hair!.interchange.groom());
}

test.describe('strand files dropped on the studio', () => {
  test.skip(!HAVE_DATA, 'needs ../shared/data');

  for (const [file, format, strands, points, unit] of [
    ['hair/Bangs_100.hair', 'hair', 100, 1165, 'mm'],
    ['hair/Bangs_100.data', 'data', 100, 1165, 'mm'],
    ['hair/Bangs_100.bin', 'bin', 100, 1165, 'mm'],
    // A .ply holds a groom or a head: its header (strands and edges, no faces) sends it to the groom reader.
    ['hair/Bangs_100_ascii.ply', 'ply', 100, 1165, 'mm'],
    ['hair/Bangs_100_binary.ply', 'ply', 100, 1165, 'mm'],
    ['hair/Bangs_100.abc', 'abc', 100, 1165, 'mm'],
    ['hair/Ratboy_mohawk.tfx', 'tfx', 2228, 2228 * 32, 'm'],
  ] as const) {
    test(`${file} is imported as a groom and drawn on the head`, async ({ page }) => {
      await openStudio(page, '/?style=empty');
      await dropFile(page, readFileSync(resolve(DATA, file)), file.split('/')[1]!);
      await expect.poll(() => groom(page)).not.toBeNull();
      await idle(page);
      const g = (await groom(page))!;
      expect(g).toMatchObject({ format, strands, points, unit, drawnStrands: strands, styledShown: true });
      expect((await studioState(page)).hair.strands).toBe(strands);
      // The status line counts the groom's strands as drawn hair (it said 0 with a groom on screen).
      await expect(page.locator('#status')).toContainText(`${strands.toLocaleString('en')} strands`);
      await expect(page.locator('#groom-panel')).toBeVisible();
      expect(await page.evaluate(() => window.__hair!.render.hairRect())).not.toBeNull();
      expect(await page.evaluate(() => window.__hair!.glError())).toBe(0);
    });
  }

  test('the groom is placed on the head, can be moved, and shown instead of the styled hair', async ({ page }) => {
    await openPreset(page, 'short-crop', 0.05);
    const styled = (await studioState(page)).hair.strands;
    await dropFile(page, readFileSync(resolve(DATA, 'hair/Bangs_100.hair')), 'Bangs_100.hair');
    await expect.poll(() => groom(page)).not.toBeNull();
    await idle(page);
    const g = (await groom(page))!;
    expect(g.scale).toBe(0.001);
    expect((await studioState(page)).hair.strands).toBe(styled + 100);
    // Moved 2 cm up and 1 cm aside: the strands as drawn move with it, exactly.
    await page.evaluate(([s, o]) => window.__hair!.interchange.placeGroom(s, o), [g.scale, [g.offset[0] + 0.01, g.offset[1] + 0.02, g.offset[2]]] as const);
    await idle(page);
    const moved = (await groom(page))!;
    expect(moved.offset[1]).toBeCloseTo(g.offset[1] + 0.02, 6);
    for (const [k, delta] of [[0, 0.01], [1, 0.02], [2, 0]] as const) {
      expect(moved.drawnBounds!.min[k] - g.drawnBounds!.min[k]).toBeCloseTo(delta, 5);
      expect(moved.drawnBounds!.max[k] - g.drawnBounds!.max[k]).toBeCloseTo(delta, 5);
    }
    await page.evaluate(() => window.__hair!.interchange.showStyled(false));
    await idle(page);
    expect((await studioState(page)).hair.strands).toBe(100);
    // The style itself is untouched by all of this.
    expect((await studioState(page)).style.name).toBe('Short crop');
  });
});

test('a broken strand file says what is wrong and leaves the studio as it was', async ({ page }) => {
  await openPreset(page, 'short-crop', 0.05);
  const strands = (await studioState(page)).hair.strands;
  // A .hair header promising 100 strands with no arrays after it.
  const bytes = new Uint8Array(128);
  bytes.set([0x48, 0x41, 0x49, 0x52]);
  new DataView(bytes.buffer).setUint32(4, 100, true);
  new DataView(bytes.buffer).setUint32(8, 1165, true);
  new DataView(bytes.buffer).setUint32(12, 3, true);
  await dropFile(page, bytes, 'cut.hair');
  await expect(page.getByTestId('problem')).toBeVisible();
  // The import's progress message ends with it, rather than saying "reading 0 %" beside the reason.
  await expect(page.locator('#notice')).toBeHidden();
  expect(await problemText(page)).toMatch(/bytes.*Your style is unchanged\.$/s);
  await idle(page);
  expect(await groom(page)).toBeNull();
  expect((await studioState(page)).hair.strands).toBe(strands);
});

test('Export writes the generated strands as a .hair file a reader accepts', async ({ page }) => {
  await openPreset(page, 'short-crop', 0.05);
  const state = await studioState(page);
  const read = readHair(await exported(page, 'Strands (.hair)', 'short-crop.hair'));
  expect(read.strandCount).toBe(state.hair.strands);
  expect(read.points.length / 3).toBe(state.hair.points);
  expect(read.thickness?.length).toBe(state.hair.points);
  expect(read.colours?.length).toBe(state.hair.points * 3);
  // Metres on the mannequin: every point within half a metre of the head's centre.
  let farthest = 0;
  for (let i = 0; i < read.points.length; i++) farthest = Math.max(farthest, Math.abs(read.points[i]!));
  expect(farthest).toBeLessThan(0.5);
});

test('Export → Picture downloads a PNG of the requested size', async ({ page }) => {
  await openPreset(page, 'short-crop', 0.05);
  await page.locator('button[data-command="export"]').click();
  await page.getByTestId('export').getByRole('button', { name: 'Picture (.png)…' }).click();
  const dialog = page.getByTestId('export-png');
  await dialog.getByLabel('Keep the view’s shape').uncheck();
  await dialog.getByRole('textbox', { name: 'Width' }).or(dialog.getByLabel('Width')).first().fill('400');
  await dialog.getByRole('textbox', { name: 'Height' }).or(dialog.getByLabel('Height')).first().fill('300');
  const png = PNG.sync.read(Buffer.from(await downloaded(page, () => dialog.getByRole('button', { name: 'Export' }).click(), 'short-crop.png')));
  expect([png.width, png.height]).toEqual([400, 300]);
  await idle(page);
  expect(await page.evaluate(() => window.__hair!.glError())).toBe(0);
});

test.describe('a groom of fewer strands than a head', () => {
  test.skip(!HAVE_DATA, 'needs ../shared/data');

  test('is drawn wide enough to cover like a full head, and the Groom panel sets its drawn width', async ({ page }) => {
    await openStudio(page, '/?style=empty');
    await dropFile(page, readFileSync(resolve(DATA, 'hair/Ratboy_mohawk.tfx')), 'Ratboy_mohawk.tfx');
    await expect.poll(() => groom(page)).not.toBeNull();
    await idle(page);
    const g = (await groom(page))!;
    // 2,228 strands on a mohawk's strip: a few per cm², drawn many times as wide.
    expect(g.density).toBeGreaterThan(1);
    expect(g.density).toBeLessThan(150);
    expect(g.widthScale).toBeCloseTo(Math.min(20, 150 / g.density), 6);
    await expect(page.locator('#notice')).toContainText('times as wide to cover like a full head');
    const wide = await canvasPixels(page);
    // Drawn at a real hair's width again, typed into the panel: the hair covers less of the view.
    const width = page.locator('#groom-panel .lil-controller').filter({ hasText: 'Drawn width (µm)' }).locator('input').first();
    await width.fill('80');
    await width.press('Enter');
    await idle(page);
    expect((await groom(page))!.widthScale).toBeCloseTo(1, 6);
    const thin = await canvasPixels(page);
    const hairy = (png: typeof wide) => {
      let n = 0;
      for (let i = 0; i < png.data.length; i += 4) if (Math.abs(png.data[i]! - png.data[0]!) + Math.abs(png.data[i + 1]! - png.data[1]!) + Math.abs(png.data[i + 2]! - png.data[2]!) > 30) n++;
      return n;
    };
    expect(hairy(wide), 'pixels off the background, wide against thin').toBeGreaterThan(hairy(thin));
  });

  test('Grow follow hairs covers the scalp under it with wisps shaped from its strands, one undo step', async ({ page }) => {
    await openStudio(page, '/?style=empty');
    await dropFile(page, readFileSync(resolve(DATA, 'hair/Ratboy_mohawk.tfx')), 'Ratboy_mohawk.tfx');
    await expect.poll(() => groom(page)).not.toBeNull();
    await idle(page);
    await page.locator('#groom-panel .lil-controller').filter({ hasText: 'Grow follow hairs' }).locator('button').click();
    await idle(page);
    const grown = await studioState(page);
    expect(grown.style.wisps).toBeGreaterThan(5);
    await expect(page.locator('#notice')).toContainText(/Grew \d+ wisps on the bare scalp under the groom, shaped from its 2,228 strands/);
    // The grown wisps are drawn beside the groom: more strands than the groom's own.
    expect(grown.hair.strands).toBeGreaterThan(2228);
    await page.keyboard.press('Control+z');
    await idle(page);
    expect((await studioState(page)).style.wisps).toBe(0);
  });
});
