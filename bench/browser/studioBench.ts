import { chromium, type Browser, type Page } from '@playwright/test';
import { build, preview } from 'vite';
import { CHROMIUM_ARGS, chromiumExecutable } from '../../scripts/chromium';
import { median, type BenchResults } from '../table';

const PORT = 4319;

/**
 * Benchmarks in headless Chromium (WebGL2 on SwiftShader) at 1024x768,
 * against a test-mode build of the studio.
 */
/** A 1024x768 page of the studio at `query`, booted and ready. */
async function openStudio(browser: Browser, query: string): Promise<Page> {
  const page = await browser.newPage({ viewport: { width: 1024, height: 768 }, deviceScaleFactor: 1 });
  // Software rendering of a full head takes seconds a frame.
  page.setDefaultTimeout(600_000);
  await page.goto(`http://127.0.0.1:${PORT}/${query}`);
  await page.waitForFunction(() => window.__hair !== undefined);
  await page.evaluate(() => window.__hair!.ready);
  return page;
}

/**
 * The browser benchmarks in groups, as `npm run bench -- --only=…` names
 * them: a name picks the group of that name and those it prefixes before a
 * dash (`edit` is every edit-* group).
 */
export const BROWSER_GROUPS = ['boot', 'worker', 'edit-drag', 'edit-density', 'edit-full', 'render'] as const;
export type BrowserGroup = (typeof BROWSER_GROUPS)[number];

/** The groups `names` pick (see BROWSER_GROUPS); throws on a name that picks none. */
export function browserGroups(names: readonly string[]): Set<BrowserGroup> {
  const picked = new Set<BrowserGroup>();
  for (const name of names) {
    const matching = BROWSER_GROUPS.filter((group) => group === name || group.startsWith(`${name}-`));
    if (matching.length === 0) throw new Error(`no browser benchmark group "${name}" (there are ${BROWSER_GROUPS.join(', ')})`);
    for (const group of matching) picked.add(group);
  }
  return picked;
}

/** A page on the smooth medium style at its full density (107k strands), drawn and quiet. */
async function openFullStyle(browser: Browser): Promise<Page> {
  const page = await openStudio(browser, '?style=empty');
  await page.evaluate(async () => {
    const doc = await (await fetch('styles/smooth-medium.json')).json();
    doc.hair.densityScale = 1;
    const problem = window.__hair!.openStyle(doc);
    if (problem) throw new Error(problem);
    await window.__hair!.whenIdle();
  });
  return page;
}

/** Runs the browser benchmarks of `groups` (all by default). */
export async function benchInBrowser(groups: ReadonlySet<BrowserGroup> = new Set(BROWSER_GROUPS)): Promise<BenchResults> {
  await build({ mode: 'test', logLevel: 'warn', build: { outDir: 'dist-bench' } });
  const server = await preview({ mode: 'test', preview: { port: PORT, strictPort: true }, build: { outDir: 'dist-bench' } });
  const browser = await chromium.launch({ executablePath: chromiumExecutable(), args: [...CHROMIUM_ARGS] });
  try {
    const results: BenchResults = {};
    if (groups.has('boot')) Object.assign(results, await benchBoot(browser));
    if (groups.has('worker')) Object.assign(results, await benchWorker(browser));
    if (groups.has('edit-drag')) Object.assign(results, await benchDrags(browser));
    if (groups.has('edit-density')) Object.assign(results, await benchDensity(browser));
    if (groups.has('edit-full')) Object.assign(results, await benchFullHeadEdits(browser));
    if (groups.has('render')) Object.assign(results, await benchRendering(browser));
    return results;
  } finally {
    await browser.close();
    server.httpServer.close();
  }
}

async function benchBoot(browser: Browser): Promise<BenchResults> {
  const firstFrames: number[] = [];
  let headBuilds: number[] = [];
  for (let load = 0; load < 3; load++) {
    const page = await openStudio(browser, '');
    firstFrames.push((await page.evaluate(() => window.__hair!.bench.firstFrameAt()))!);
    if (load === 0) headBuilds = await page.evaluate(() => window.__hair!.bench.headBuild(7));
    await page.close();
  }
  return { 'boot.first_frame_ms': median(firstFrames), 'head.build_browser_ms': median(headBuilds) };
}

async function benchWorker(browser: Browser): Promise<BenchResults> {
  // The worker round trip on a bald head, so no rendering competes for the cores.
  const page = await openStudio(browser, '?style=empty');
  const roundtrip = await page.evaluate(() => window.__hair!.bench.wispRoundtrip(40));
  await page.close();
  return { 'worker.wisp1k_strands': roundtrip.strands, 'worker.wisp1k_roundtrip_ms': median(roundtrip.times) };
}

async function benchDrags(browser: Browser): Promise<BenchResults> {
  // A control point dragged by pointer events, its wisp's strands regenerated and uploaded.
  const edit = await openStudio(browser, '?style=empty');
  const editUpdate = await edit.evaluate(() => window.__hair!.bench.editUpdate(20));
  await edit.close();

  // The Wisp panel's curl-radius slider dragged by mouse events, its wisp's strands regenerated and uploaded.
  const drag = await openStudio(browser, '?style=empty');
  const modifierDrag = await drag.evaluate(() => window.__hair!.bench.modifierDrag(20));
  await drag.close();
  return {
    'edit.wisp_strands': editUpdate.strands,
    'edit.update_ms': median(editUpdate.times),
    'edit.modifier_drag_strands': modifierDrag.strands,
    'edit.modifier_drag_ms': median(modifierDrag.times),
  };
}

async function benchDensity(browser: Browser): Promise<BenchResults> {
  // Density dabs on the smooth medium style at its full density (107k strands), against the whole style regrown.
  const density = await openFullStyle(browser);
  const densityRun = await density.evaluate(() => window.__hair!.bench.densityDab(20, 7));
  await density.close();
  return {
    'edit.density_strands': densityRun.strands,
    'edit.density_dab_ms': median(densityRun.dab),
    'edit.full_regen_ms': median(densityRun.full),
  };
}

/** Rounds the Comb dabs and their baseline, the control-point update, take turns in (each round a quarter of the 20 of each). */
const DAB_ROUNDS = 4;

async function benchFullHeadEdits(browser: Browser): Promise<BenchResults> {
  // The smooth medium style at full density: Scalp-tool clicks to their frames against full redraws
  // of the same view, then Comb dabs to their strands uploaded.
  const full = await openFullStyle(browser);
  const selectRun = await full.evaluate(() => window.__hair!.bench.selectFrame(7, 5));
  // The dab's goal is a multiple of edit.update_ms: the same update benchmark on a bald page of its
  // own, timed in rounds between the dabs', so that the machine's speed drifting over the minutes a
  // run takes (a shared machine's often does, by half or more) falls on both alike.
  const bald = await openStudio(browser, '?style=empty');
  const dabs: number[] = [];
  const releases: number[] = [];
  const updates: number[] = [];
  let wisps = 0;
  let radius = 0;
  const perRound = 20 / DAB_ROUNDS;
  for (let round = 0; round < DAB_ROUNDS; round++) {
    updates.push(...(await bald.evaluate((moves) => window.__hair!.bench.editUpdate(moves), perRound)).times);
    const brushRun = await full.evaluate((n) => window.__hair!.bench.brushDab(n), perRound);
    dabs.push(...brushRun.times);
    releases.push(...brushRun.releases);
    wisps = brushRun.wisps;
    radius = brushRun.radius;
  }
  await bald.close();
  await full.close();
  return {
    'edit.select_triangles': selectRun.triangles,
    'edit.select_hair_draws': selectRun.hairDrawsInClicks,
    'edit.select_frame_ms': median(selectRun.select),
    'edit.full_frame_ms': median(selectRun.full),
    'edit.brush_dab_wisps': wisps,
    'edit.brush_dab_radius_mm': radius * 1000,
    'edit.brush_dab_ms': median(dabs),
    'edit.brush_dab_update_ms': median(updates),
    'edit.brush_release_ms': median(releases),
  };
}

async function benchRendering(browser: Browser): Promise<BenchResults> {
  // Rendering at the paper's scale (16,215 strands x 23 points), then a full head.
  const render = await openStudio(browser, '?style=empty');
  const strandsAt = async (strands: number, points: number): Promise<number> =>
    render.evaluate(
      async ([wanted, p]) => {
        const doc = await (await fetch('styles/smooth-medium.json')).json();
        doc.hair.pointsPerStrand = p;
        doc.hair.densityScale = wanted / 107221;
        const problem = window.__hair!.openStyle(doc);
        if (problem) throw new Error(problem);
        await window.__hair!.whenIdle();
        window.__hair!.setView('side');
        await window.__hair!.whenIdle();
        return window.__hair!.state()!.hair.strands;
      },
      [strands, points] as const,
    );
  const paperStrands = await strandsAt(16_215, 23);
  const paper = await render.evaluate(() => window.__hair!.bench.render(9, true));
  const fullStrands = await strandsAt(100_000, 32);
  const full = await render.evaluate(() => window.__hair!.bench.render(3, false, true));
  await render.close();
  return {
    'render.paper_strands': paperStrands,
    ...paper,
    'render.full100k_strands': fullStrands,
    'render.full100k_ms': full['render.full_cached_ms']!,
  };
}
