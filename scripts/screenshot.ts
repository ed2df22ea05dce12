/**
 * Renders the studio to PNG files: `npm run screenshot` writes the README's
 * picture (docs/screenshot.png). Extra arguments: `--out DIR` writes one
 * picture per named view there instead, `--size WxH` sets the viewport,
 * `--style ID` opens a built-in style (or `empty`), `--density F` at F times
 * its density, `--scalp` tints the scalp, `--render JSON` changes render
 * settings (e.g. '{"shading":"marschner"}').
 */
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { chromium } from '@playwright/test';
import { build, preview } from 'vite';
import { CHROMIUM_ARGS, chromiumExecutable } from './chromium';

const args = process.argv.slice(2);
const option = (name: string): string | undefined => {
  const i = args.indexOf(name);
  return i >= 0 ? args[i + 1] : undefined;
};
const [width, height] = (option('--size') ?? '960x600').split('x').map(Number) as [number, number];
const outDir = option('--out');
const tint = args.includes('--scalp');
const style = option('--style');
const density = option('--density');
const renderSettings = option('--render');

// SHOT_PORT lets two runs share a machine, each with its own port and build folder.
const port = Number(process.env.SHOT_PORT ?? 4317);
const shotDir = process.env.SHOT_PORT ? `dist-shot-${port}` : 'dist-shot';
await build({ mode: 'test', logLevel: 'warn', build: { outDir: shotDir } });
const server = await preview({ mode: 'test', preview: { port, strictPort: true }, build: { outDir: shotDir } });
const browser = await chromium.launch({ executablePath: chromiumExecutable(), args: [...CHROMIUM_ARGS] });
try {
  const page = await browser.newPage({ viewport: { width, height }, deviceScaleFactor: 1 });
  page.setDefaultTimeout(300_000);
  page.on('console', (m) => console.log('[page]', m.type(), m.text()));
  // With --density the style opens at a fraction of its strands (software rendering is slow).
  const first = density ? 'empty' : style;
  await page.goto(`http://127.0.0.1:${port}/${first ? `?style=${encodeURIComponent(first)}` : ''}`);
  await page.waitForFunction(() => window.__hair !== undefined);
  await page.evaluate(() => window.__hair!.ready);
  if (density) {
    const problem = await page.evaluate(
      async ([id, scale]) => {
        const doc = await (await fetch(`styles/${id}.json`)).json();
        doc.hair.densityScale = scale;
        return window.__hair!.openStyle(doc);
      },
      [style ?? 'smooth-medium', Number(density)] as const,
    );
    if (problem) throw new Error(problem);
  }
  if (renderSettings) await page.evaluate((r) => window.__hair!.render.setRender(JSON.parse(r)), renderSettings);
  if (outDir) {
    mkdirSync(outDir, { recursive: true });
    for (const view of ['front', 'side', 'back', 'top'] as const) {
      await page.evaluate(([v, t]) => { window.__hair!.setView(v); window.__hair!.setScalpTint(t); }, [view, tint] as const);
      await page.evaluate(() => window.__hair!.whenIdle());
      await page.screenshot({ path: join(outDir, `${view}${tint ? '-scalp' : ''}.png`) });
    }
  } else {
    mkdirSync('docs', { recursive: true });
    await page.evaluate(() => window.__hair!.whenIdle());
    await page.screenshot({ path: 'docs/screenshot.png' });
  }
} finally {
  await browser.close();
  server.httpServer.close();
}
