import { readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { idle, openPreset, openStudio, studioState, problemText } from './studio';

/**
 * Styles as documents, through the real UI: share links, files (picker,
 * drop, paste), the kept session across a reload, hostile links, and the
 * page's Content-Security-Policy.
 */

const styleJson = (page: Page): Promise<string> => page.evaluate(() => JSON.stringify(window.__hair!.style()));

/** A small edit through the real undo history: the work becomes unsaved. */
async function edit(page: Page, colour = '#a05a2c'): Promise<void> {
  await page.evaluate((c) => window.__hair!.setHair({ colour: c }), colour);
  await idle(page);
}

test('a share link opens the same style in a fresh browser', async ({ page, browser }) => {
  await openPreset(page, 'curly-short', 0.05);
  await edit(page);
  const expected = await styleJson(page);
  await page.getByRole('button', { name: 'Link' }).click();
  const dialog = page.getByTestId('share-link');
  await expect(dialog).toBeVisible();
  const url = await dialog.getByRole('textbox').inputValue();
  expect(url).toContain('#s=2.');
  expect(url).toBe(await page.evaluate(() => window.__hair!.documents.link()));

  const other = await browser.newContext({ viewport: { width: 400, height: 400 } });
  const fresh = await other.newPage();
  await openStudio(fresh, url.slice(url.indexOf('/', 8)));
  await expect.poll(() => styleJson(fresh)).toBe(expected);
  // The fragment is cleared once read, so a reload brings back the kept work rather than the link again.
  expect(await fresh.evaluate(() => location.hash)).toBe('');
  await other.close();
});

test('save, change, then open the saved file: the same document comes back', async ({ page }, testInfo) => {
  await openPreset(page, 'curly-short', 0.05);
  await edit(page);
  const saved = await styleJson(page);
  const downloading = page.waitForEvent('download');
  await page.getByRole('button', { name: 'Save' }).click();
  const download = await downloading;
  expect(download.suggestedFilename()).toBe('curly-short.json');
  const path = testInfo.outputPath('saved.json');
  await download.saveAs(path);
  expect(JSON.parse(readFileSync(path, 'utf8'))).toEqual(JSON.parse(saved));
  expect(await page.evaluate(() => window.__hair!.documents.unsaved())).toBe(false);

  await edit(page, '#202020');
  expect(await page.evaluate(() => window.__hair!.documents.unsaved())).toBe(true);
  await page.getByRole('button', { name: 'Open' }).click();
  // A file picker dismissed without a choice fires "cancel" at its input (bubbling), as Chromium does: the dialog stays.
  await page.getByTestId('open').getByLabel('Style file').dispatchEvent('cancel', { bubbles: true });
  await expect(page.getByTestId('open')).toBeVisible();
  await page.getByTestId('open').getByLabel('Style file').setInputFiles(path);
  // The change since saving would be lost: the studio asks first.
  const confirm = page.getByTestId('confirm');
  await expect(confirm).toBeVisible();
  await confirm.getByRole('button', { name: 'Discard and open' }).click();
  await idle(page);
  expect(await styleJson(page)).toBe(saved);
});

test('a style file dropped on the studio opens', async ({ page }) => {
  await openPreset(page, 'curly-short', 0.05);
  const text = (await styleJson(page)).replace('"name":"Curly short"', '"name":"Dropped"');
  await openStudio(page, '/?style=empty');
  const transfer = await page.evaluateHandle((t) => {
    const data = new DataTransfer();
    data.items.add(new File([t], 'dropped.json', { type: 'application/json' }));
    return data;
  }, text);
  await page.dispatchEvent('#viewport', 'dragover', { dataTransfer: transfer });
  await expect(page.locator('#drop-target')).toBeVisible();
  await page.dispatchEvent('#viewport', 'drop', { dataTransfer: transfer });
  await expect.poll(async () => (await studioState(page)).style.name).toBe('Dropped');
  await idle(page);
  expect(await styleJson(page)).toBe(text);
});

test('pasted style text opens; pasted junk says what is wrong and keeps the style', async ({ page }) => {
  await openPreset(page, 'curly-short', 0.05);
  const text = (await styleJson(page)).replace('"name":"Curly short"', '"name":"Pasted"');
  await openStudio(page, '/?style=empty');
  await page.getByRole('button', { name: 'Open' }).click();
  await page.getByTestId('open').getByLabel('Style text').fill(text);
  await page.getByTestId('open').getByRole('button', { name: 'Open the text' }).click();
  await expect.poll(async () => (await studioState(page)).style.name).toBe('Pasted');
  const before = await styleJson(page);

  await page.getByRole('button', { name: 'Open' }).click();
  await page.getByTestId('open').getByLabel('Style text').fill('{"schemaVersion": 1, "name": 3}');
  await page.getByTestId('open').getByRole('button', { name: 'Open the text' }).click();
  expect(await problemText(page)).toMatch(/pasted text is not a style the studio can open: .*Your current style is unchanged/);
  expect(await styleJson(page)).toBe(before);
  // Each sentence ends with its full stop, the reason's too.
  await page.getByRole('button', { name: 'Open' }).click();
  await page.getByTestId('open').getByLabel('Style text').fill('{"name": "no version"}');
  await page.getByTestId('open').getByRole('button', { name: 'Open the text' }).click();
  expect(await problemText(page)).toMatch(/this does not look like a hair style\. Your current style is unchanged\.$/);

  // Pasted straight onto the studio (Ctrl+V with no key strand shape copied): it opens as well.
  await page.evaluate((t) => {
    const data = new DataTransfer();
    data.setData('text/plain', t);
    document.body.dispatchEvent(new ClipboardEvent('paste', { clipboardData: data, bubbles: true, cancelable: true }));
  }, text.replace('"name":"Pasted"', '"name":"Pasted again"'));
  await expect.poll(async () => (await studioState(page)).style.name).toBe('Pasted again');
});

test('a link opened over unsaved work asks first, and keeping the work keeps it', async ({ page }) => {
  await openPreset(page, 'curly-short', 0.05);
  const link = await page.evaluate(() => window.__hair!.documents.link());
  await edit(page);
  const before = await styleJson(page);
  await page.evaluate((l) => (location.hash = l.split('#')[1]!), link);
  const confirm = page.getByTestId('confirm');
  await expect(confirm).toBeVisible();
  await confirm.getByRole('button', { name: 'Keep my style' }).click();
  expect(await styleJson(page)).toBe(before);
});

test('the work and its undo steps survive a reload', async ({ page }) => {
  await openPreset(page, 'curly-short', 0.05);
  await edit(page, '#111111');
  await edit(page, '#222222');
  await page.evaluate(() => window.__hair!.documents.whenSaved());
  const expected = await styleJson(page);
  const steps = await page.evaluate(() => window.__hair!.documents.steps());
  expect(steps.undo).toBe(2);

  await page.reload();
  await page.waitForFunction(() => window.__hair !== undefined);
  await page.evaluate(() => window.__hair!.ready);
  await idle(page);
  expect(await styleJson(page)).toBe(expected);
  expect(await page.evaluate(() => window.__hair!.documents.steps())).toEqual(steps);
  expect(await page.evaluate(() => window.__hair!.documents.unsaved())).toBe(true);
  await page.keyboard.press('Control+z');
  await idle(page);
  expect(await page.evaluate(() => window.__hair!.style().hair.colour)).toBe('#111111');
});

test('a truncated and a tampered link each say so and keep the current style', async ({ page }) => {
  await openPreset(page, 'curly-short', 0.05);
  await edit(page);
  const before = await styleJson(page);
  const fragment = (await page.evaluate(() => window.__hair!.documents.link())).split('#')[1]!;

  await page.evaluate((f) => (location.hash = f), fragment.slice(0, Math.floor(fragment.length * 0.6)));
  expect(await problemText(page)).toMatch(/^This link does not hold a style that can be opened: .+Your current style is unchanged\.$/);
  expect(await styleJson(page)).toBe(before);

  const payload = fragment.slice('s=2.'.length);
  const middle = Math.floor(payload.length / 2);
  const flipped = payload.slice(0, middle) + (payload[middle] === 'A' ? 'B' : 'A') + payload.slice(middle + 1);
  await page.evaluate((f) => (location.hash = f), `s=2.${flipped}`);
  expect(await problemText(page)).toMatch(/^This link does not hold a style that can be opened: /);
  expect(await styleJson(page)).toBe(before);
  expect(await page.evaluate(() => window.__hair!.documents.unsaved())).toBe(true);
});

test('a style name with markup arriving by link is shown as text and runs nothing', async ({ page }) => {
  const dialogs: string[] = [];
  page.on('dialog', (d) => {
    dialogs.push(d.message());
    void d.dismiss();
  });
  const name = '<img src=x onerror="window.__pwned=1;alert(1)">';
  await openPreset(page, 'curly-short', 0.05);
  const doc = JSON.parse(await styleJson(page));
  doc.name = name;
  expect(await page.evaluate((d) => window.__hair!.openStyle(d), doc)).toBeNull();
  const link = await page.evaluate(() => window.__hair!.documents.link());

  await openStudio(page, '/?style=empty');
  await page.evaluate((l) => (location.hash = l.split('#')[1]!), link);
  await expect.poll(async () => (await studioState(page)).style.name).toBe(name);
  await idle(page);
  await expect(page.getByTestId('status')).toContainText(name);
  expect(await page.evaluate(() => document.title)).toContain(name);
  expect(await page.locator('img[src="x"]').count()).toBe(0);
  expect(await page.evaluate(() => (window as unknown as { __pwned?: number }).__pwned)).toBeUndefined();
  expect(dialogs).toEqual([]);
});

test('the page forbids inline script and eval', async ({ page }) => {
  await openStudio(page, '/?style=empty');
  const policy = await page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute('content');
  expect(policy).toContain("script-src 'self'");
  expect(policy).not.toContain('unsafe-eval');
  expect(policy).not.toMatch(/script-src[^;]*unsafe-inline/);
  const outcome = await page.evaluate(async () => {
    const violations: string[] = [];
    document.addEventListener('securitypolicyviolation', (e) => violations.push(e.violatedDirective));
    const script = document.createElement('script');
    script.textContent = 'window.__inline = 1';
    document.head.append(script);
    // A string handed to setTimeout is compiled like eval: the policy must refuse it.
    (setTimeout as unknown as (code: string, ms: number) => void)('window.__evaluated = 1', 0);
    await new Promise((r) => setTimeout(r, 50));
    const w = window as unknown as { __inline?: number; __evaluated?: number };
    return { inline: w.__inline, evaluated: w.__evaluated !== undefined, violations };
  });
  expect(outcome.inline).toBeUndefined();
  expect(outcome.evaluated).toBe(false);
  expect(outcome.violations.some((v) => v.startsWith('script-src'))).toBe(true);
});

test('the gallery shows every built-in style with its picture and opens one with a click', async ({ page }) => {
  await openStudio(page, '/?style=empty');
  await page.getByRole('button', { name: 'Styles' }).click();
  const gallery = page.getByTestId('gallery');
  const tiles = gallery.locator('[data-preset]');
  await expect(tiles).toHaveCount(6);
  // The pictures load as the gallery opens: wait for them, then every one must have drawn.
  const loaded = () => gallery.locator('img').evaluateAll((imgs) => imgs.map((i) => (i as HTMLImageElement).complete && (i as HTMLImageElement).naturalWidth > 0));
  await expect.poll(loaded).toEqual([true, true, true, true, true, true]);
  await gallery.locator('[data-preset="short-crop"]').click();
  await expect.poll(async () => (await studioState(page)).style.name).toBe('Short crop');
  await idle(page);
  expect(await page.evaluate(() => window.__hair!.documents.unsaved())).toBe(false);
});

test('New asks before discarding unsaved work', async ({ page }) => {
  await openPreset(page, 'curly-short', 0.05);
  await edit(page);
  const before = await styleJson(page);
  await page.locator('[data-command="new"]').click();
  const confirm = page.getByTestId('confirm');
  await confirm.getByRole('button', { name: 'Keep my style' }).click();
  expect(await styleJson(page)).toBe(before);
  await page.locator('[data-command="new"]').click();
  await confirm.getByRole('button', { name: 'Discard and start anew' }).click();
  await idle(page);
  expect((await studioState(page)).style.wisps).toBe(0);
});
