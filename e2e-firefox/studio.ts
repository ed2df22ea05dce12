import { readFileSync } from 'node:fs';
import type { Browser, BrowserContext, KeyInput, Page } from 'puppeteer-core';
import type { PNG } from 'pngjs';
import { decode } from './picture';

/**
 * The studio in a page driven by Puppeteer (Firefox over WebDriver BiDi, or
 * Chromium): the same `window.__hair` handle the Playwright suite uses.
 * Every wait is on the studio's own signals (ready, whenIdle), never on time.
 */

export type V3 = [number, number, number];

export interface StudioPage {
  readonly page: Page;
  readonly context: BrowserContext;
  readonly browserName: string;
  /** Console errors and uncaught exceptions, as they came. */
  readonly errors: string[];
  /** Console warnings, for the report (they fail nothing). */
  readonly warnings: string[];
}

/** The same panel-hiding rules the Playwright suite's pictures use (e2e/view-only.css). */
const VIEW_ONLY = readFileSync(new URL('../e2e/view-only.css', import.meta.url), 'utf8');

/** A page in a browser context of its own: fresh storage, so no kept work from another test comes back. */
export async function newStudioPage(browser: Browser, browserName: string, viewport: { width: number; height: number }): Promise<StudioPage> {
  const context = await browser.createBrowserContext();
  const page = await context.newPage();
  await page.setViewport({ ...viewport, deviceScaleFactor: 1 });
  const errors: string[] = [];
  const warnings: string[] = [];
  page.on('console', (message) => {
    const where = message.location();
    const text = `${message.text()}${where.url ? ` (${where.url}:${where.lineNumber ?? '?'})` : ''}`;
    if (message.type() === 'error') errors.push(text);
    else if (message.type() === 'warn') warnings.push(text);
  });
  page.on('pageerror', (error) => errors.push(error instanceof Error ? `${error.message}\n${error.stack ?? ''}` : String(error)));
  return { page, context, browserName, errors, warnings };
}

/** Opens the studio at `url` and waits until the handle is there, boot has finished and everything has drawn. */
export async function openStudio(s: StudioPage, url: string): Promise<void> {
  await s.page.goto(url, { waitUntil: 'load', timeout: 60_000 });
  // The handle may be attached a moment after load: wait for it rather than assume it.
  await s.page.waitForFunction(() => window.__hair !== undefined, { timeout: 60_000, polling: 50 });
  await s.page.evaluate(() => window.__hair!.ready);
  await idle(s);
}

/** Waits for every pending frame, worker job and upload. */
export async function idle(s: StudioPage): Promise<void> {
  await s.page.evaluate(() => window.__hair!.whenIdle());
}

/** A built-in style at a fraction of its density (renamed where `name` is given), opened over what is shown; best from a bald head, so that nothing is drawn at full density first. */
export async function openPreset(s: StudioPage, id: string, densityScale: number, name?: string): Promise<void> {
  const problem = await s.page.evaluate(
    async (presetId, scale, newName) => {
      const doc = await (await fetch(`styles/${presetId}.json`)).json();
      doc.hair.densityScale = scale;
      if (newName !== null) doc.name = newName;
      return window.__hair!.openStyle(doc);
    },
    id,
    densityScale,
    name ?? null,
  );
  if (problem !== null) throw new Error(`the style ${id} did not open: ${problem}`);
  await idle(s);
}

const styled = new WeakSet<Page>();

/** The 3D view alone (panels hidden), as the browser shows it, decoded. */
export async function canvasPixels(s: StudioPage): Promise<PNG> {
  if (!styled.has(s.page)) {
    await s.page.addStyleTag({ content: VIEW_ONLY });
    styled.add(s.page);
    await idle(s);
  }
  const canvas = await s.page.$('#viewport canvas');
  if (!canvas) throw new Error('there is no canvas in #viewport');
  // captureBeyondViewport: false, so that Chromium does not resize the page (and the studio redraw) to take it.
  const bytes = await canvas.screenshot({ captureBeyondViewport: false });
  return decode(bytes);
}

/** Where the canvas is on the page. */
export async function canvasBox(s: StudioPage): Promise<{ x: number; y: number; width: number; height: number }> {
  const canvas = await s.page.$('#viewport canvas');
  const box = canvas ? await canvas.boundingBox() : null;
  if (!box) throw new Error('the canvas has no box on the page');
  return box;
}

export const docText = (s: StudioPage): Promise<string> => s.page.evaluate(() => JSON.stringify(window.__hair!.style()));

/** Presses a key (with modifiers held, e.g. ['Control']) and waits for the studio to settle. */
export async function press(s: StudioPage, key: KeyInput, modifiers: Array<'Control' | 'Shift'> = []): Promise<void> {
  for (const m of modifiers) await s.page.keyboard.down(m);
  await s.page.keyboard.press(key);
  for (const m of [...modifiers].reverse()) await s.page.keyboard.up(m);
  await idle(s);
}

/** A real mouse click in page pixels. */
export async function click(s: StudioPage, at: { x: number; y: number }): Promise<void> {
  await s.page.mouse.click(at.x, at.y);
  await idle(s);
}

/** A real mouse drag in page pixels, in `steps` moves. */
export async function drag(s: StudioPage, from: { x: number; y: number }, to: { x: number; y: number }, steps = 8): Promise<void> {
  await s.page.mouse.move(from.x, from.y);
  await s.page.mouse.down();
  for (let i = 1; i <= steps; i++) await s.page.mouse.move(from.x + ((to.x - from.x) * i) / steps, from.y + ((to.y - from.y) * i) / steps);
  await s.page.mouse.up();
  await idle(s);
}
