import { expect, test, type Page } from '@playwright/test';
import { writeHair } from '../src/io/groom/writeHair';
import { buildMannequinHead } from '../src/geometry/head/mannequin';
import { dropFile, idle, objFile, openStudio, restarted, studioState } from './studio';

/** A cap of 300 strands, 20 cm long, hanging from around the crown (metres, y up): a groom of the kind other tools write. */
function capGroom(): Uint8Array {
  const strands = 300;
  const points = 12;
  const positions = new Float32Array(strands * points * 3);
  const firstPoint = new Uint32Array(strands + 1);
  for (let s = 0; s < strands; s++) {
    const a = s * 2.39996;
    const r = 0.07 * Math.sqrt((s + 0.5) / strands);
    const [x, z] = [r * Math.cos(a), r * Math.sin(a)];
    for (let k = 0; k < points; k++) {
      const t = k / (points - 1);
      const o = (s * points + k) * 3;
      positions[o] = x * (1 + 0.6 * t);
      positions[o + 1] = 0.1 - (r * r) / 0.2 - 0.2 * t;
      positions[o + 2] = z * (1 + 0.6 * t);
    }
    firstPoint[s + 1] = (s + 1) * points;
  }
  return writeHair({ strandCount: strands, firstPoint, points: positions });
}

async function groom(page: Page) {
  return page.evaluate(() => window.__hair!.interchange.groom());
}

/** A bald head with the cap imported on it; resolves the groom as drawn. */
async function capImported(page: Page) {
  await openStudio(page, '/?style=empty');
  await dropFile(page, capGroom(), 'cap.hair');
  await expect.poll(() => groom(page)).not.toBeNull();
  await idle(page);
  return (await groom(page))!;
}

async function openAgain(page: Page): Promise<void> {
  await page.reload();
  await page.waitForFunction(() => window.__hair !== undefined);
  await page.evaluate(() => window.__hair!.ready);
  await idle(page);
}

test('an imported groom comes back after a reload, placed and shown as it was left, until it is removed', async ({ page }) => {
  const imported = await capImported(page);
  expect(imported).toMatchObject({ file: 'cap.hair', strands: 300, drawnStrands: 300, styledShown: true });
  // Moved by hand, and shown alone: what a reload used to throw away.
  const offset: [number, number, number] = [imported.offset[0] + 0.004, imported.offset[1] + 0.01, imported.offset[2] - 0.003];
  await page.evaluate(([s, o]) => window.__hair!.interchange.placeGroom(s, o), [imported.scale * 1.1, offset] as const);
  await page.evaluate(() => window.__hair!.interchange.showStyled(false));
  await idle(page);
  const left = (await groom(page))!;

  await openAgain(page);
  const back = await groom(page);
  expect(back, 'the groom is there again').not.toBeNull();
  expect(back!).toMatchObject({ file: 'cap.hair', strands: 300, drawnStrands: 300, styledShown: false, unit: left.unit, up: left.up, turn: left.turn });
  expect(back!.scale).toBeCloseTo(left.scale, 12);
  back!.offset.forEach((v, k) => expect(v, `offset ${k}`).toBeCloseTo(left.offset[k]!, 12));
  back!.drawnBounds!.min.forEach((v, k) => expect(v, `drawn min ${k}`).toBeCloseTo(left.drawnBounds!.min[k]!, 6));
  expect((await studioState(page)).hair.strands).toBe(300);
  await expect(page.locator('#notice')).toContainText('Brought back the groom cap.hair');
  await expect(page.locator('#groom-panel')).toBeVisible();

  // Removed, it stays removed.
  await page.locator('#groom-panel .lil-controller').filter({ hasText: 'Remove groom' }).locator('button').click();
  await idle(page);
  expect(await groom(page)).toBeNull();
  await openAgain(page);
  expect(await groom(page)).toBeNull();
  await expect(page.locator('#groom-panel')).toHaveCount(0);
});

test('a kept groom that no longer reads is let go with a message, and the studio starts as usual', async ({ page }) => {
  await openStudio(page, '/?style=empty');
  // What another version, or a damaged disk, might leave: a file record whose bytes are not a groom.
  await page.evaluate(async () => {
    const db = await new Promise<IDBDatabase>((resolve, reject) => {
      const r = indexedDB.open('hair-studio', 1);
      r.onsuccess = () => resolve(r.result);
      r.onerror = () => reject(r.error);
    });
    await new Promise<void>((resolve, reject) => {
      const tx = db.transaction('kept', 'readwrite');
      tx.objectStore('kept').put({ name: 'broken.hair', blob: new Blob([new Uint8Array([72, 65, 73, 82, 1, 2, 3])]) }, 'groom-file');
      tx.oncomplete = () => resolve();
      tx.onerror = () => reject(tx.error);
    });
  });
  await openAgain(page);
  expect(await groom(page)).toBeNull();
  await expect(page.locator('#notice')).toContainText('broken.hair kept from your last visit could not be shown again');
  await expect(page.locator('#notice')).toContainText('Your style is unchanged.');
  // Let go: the next visit does not try again.
  await openAgain(page);
  await expect(page.locator('#notice')).not.toContainText('broken.hair');
});

test('moving to another head brings the groom along, fitted to the new head', async ({ page }) => {
  test.setTimeout(240_000);
  const fitted = await capImported(page);
  // Moved 2 cm up by hand: on this head. On another, the groom is fitted to it afresh.
  await page.evaluate(([sc, o]) => window.__hair!.interchange.placeGroom(sc, o), [fitted.scale, [fitted.offset[0], fitted.offset[1] + 0.02, fitted.offset[2]]] as const);
  await idle(page);
  // The mannequin as another tool would write it: a head of its own, imported.
  const mannequin = buildMannequinHead();
  await restarted(page, () => dropFile(page, objFile(mannequin, (x, y, z) => [x, y, z]), 'same-shape.obj'));
  expect((await studioState(page)).head.key).not.toBe('mannequin');
  const after = await groom(page);
  expect(after, 'the groom came along').not.toBeNull();
  expect(after!).toMatchObject({ file: 'cap.hair', strands: 300, drawnStrands: 300 });
  await expect(page.locator('#notice')).toContainText('Brought back the groom cap.hair from your last visit, fitted to this head');
  // A head of the same shape: fitted where it was first fitted, not where the hand put it on the old one.
  expect(Math.abs(after!.offset[1] - fitted.offset[1]), 'fitted afresh').toBeLessThan(0.005);
});
