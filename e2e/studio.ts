import { readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { PNG } from 'pngjs';
import type { HairStyle } from '../src/model/HairStyle';

/** Opens the studio and waits until it has drawn and gone quiet; collects console errors. */
export async function openStudio(page: Page, path = '/'): Promise<{ errors: string[] }> {
  const errors: string[] = [];
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(message.text());
  });
  page.on('pageerror', (error) => errors.push(error.message));
  await page.goto(path);
  await page.waitForFunction(() => window.__hair !== undefined);
  await page.evaluate(() => window.__hair!.ready);
  await idle(page);
  return { errors };
}

/**
 * The file `click` makes the studio download: named `name`, kept in the
 * test's output folder, and read back.
 */
export async function downloaded(page: Page, click: () => Promise<unknown>, name: string): Promise<Uint8Array> {
  const downloading = page.waitForEvent('download');
  await click();
  const download = await downloading;
  expect(download.suggestedFilename()).toBe(name);
  const path = test.info().outputPath(name);
  await download.saveAs(path);
  return new Uint8Array(readFileSync(path));
}

/** Exports the style shown from the Export dialog by the button named `format`, in `unit` where given; resolves the file's bytes. */
export async function exported(page: Page, format: string, name: string, unit?: 'cm' | 'm'): Promise<Uint8Array> {
  await page.locator('button[data-command="export"]').click();
  const dialog = page.getByTestId('export');
  if (unit) await dialog.getByLabel('Unit').selectOption(unit);
  return downloaded(page, () => dialog.getByRole('button', { name: format }).click(), name);
}

/** Waits for every pending frame, worker job and upload. */
export async function idle(page: Page): Promise<void> {
  await page.evaluate(() => window.__hair!.whenIdle());
}

export async function studioState(page: Page) {
  const state = await page.evaluate(() => window.__hair!.state());
  expect(state, 'the studio has started').not.toBeNull();
  return state!;
}

/** Hides the panels floating over the canvas, so that pictures show the 3D view alone. */
export const VIEW_ONLY_CSS = new URL('./view-only.css', import.meta.url).pathname;
const VIEW_ONLY = readFileSync(VIEW_ONLY_CSS, 'utf8');

/** The 3D view as the user sees it, decoded. */
export async function canvasPixels(page: Page): Promise<PNG> {
  const shot = await page.locator('#viewport canvas').screenshot({ style: VIEW_ONLY });
  return PNG.sync.read(shot);
}

/** Mean colour (0–255) of a rectangle given in fractions of the image. */
export function meanColour(png: PNG, x0: number, y0: number, x1: number, y1: number): [number, number, number] {
  const sum = [0, 0, 0];
  let n = 0;
  for (let y = Math.floor(y0 * png.height); y < Math.ceil(y1 * png.height); y++) {
    for (let x = Math.floor(x0 * png.width); x < Math.ceil(x1 * png.width); x++) {
      const o = (y * png.width + x) * 4;
      sum[0] += png.data[o]!;
      sum[1] += png.data[o + 1]!;
      sum[2] += png.data[o + 2]!;
      n++;
    }
  }
  return [sum[0]! / n, sum[1]! / n, sum[2]! / n];
}

/** Fraction of pixels that differ by more than `tolerance` in any channel. */
export function differingFraction(a: PNG, b: PNG, tolerance = 8): number {
  expect(a.width).toBe(b.width);
  expect(a.height).toBe(b.height);
  let differ = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    if (
      Math.abs(a.data[i]! - b.data[i]!) > tolerance ||
      Math.abs(a.data[i + 1]! - b.data[i + 1]!) > tolerance ||
      Math.abs(a.data[i + 2]! - b.data[i + 2]!) > tolerance
    ) {
      differ++;
    }
  }
  return differ / (a.width * a.height);
}

/**
 * Opens a built-in style at a fraction of its density, starting from a bald
 * head so that software rendering never has to draw the full head of hair;
 * `edit` changes the style first (in Node, on its JSON).
 */
export async function openPreset(page: Page, id: string, densityScale: number, edit?: (style: HairStyle) => HairStyle): Promise<{ errors: string[] }> {
  const opened = await openStudio(page, '/?style=empty');
  const fetched = await page.evaluate(async (presetId) => (await fetch(`styles/${presetId}.json`)).json() as Promise<HairStyle>, id);
  const style = { ...fetched, hair: { ...fetched.hair, densityScale } };
  const problem = await page.evaluate((doc) => window.__hair!.openStyle(doc), edit ? edit(style) : style);
  expect(problem).toBeNull();
  await idle(page);
  return opened;
}

/** Fraction of pixels differing by more than `tolerance` inside a square of half-size r around (cx, cy), canvas pixels. */
export function differingAround(a: PNG, b: PNG, cx: number, cy: number, r: number, tolerance = 8): number {
  let differ = 0;
  let n = 0;
  for (let y = Math.max(0, Math.round(cy - r)); y < Math.min(a.height, Math.round(cy + r)); y++) {
    for (let x = Math.max(0, Math.round(cx - r)); x < Math.min(a.width, Math.round(cx + r)); x++) {
      const o = (y * a.width + x) * 4;
      n++;
      if ([0, 1, 2].some((k) => Math.abs(a.data[o + k]! - b.data[o + k]!) > tolerance)) differ++;
    }
  }
  return n > 0 ? differ / n : 0;
}

/** Drops a file with these bytes on the studio, as a person dragging it from their desktop would. */
export async function dropFile(page: Page, bytes: Uint8Array, name: string): Promise<void> {
  const transfer = await page.evaluateHandle(
    ([base64, fileName]) => {
      const binary = atob(base64);
      const data = new Uint8Array(binary.length);
      for (let i = 0; i < binary.length; i++) data[i] = binary.charCodeAt(i);
      const transfer = new DataTransfer();
      transfer.items.add(new File([data], fileName));
      return transfer;
    },
    [Buffer.from(bytes).toString('base64'), name] as const,
  );
  await page.dispatchEvent('#viewport', 'dragover', { dataTransfer: transfer });
  await page.dispatchEvent('#viewport', 'drop', { dataTransfer: transfer });
}

/** The problem dialog's text, after which it is closed with OK. */
export async function problemText(page: Page): Promise<string> {
  const dialog = page.getByTestId('problem');
  await expect(dialog).toBeVisible();
  const text = (await dialog.getByTestId('problem-text').textContent()) ?? '';
  await dialog.getByRole('button', { name: 'OK' }).click();
  await expect(dialog).toBeHidden();
  return text;
}

/**
 * Runs `action`, which moves the studio to another head or scalp, and waits
 * for the new studio to start on the same page (no page load: a mark left
 * on the window is still there) and go quiet.
 */
export async function restarted(page: Page, action: () => Promise<unknown>): Promise<void> {
  const before = await page.evaluate(() => {
    (window as unknown as { samePage: boolean }).samePage = true;
    return window.__hair!.starts;
  });
  await action();
  await page.waitForFunction((n) => window.__hair!.starts > n, before);
  await page.evaluate(() => window.__hair!.ready);
  expect(await page.evaluate(() => (window as unknown as { samePage?: boolean }).samePage)).toBe(true);
  await idle(page);
}

/** The mesh as an OBJ file whose vertices are `place(x, y, z)` of the mesh's: the same head as another tool would write it. */
export function objFile(raw: { positions: Float32Array; indices: Uint32Array }, place: (x: number, y: number, z: number) => readonly number[]): Uint8Array {
  const lines: string[] = [];
  for (let i = 0; i < raw.positions.length; i += 3) lines.push(`v ${place(raw.positions[i]!, raw.positions[i + 1]!, raw.positions[i + 2]!).join(' ')}`);
  for (let i = 0; i < raw.indices.length; i += 3) lines.push(`f ${raw.indices[i]! + 1} ${raw.indices[i + 1]! + 1} ${raw.indices[i + 2]! + 1}`);
  return new TextEncoder().encode(lines.join('\n'));
}
