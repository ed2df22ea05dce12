import assert from 'node:assert/strict';
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import { MANNEQUIN_FINGERPRINT } from '../src/geometry/head/mannequin';
import { blocks, brokenVariants, compare, differences, hairMask, mismatches, viewMismatches, BOUND } from './picture';
import { canvasBox, canvasPixels, click, docText, drag, idle, openPreset, openStudio, press, type StudioPage, type V3 } from './studio';

/**
 * The Firefox smoke suite: the studio boots, draws, opens a share link and
 * takes a real mouse edit with undo in Firefox (ESR, WebGL2 on llvmpipe),
 * and draws the default style the way Chromium does.
 */

export type BrowserName = 'firefox' | 'chromium';

export interface SmokeEnv {
  /** The studio's address, ending in '/'. */
  readonly base: string;
  /** A fresh page (in a browser context of its own) of that browser; closed when the test ends. */
  page(browser: BrowserName, viewport?: { width: number; height: number }): Promise<StudioPage>;
  /** Writes a picture to the suite's output folder; returns its path. */
  save(name: string, png: PNG): string;
  /** A line for the log and the report. */
  note(line: string): void;
}

export interface SmokeTest {
  readonly name: string;
  /** The test fails when it runs longer than this. */
  readonly timeoutMs: number;
  run(env: SmokeEnv): Promise<void>;
}

/** The style `/` opens (DEFAULT_PRESET in src/main.ts). */
const DEFAULT_STYLE = 'smooth-medium';
const styles = new URL('../public/styles/', import.meta.url);
const defaultStyle = JSON.parse(readFileSync(new URL(`${DEFAULT_STYLE}.json`, styles), 'utf8')) as { name: string; wisps: unknown[] };

/** Pictures are compared at a quarter of the style's density, as the Playwright suite's pictures are: software rendering is slow. */
const PICTURE_DENSITY = 0.25;

function noErrors(s: StudioPage): void {
  assert.deepEqual(s.errors, [], `${s.browserName} logged errors`);
}

const state = async (s: StudioPage) => {
  const st = await s.page.evaluate(() => window.__hair!.state());
  if (!st) assert.fail(`the studio did not start in ${s.browserName}: ${await s.page.evaluate(() => window.__hair!.bootError())}`);
  return st;
};

const sub = (a: readonly number[], b: readonly number[]): V3 => [a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!];
const dot3 = (a: readonly number[], b: readonly number[]): number => a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]!;
const length3 = (a: readonly number[]): number => Math.hypot(a[0]!, a[1]!, a[2]!);
/** How far (m) a displacement strays sideways from the unit direction `axis`. */
const strayFrom = (d: readonly number[], axis: readonly number[]): number => {
  const along = dot3(d, axis);
  return length3([d[0]! - along * axis[0]!, d[1]! - along * axis[1]!, d[2]! - along * axis[2]!]);
};
/** Control points are stored on a 10 µm grid: a displacement between two of them strays up to √3 × 10 µm (GRID_STRAY in e2e/editing.ts). */
const GRID_STRAY = 1.8e-5;

export const tests: SmokeTest[] = [
  {
    name: 'boots on the mannequin with the default style and no console errors',
    timeoutMs: 90_000,
    async run(env) {
      const ff = await env.page('firefox');
      await openStudio(ff, env.base);
      const st = await state(ff);
      assert.equal(st.head.key, 'mannequin-1');
      // Firefox builds the very mesh Node builds: styles index its triangles.
      assert.equal(st.head.fingerprint, MANNEQUIN_FINGERPRINT);
      assert.equal(st.style.name, defaultStyle.name, `/ opened another style than ${DEFAULT_STYLE} (update DEFAULT_STYLE in e2e-firefox/smoke.ts if the default changed)`);
      assert.equal(st.style.wisps, defaultStyle.wisps.length);
      assert.ok(st.hair.strands > 10_000, `only ${st.hair.strands} strands grown`);
      assert.equal(st.hair.inWorker, true, 'the hair is not generated in the worker');
      assert.ok(st.frames > 0, 'no frame drawn');
      assert.equal(await ff.page.evaluate(() => window.__hair!.glError()), 0);
      assert.equal(await ff.page.evaluate(() => window.__hair!.bootError()), null);
      const status = await ff.page.evaluate(() => document.querySelector('[data-testid="status"]')?.textContent ?? '');
      assert.match(status, /triangles/);
      // The first picture at full density, as the browser shows it (llvmpipe takes a while: the screenshot waits for it).
      const shot = await canvasPixels(ff);
      env.note(`Firefox: ${st.hair.strands} strands, ${st.frames} frames at boot; picture: ${env.save('firefox-boot.png', shot)}`);
      const background = differences(shot, solid(shot, shot.data[0]!, shot.data[1]!, shot.data[2]!));
      assert.ok(background.outlierBlocks > 0.2, `the view is mostly background (${background.outlierBlocks.toFixed(3)} of blocks differ from it)`);
      assert.equal(await ff.page.evaluate(() => window.__hair!.glError()), 0);
      noErrors(ff);
    },
  },
  {
    name: 'draws the default style: not empty, and like Chromium within a loose bound',
    timeoutMs: 150_000,
    async run(env) {
      const shots: Record<BrowserName, { hair: PNG; bald: PNG }> = {} as never;
      for (const name of ['chromium', 'firefox'] as const) {
        const s = await env.page(name);
        await openStudio(s, `${env.base}?style=empty`);
        const bald = await canvasPixels(s);
        await openPreset(s, DEFAULT_STYLE, PICTURE_DENSITY);
        const hair = await canvasPixels(s);
        shots[name] = { hair, bald };
        env.note(`pictures: ${env.save(`${name}-default.png`, hair)}, ${env.save(`${name}-bald.png`, bald)}`);
        assert.equal(await s.page.evaluate(() => window.__hair!.glError()), 0, `${name}: WebGL error`);
        noErrors(s);
      }
      const ch = shots.chromium;
      const ff = shots.firefox;
      // Not empty: Firefox drew hair over the head (against its own bald head), and the view is not one colour.
      const own = hairMask(blocks(ff.hair), blocks(ff.bald));
      const ownCoverage = own.filter(Boolean).length / own.length;
      assert.ok(ownCoverage >= BOUND.minHairCoverage, `Firefox drew hair over only ${ownCoverage.toFixed(3)} of the view`);
      const background = differences(ff.hair, solid(ff.hair, ff.hair.data[0]!, ff.hair.data[1]!, ff.hair.data[2]!));
      assert.ok(background.outlierBlocks > 0.2, `Firefox's view is mostly background (${background.outlierBlocks.toFixed(3)} of blocks differ from it)`);
      // The bald head alone matches as well (head shading, background, camera).
      const head = differences(ch.bald, ff.bald);
      env.note(`bald head, Firefox vs Chromium: ${JSON.stringify(round(head))}`);
      assert.deepEqual(viewMismatches(head), [], 'the bald head differs from Chromium’s');
      const c = compare(ch.hair, ch.bald, ff.hair);
      env.note(`default style, Firefox vs Chromium: ${JSON.stringify(round(c))}`);
      assert.deepEqual(mismatches(c), [], 'Firefox’s picture differs from Chromium’s');
      // The bound is not vacuous: broken pictures made from Firefox's own fail it.
      for (const [what, broken] of Object.entries(brokenVariants(ff.hair, ff.bald, ch.hair, ch.bald))) {
        const why = mismatches(compare(ch.hair, ch.bald, broken));
        env.note(`  ${what}: fails ${why.length} checks (${why.join('; ')})`);
        assert.ok(why.length >= 2, `a broken picture (${what}) is not told apart from a good one by at least two checks`);
      }
    },
  },
  {
    name: 'a share link made in Firefox opens the same style in a fresh Firefox page, and in Chromium',
    timeoutMs: 120_000,
    async run(env) {
      const NAME = 'Firefox smoke – “Zöpfe” & <b>share</b>';
      const ff = await env.page('firefox');
      await openStudio(ff, `${env.base}?style=empty`);
      await openPreset(ff, DEFAULT_STYLE, 0.05, NAME);
      assert.equal((await state(ff)).style.name, NAME);
      const expected = await docText(ff);
      const link = await ff.page.evaluate(() => window.__hair!.documents.link());
      assert.ok(link.startsWith(`${env.base}#s=`), `not a share link of this studio: ${link.slice(0, 80)}…`);
      env.note(`share link: ${link.length} characters`);
      noErrors(ff);
      for (const name of ['firefox', 'chromium'] as const) {
        const fresh = await env.page(name);
        await openStudio(fresh, link);
        // The link is read after boot: wait until its style is the one shown.
        await fresh.page
          .waitForFunction((want) => JSON.stringify(window.__hair!.style()) === want, { timeout: 30_000, polling: 100 }, expected)
          .catch(async () => {
            const got = await state(fresh);
            assert.fail(`${name} opened “${got.style.name}” (${got.style.wisps} wisps), not the linked style`);
          });
        await idle(fresh);
        const st = await state(fresh);
        assert.equal(st.style.name, NAME);
        assert.equal(st.style.wisps, defaultStyle.wisps.length);
        assert.ok(st.hair.strands > 0, `${name}: the linked style grew no hair`);
        // The fragment is cleared once read.
        assert.equal(await fresh.page.evaluate(() => location.hash), '');
        noErrors(fresh);
      }
    },
  },
  {
    name: 'drag a control point with the real mouse, then Ctrl+Z puts it back (and Ctrl+Shift+Z again)',
    timeoutMs: 120_000,
    async run(env) {
      // The tools need room beside the head, as in e2e/edit.spec.ts.
      const ff = await env.page('firefox', { width: 760, height: 560 });
      const page = ff.page;
      await openStudio(ff, `${env.base}?style=empty`);
      await page.evaluate(() => window.__hair!.setView('side'));
      await idle(ff);
      // Grow a wisp at the crown: the Scalp tool, a click, G (the Scalp tool stays on for the next one).
      const box = await canvasBox(ff);
      await press(ff, 's');
      await click(ff, { x: box.x + box.width * 0.5, y: box.y + box.height * 0.3 });
      assert.ok((await page.evaluate(() => window.__hair!.editor.state())).triangles.length > 0, 'the click selected no scalp triangles');
      await press(ff, 'g');
      const grown = await page.evaluate(() => window.__hair!.editor.state());
      assert.equal(grown.wisps.length, 1, 'G grew no wisp');
      assert.equal(grown.tool, 'scalp', 'New wisp left the Scalp tool');
      // The Style tool, to shape it.
      await press(ff, 'v');
      const id = grown.wisps[0]!;
      const strand = async (): Promise<V3[]> => (await page.evaluate(() => window.__hair!.style())).wisps.find((w) => w.id === id)!.keyStrand as V3[];
      const start = (await strand())[3]!;
      // Click its control point 3: selected, with the gizmo's red (active) arrow along the strand.
      const at = await page.evaluate((p) => window.__hair!.editor.toPage(p), start);
      await click(ff, at);
      const selected = await page.evaluate(() => window.__hair!.editor.state());
      assert.equal(selected.point, 3, 'the click did not select control point 3');
      const gizmo = await page.evaluate(() => window.__hair!.editor.gizmo());
      assert.ok(gizmo, 'no gizmo at the selected point');
      const before = await docText(ff);
      // Drag from the point 30 pixels along the active arrow's direction on screen.
      const origin = await page.evaluate((p) => window.__hair!.editor.toPage(p), gizmo.at);
      const tip = gizmo.tips[selected.axis]!;
      const length = Math.hypot(tip.x - origin.x, tip.y - origin.y);
      assert.ok(length > 5, `the active arrow is ${length.toFixed(1)} pixels long on screen`);
      await drag(ff, at, { x: at.x + ((tip.x - origin.x) / length) * 30, y: at.y + ((tip.y - origin.y) / length) * 30 });
      const moved = (await strand())[3]!;
      const d = sub(moved, start);
      assert.ok(length3(d) > 0.003, `the control point moved ${(length3(d) * 1000).toFixed(2)} mm`);
      assert.ok(strayFrom(d, gizmo.axes[selected.axis]!) < GRID_STRAY, 'the control point left the arrow’s line');
      const after = await docText(ff);
      assert.notEqual(after, before, 'the document did not change');
      await press(ff, 'z', ['Control']);
      assert.equal(await docText(ff), before, 'Ctrl+Z did not bring the document back');
      await press(ff, 'z', ['Control', 'Shift']);
      assert.equal(await docText(ff), after, 'Ctrl+Shift+Z did not redo the drag');
      noErrors(ff);
    },
  },
];

function solid(like: PNG, r: number, g: number, b: number): PNG {
  const p = new PNG({ width: like.width, height: like.height });
  for (let i = 0; i < p.data.length; i += 4) {
    p.data[i] = r;
    p.data[i + 1] = g;
    p.data[i + 2] = b;
    p.data[i + 3] = 255;
  }
  return p;
}

function round<T>(value: T): T {
  return JSON.parse(JSON.stringify(value, (_, v: unknown) => (typeof v === 'number' ? Number(v.toFixed(4)) : v))) as T;
}

/** For the runner: a picture written under `folder`. */
export function savePng(folder: string, name: string, png: PNG): string {
  const path = join(folder, name);
  writeFileSync(path, PNG.sync.write(png));
  return path;
}
