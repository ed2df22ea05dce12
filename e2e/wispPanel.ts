import type { Locator, Page } from '@playwright/test';
import { idle } from './studio';

/** The Wisp panel driven as a person drives it: its title clicked open, its Modifiers folder's Add menu walked with the keys. */

/** Waits until an element stops moving (lil-gui folders slide open). */
export async function settled(page: Page, target: Locator): Promise<{ x: number; y: number; width: number; height: number }> {
  await target.waitFor();
  let box = (await target.boundingBox())!;
  for (let still = false; !still; ) {
    await page.evaluate(() => new Promise(requestAnimationFrame));
    const now = (await target.boundingBox())!;
    still = now.x === box.x && now.y === box.y && now.width === box.width && now.height === box.height;
    box = now;
  }
  return box;
}

/** The Wisp panel, opened by a click on its title (it starts closed in narrow windows). */
export async function openWispPanel(page: Page): Promise<Locator> {
  const panel = page.locator('#wisp-panel');
  if (await panel.evaluate((e) => e.classList.contains('lil-closed'))) await panel.locator('.lil-title').first().click();
  return panel;
}

/** Adds a modifier with the Add menu: a click opens it, the arrow keys walk to the type, Enter picks it. */
export async function addModifier(page: Page, panel: Locator, type: string): Promise<void> {
  const menu = panel.locator('.modifier-stack .lil-controller', { hasText: 'Add' }).locator('select');
  await settled(page, menu);
  const options = await menu.locator('option').allTextContents();
  await menu.click();
  for (let i = 0; i < options.indexOf(type); i++) await page.keyboard.press('ArrowDown');
  await page.keyboard.press('Enter');
  await idle(page);
}
