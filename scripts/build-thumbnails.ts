/**
 * Renders a thumbnail of every built-in style with the studio itself:
 * `npx tsx scripts/build-thumbnails.ts` writes public/styles/thumbs/<id>.png
 * (192×192, a three-quarter view of the 3D view alone) for each entry of
 * public/styles/index.json. Run scripts/build-presets.ts first.
 *
 * Extra arguments: `--only ID,ID` renders some presets, `--density F` opens
 * them at F times their density (quicker drafts; the committed thumbnails
 * are at full density), `--out DIR` writes elsewhere.
 *
 * Each picture is rendered at twice the size and averaged down 2×2, which
 * keeps single hairs from aliasing into noise at thumbnail size.
 */
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { chromium } from '@playwright/test';
import { PNG } from 'pngjs';
import { build, preview } from 'vite';
import { CHROMIUM_ARGS, chromiumExecutable } from './chromium';

const SIZE = 192;
const SUPERSAMPLE = 2;
// A port and build folder of its own, so it runs beside the e2e tests (4173) and screenshots (4317).
const PORT = 4391;
const OUT_DIR = 'dist-thumbs';

const args = process.argv.slice(2);
const option = (name: string): string | undefined => {
  const i = args.indexOf(name);
  return i >= 0 ? args[i + 1] : undefined;
};
const only = option('--only')?.split(',');
const density = option('--density');
const thumbsDir = option('--out') ?? 'public/styles/thumbs';

interface IndexEntry {
  readonly id: string;
  readonly file: string;
  readonly thumbnail?: string;
}

/** Camera framing: where it looks (head space, metres) and from how far; long hair needs a wider frame. */
interface Framing {
  readonly target: [number, number, number];
  readonly distance: number;
}
const DEFAULT_FRAMING: Framing = { target: [0, 0.005, 0], distance: 0.62 };
const FRAMINGS: Readonly<Record<string, Framing>> = {
  'long-straight': { target: [0, -0.105, -0.01], distance: 1.0 },
};

/** Three-quarter view from the face's left, a little above eye level. */
function cameraPosition({ target, distance }: Framing): [number, number, number] {
  const azimuth = (40 * Math.PI) / 180;
  const elevation = (12 * Math.PI) / 180;
  return [
    target[0] + distance * Math.cos(elevation) * Math.sin(azimuth),
    target[1] + distance * Math.sin(elevation),
    target[2] + distance * Math.cos(elevation) * Math.cos(azimuth),
  ];
}

/** Averages each factor×factor block: the supersampled screenshot down to thumbnail size. */
function downsample(source: PNG, factor: number): PNG {
  const width = Math.floor(source.width / factor);
  const height = Math.floor(source.height / factor);
  const out = new PNG({ width, height, colorType: 2 });
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      for (let c = 0; c < 3; c++) {
        let sum = 0;
        for (let dy = 0; dy < factor; dy++) {
          for (let dx = 0; dx < factor; dx++) sum += source.data[((y * factor + dy) * source.width + x * factor + dx) * 4 + c]!;
        }
        out.data[(y * width + x) * 4 + c] = Math.round(sum / (factor * factor));
      }
      out.data[(y * width + x) * 4 + 3] = 255;
    }
  }
  return out;
}

const index = JSON.parse(readFileSync('public/styles/index.json', 'utf8')) as IndexEntry[];
const entries = index.filter((e) => !only || only.includes(e.id));
if (entries.length === 0) throw new Error(`no preset matches --only ${only?.join(',')}`);

await build({ mode: 'test', logLevel: 'warn', build: { outDir: OUT_DIR } });
const server = await preview({ mode: 'test', preview: { port: PORT, strictPort: true }, build: { outDir: OUT_DIR } });
const browser = await chromium.launch({ executablePath: chromiumExecutable(), args: [...CHROMIUM_ARGS] });
try {
  const page = await browser.newPage({ viewport: { width: SIZE * SUPERSAMPLE, height: SIZE * SUPERSAMPLE }, deviceScaleFactor: 1 });
  page.setDefaultTimeout(600_000);
  page.on('console', (m) => {
    if (m.type() === 'error' || m.type() === 'warning') console.log('[page]', m.type(), m.text());
  });
  await page.goto(`http://127.0.0.1:${PORT}/?style=empty`);
  await page.waitForFunction(() => window.__hair !== undefined);
  await page.evaluate(() => window.__hair!.ready);
  await page.addStyleTag({ path: 'e2e/view-only.css' });
  mkdirSync(thumbsDir, { recursive: true });
  for (const entry of entries) {
    const started = Date.now();
    // The document is read from disk, so a rebuilt preset needs no rebuilt app.
    const doc = JSON.parse(readFileSync(join('public/styles', entry.file), 'utf8'));
    if (density) doc.hair = { ...doc.hair, densityScale: Number(density) };
    const problem = await page.evaluate((d) => window.__hair!.openStyle(d), doc);
    if (problem) throw new Error(`${entry.id}: ${problem}`);
    const framing = FRAMINGS[entry.id] ?? DEFAULT_FRAMING;
    await page.evaluate(([position, target]) => window.__hair!.render.setCamera(position, target), [cameraPosition(framing), framing.target] as const);
    await page.evaluate(() => window.__hair!.whenIdle());
    const canvas = await page.locator('#viewport canvas').first().boundingBox();
    if (!canvas) throw new Error('the studio has no canvas');
    const shot = PNG.sync.read(await page.screenshot({ clip: canvas }));
    const png = PNG.sync.write(downsample(shot, SUPERSAMPLE), { colorType: 2, deflateLevel: 9 });
    const file = join(thumbsDir, `${entry.id}.png`);
    writeFileSync(file, png);
    console.log(`${file}: ${png.length} bytes, ${((Date.now() - started) / 1000).toFixed(1)} s`);
  }
} finally {
  await browser.close();
  server.httpServer.close();
}
