import type { Page } from '@playwright/test';
import { idle } from './studio';

export type V3 = [number, number, number];

export const editorState = (page: Page) => page.evaluate(() => window.__hair!.editor.state());
export const doc = (page: Page) => page.evaluate(() => window.__hair!.style());
export const docText = (page: Page) => page.evaluate(() => JSON.stringify(window.__hair!.style()));
export const toPage = (page: Page, p: V3) => page.evaluate((q) => window.__hair!.editor.toPage(q), p);

/** Presses a key on the view (shortcuts listen on the window) and waits for the studio to settle. */
export async function press(page: Page, key: string): Promise<void> {
  await page.keyboard.press(key);
  await idle(page);
}

/** A real mouse drag in page pixels, in `steps` moves. */
export async function drag(page: Page, from: { x: number; y: number }, to: { x: number; y: number }, steps = 8): Promise<void> {
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  for (let i = 1; i <= steps; i++) await page.mouse.move(from.x + ((to.x - from.x) * i) / steps, from.y + ((to.y - from.y) * i) / steps);
  await page.mouse.up();
  await idle(page);
}

export async function click(page: Page, at: { x: number; y: number }, modifiers: Array<'Shift' | 'Alt'> = []): Promise<void> {
  for (const m of modifiers) await page.keyboard.down(m);
  await page.mouse.click(at.x, at.y);
  for (const m of modifiers) await page.keyboard.up(m);
  await idle(page);
}

/** Selects scalp triangles with the Scalp tool by clicking at `at`, grows a wisp there, and takes the Style tool to shape it; returns its id. */
export async function growWispAt(page: Page, at: { x: number; y: number }): Promise<string> {
  await press(page, 's');
  await click(page, at);
  await press(page, 'g');
  await press(page, 'v');
  const state = await editorState(page);
  return state.wisps[0]!;
}

/** Top view, a wisp grown at the crown, its control point `point` selected: returns the wisp id. */
export async function wispWithSelectedPoint(page: Page, point: number, view: 'top' | 'side' | 'front' = 'side'): Promise<string> {
  await page.evaluate((v) => window.__hair!.setView(v), view);
  await idle(page);
  const box = (await page.locator('#viewport canvas').boundingBox())!;
  const id = await growWispAt(page, { x: box.x + box.width * 0.5, y: box.y + box.height * 0.3 });
  const style = await doc(page);
  const wisp = style.wisps.find((w) => w.id === id)!;
  await click(page, await toPage(page, wisp.keyStrand[point] as V3));
  return id;
}

export const sub = (a: readonly number[], b: readonly number[]): V3 => [a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!];
export const dot3 = (a: readonly number[], b: readonly number[]): number => a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]!;
export const length3 = (a: readonly number[]): number => Math.hypot(a[0]!, a[1]!, a[2]!);
/**
 * m: how far an edited control point may stray from where the tool's math
 * puts it: points are stored on a 10 µm grid, so each is within √3 × 5 µm,
 * and a displacement between two of them within twice that.
 */
export const GRID_STRAY = 1.8e-5;

/** How far (m) a displacement strays sideways from the direction `axis`. */
export function strayFrom(d: readonly number[], axis: readonly number[]): number {
  return offAxis(d, axis) * length3(d);
}

/** How far (as a fraction of its length) a displacement strays from the direction `axis`. */
export function offAxis(d: readonly number[], axis: readonly number[]): number {
  const along = dot3(d, axis);
  const rest = [d[0]! - along * axis[0]!, d[1]! - along * axis[1]!, d[2]! - along * axis[2]!];
  return length3(rest) / length3(d);
}

/** Drags from a control point's screen position along the screen direction of gizmo arrow `axis` by `pixels`. */
export async function dragAlongArrow(page: Page, from: { x: number; y: number }, axis: number, pixels: number): Promise<void> {
  const g = (await page.evaluate(() => window.__hair!.editor.gizmo()))!;
  const origin = await toPage(page, g.at as V3);
  const tip = g.tips[axis]!;
  const dx = tip.x - origin.x;
  const dy = tip.y - origin.y;
  const l = Math.hypot(dx, dy);
  await drag(page, from, { x: from.x + (dx / l) * pixels, y: from.y + (dy / l) * pixels });
}

/** A point of gizmo arrow `axis` on the page, `t` of the way from the control point to the tip. */
export async function arrowPoint(page: Page, axis: number, t = 0.7): Promise<{ x: number; y: number }> {
  const g = (await page.evaluate(() => window.__hair!.editor.gizmo()))!;
  const origin = await toPage(page, g.at as V3);
  const tip = g.tips[axis]!;
  return { x: origin.x + (tip.x - origin.x) * t, y: origin.y + (tip.y - origin.y) * t };
}
