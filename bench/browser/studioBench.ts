import { chromium } from '@playwright/test';
import { build, preview } from 'vite';
import { CHROMIUM_ARGS, chromiumExecutable } from '../../scripts/chromium';
import { median, type BenchResults } from '../table';

const PORT = 4319;

/**
 * Benchmarks in headless Chromium (WebGL2 on SwiftShader) at 1024x768,
 * against a test-mode build of the studio.
 */
export async function benchInBrowser(): Promise<BenchResults> {
  await build({ mode: 'test', logLevel: 'warn', build: { outDir: 'dist-bench' } });
  const server = await preview({ mode: 'test', preview: { port: PORT, strictPort: true }, build: { outDir: 'dist-bench' } });
  const browser = await chromium.launch({ executablePath: chromiumExecutable(), args: [...CHROMIUM_ARGS] });
  try {
    const firstFrames: number[] = [];
    let headBuilds: number[] = [];
    for (let load = 0; load < 3; load++) {
      const page = await browser.newPage({ viewport: { width: 1024, height: 768 }, deviceScaleFactor: 1 });
      await page.goto(`http://127.0.0.1:${PORT}/`);
      await page.waitForFunction(() => window.__hair !== undefined);
      await page.evaluate(() => window.__hair!.ready);
      firstFrames.push((await page.evaluate(() => window.__hair!.bench.firstFrameAt()))!);
      if (load === 0) headBuilds = await page.evaluate(() => window.__hair!.bench.headBuild(7));
      await page.close();
    }
    // The worker round trip on a bald head, so no rendering competes for the cores.
    const page = await browser.newPage({ viewport: { width: 1024, height: 768 }, deviceScaleFactor: 1 });
    await page.goto(`http://127.0.0.1:${PORT}/?style=empty`);
    await page.waitForFunction(() => window.__hair !== undefined);
    await page.evaluate(() => window.__hair!.ready);
    const roundtrip = await page.evaluate(() => window.__hair!.bench.wispRoundtrip(40));
    await page.close();
    return {
      'boot.first_frame_ms': median(firstFrames),
      'head.build_browser_ms': median(headBuilds),
      'worker.wisp1k_strands': roundtrip.strands,
      'worker.wisp1k_roundtrip_ms': median(roundtrip.times),
    };
  } finally {
    await browser.close();
    server.httpServer.close();
  }
}
