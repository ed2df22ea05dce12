import { writeFileSync } from 'node:fs';
import { expect, type Locator, type Page } from '@playwright/test';
import { PNG } from 'pngjs';
import type { V3 } from './editing';
import { idle, studioState } from './studio';
import { settled } from './wispPanel';

/**
 * A stylist's session, by real pointer and keyboard events only, counting
 * its gestures: a key press, a click, a drag, a brush stroke, a slider drag
 * or a menu choice is one. The test handle only waits and reads (where a
 * head point is on screen, what the document is).
 */
export class Gestures {
  count = 0;
  readonly log: string[] = [];

  constructor(readonly page: Page) {}

  private note(what: string): void {
    this.count++;
    this.log.push(what);
  }

  /** A key press (a shortcut), then the studio settles. */
  async key(key: string): Promise<void> {
    this.note(`key ${key}`);
    await this.page.keyboard.press(key);
    await idle(this.page);
  }

  /** The view keys: 1 front, 3 side, 9 back, 7 top. */
  async view(name: 'front' | 'side' | 'back' | 'top'): Promise<void> {
    await this.key({ front: '1', side: '3', back: '9', top: '7' }[name]);
  }

  async click(at: { x: number; y: number }, clickCount = 1): Promise<void> {
    this.note('click');
    await this.page.mouse.click(at.x, at.y, { clickCount });
    await idle(this.page);
  }

  /**
   * One stroke of the mouse through page points (a brush stroke or a slider
   * drag): a move every `px` pixels or so, as a mouse reports a steady hand
   * (a brush dabs once per move at most).
   */
  async stroke(points: ReadonlyArray<{ x: number; y: number }>, px = 20, label = 'stroke'): Promise<void> {
    this.note(label);
    const mouse = this.page.mouse;
    await mouse.move(points[0]!.x, points[0]!.y);
    await mouse.down();
    for (let i = 1; i < points.length; i++) {
      const a = points[i - 1]!;
      const b = points[i]!;
      const steps = Math.max(1, Math.ceil(Math.hypot(b.x - a.x, b.y - a.y) / px));
      for (let s = 1; s <= steps; s++) await mouse.move(a.x + ((b.x - a.x) * s) / steps, a.y + ((b.y - a.y) * s) / steps);
    }
    await mouse.up();
    await idle(this.page);
  }

  /** A brush stroke through head-space points, each where it appears on screen now. */
  async strokeOver(points: readonly V3[], px = 20): Promise<void> {
    const at: Array<{ x: number; y: number }> = [];
    for (const p of points) at.push(await this.page.evaluate((q) => window.__hair!.editor.toPage(q), p));
    const before = await undoSteps(this.page);
    await this.stroke(at, px, 'brush stroke');
    // A stroke that starts off the head and the hair turns the camera instead: every stroke here is meant to edit.
    expect(await undoSteps(this.page), `the stroke over ${JSON.stringify(points)} edited the style`).toBe(before + 1);
  }

  /** The mouse wheel over a page point (zoom): one notch of `deltaY` (+ away from the head). */
  async wheel(at: { x: number; y: number }, deltaY: number): Promise<void> {
    this.note('wheel');
    await this.page.mouse.move(at.x, at.y);
    await this.page.mouse.wheel(0, deltaY);
    await idle(this.page);
  }

  /** A menu choice made by `pick` (a click that opens the menu, arrows, Enter): one gesture. */
  async menu(label: string, pick: () => Promise<void>): Promise<void> {
    this.note(`menu ${label}`);
    await pick();
    await idle(this.page);
  }

  /** A menu choice on a <select>: a click opens it, the arrow keys walk to the option, Enter picks it (one gesture). */
  async choose(select: string | Locator, label: string): Promise<void> {
    this.note(`menu ${label}`);
    const menu = typeof select === 'string' ? this.page.locator(select) : select;
    const options = await menu.locator('option').allTextContents();
    const current = await menu.evaluate((s: HTMLSelectElement) => s.selectedIndex);
    const wanted = options.indexOf(label);
    expect(wanted, `${select} offers ${label}`).toBeGreaterThanOrEqual(0);
    const box = (await menu.boundingBox())!;
    await this.page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
    for (let i = current; i < wanted; i++) await this.page.keyboard.press('ArrowDown');
    for (let i = current; i > wanted; i--) await this.page.keyboard.press('ArrowUp');
    await this.page.keyboard.press('Enter');
    await idle(this.page);
  }

  /** A slider dragged from where its value is shown now to `to` (a fraction of its width; beyond 0..1 pins it to an end): one gesture. */
  async slide(slider: Locator, to: number): Promise<void> {
    const box = await settled(this.page, slider);
    const fill = await slider.locator('.lil-fill').boundingBox();
    const y = box.y + box.height / 2;
    const from = fill ? Math.min(box.x + box.width - 1, Math.max(box.x + 1, fill.x + fill.width)) : box.x + box.width / 2;
    await this.stroke([{ x: from, y }, { x: box.x + box.width * to, y }], 8, 'slider drag');
  }

  /** A number typed into a field: a triple click selects what is there, the digits and Enter replace it (one gesture each). */
  async typeNumber(field: { x: number; y: number }, value: string): Promise<void> {
    await this.click(field, 3);
    for (const ch of value) await this.key(ch);
    await this.key('Enter');
  }
}

const undoSteps = async (page: Page): Promise<number> => (await page.evaluate(() => window.__hair!.documents.steps())).undo;

/** Share (0..1) of the head's scalp triangles some wisp grows on. */
export async function scalpCoverage(page: Page): Promise<number> {
  const scalp = (await studioState(page)).head.scalpTriangles;
  const covered = await page.evaluate(() => new Set(window.__hair!.style().wisps.flatMap((w) => w.triangles)).size);
  return covered / scalp;
}

export const MASK_SIZE = 256;
/** px the silhouettes are closed by: the gaps between strands at a twenty-fifth of the density are about this wide at 256 px. */
export const MASK_CLOSE = 3;

export interface HairLook {
  front: number[];
  side: number[];
  strands: number;
  rising: number;
}

/** The hair's silhouettes (front and side, fixed cameras) and its rising strands, read from what the renderer holds. */
export async function hairLook(page: Page): Promise<HairLook> {
  await idle(page);
  return page.evaluate(
    ([size, close]) => {
      const r = window.__hair!.render;
      const rise = r.strandRise(0.02);
      return { front: r.hairSilhouette('front', size, close).mask, side: r.hairSilhouette('side', size, close).mask, ...rise };
    },
    [MASK_SIZE, MASK_CLOSE] as const,
  );
}

export function iou(a: readonly number[], b: readonly number[]): number {
  let both = 0;
  let either = 0;
  for (let i = 0; i < a.length; i++) {
    if (a[i] && b[i]) both++;
    if (a[i] || b[i]) either++;
  }
  return either === 0 ? 1 : both / either;
}

/** The two masks as one picture, for a person to look at: both grey, only the session's red, only the preset's blue. */
export function saveMaskPair(path: string, mine: readonly number[], preset: readonly number[]): void {
  const png = new PNG({ width: MASK_SIZE, height: MASK_SIZE });
  for (let i = 0; i < mine.length; i++) {
    const [r, g, b] = mine[i] && preset[i] ? [120, 120, 120] : mine[i] ? [230, 40, 40] : preset[i] ? [40, 80, 230] : [255, 255, 255];
    png.data.set([r, g, b, 255], i * 4);
  }
  writeFileSync(path, PNG.sync.write(png));
}

/** Where a control of the Wisp panel is, by its exact name: its text field (numbers) or its menu. */
export function panelLocator(page: Page, name: string, part: 'input' | 'select' | '.lil-slider' = 'input'): Locator {
  return page
    .locator('#wisp-panel .lil-controller')
    .filter({ has: page.locator('.lil-name', { hasText: new RegExp(`^${name.replace(/[()/%²µ]/g, '\\$&')}$`) }) })
    .first()
    .locator(part)
    .first();
}

export async function panelControl(page: Page, name: string, part: 'input' | 'select' = 'input'): Promise<{ x: number; y: number }> {
  const control = panelLocator(page, name, part);
  const box = await settled(page, control);
  const view = page.viewportSize()!;
  expect(box.y >= 0 && box.y + box.height <= view.height, `the Wisp panel shows ${name} (fold a folder to bring it into view)`).toBe(true);
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

/** The Wisp panel's title, a click on which opens or folds the panel. */
export async function titleOf(page: Page): Promise<{ x: number; y: number }> {
  const b = (await page.locator('#wisp-panel .lil-title').first().boundingBox())!;
  return { x: b.x + b.width / 2, y: b.y + b.height / 2 };
}

/**
 * The look of the selected wisps and the brush set in the Wisp panel, opened
 * for it and folded after (unless `keepOpen`): numbers typed, the brush
 * strength slid to its end, the root-to-tip falloff chosen.
 */
export async function setupPanel(
  g: Gestures,
  page: Page,
  opts: { density?: string; points?: string; fuzz?: string; radius?: string; strength?: 'max'; falloff?: string; keepOpen?: boolean },
): Promise<void> {
  await g.click(await titleOf(page));
  if (opts.density) await g.typeNumber(await panelControl(page, 'Density (/cm²)'), opts.density);
  if (opts.points) await g.typeNumber(await panelControl(page, 'Points per strand'), opts.points);
  if (opts.fuzz) await g.typeNumber(await panelControl(page, 'Fuzz: offset (mm)'), opts.fuzz);
  if (opts.radius) await g.typeNumber(await panelControl(page, 'Radius (px)'), opts.radius);
  if (opts.strength) await g.slide(panelLocator(page, 'Strength (%)', '.lil-slider'), 1.2);
  if (opts.falloff) await g.choose(panelLocator(page, 'Root to tip', 'select'), opts.falloff);
  if (!opts.keepOpen) await g.click(await titleOf(page));
}
