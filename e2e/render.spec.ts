import { expect, test, type Page } from '@playwright/test';
import { hash, kajiyaKay, marschner, norm, srgbToLinear, type V3 } from './hairShading';
import { canvasPixels, idle, openPreset, openStudio } from './studio';

/** A straight strand from `from` to `to` with `points` points. */
function strand(from: V3, to: V3, points: number): number[] {
  return Array.from({ length: points }, (_, j) => {
    const t = j / (points - 1);
    return [from[0] + t * (to[0] - from[0]), from[1] + t * (to[1] - from[1]), from[2] + t * (to[2] - from[2])];
  }).flat();
}

async function show(page: Page, positions: number[], points: number, width: number, colour: string): Promise<void> {
  await page.evaluate(([p, n, w, c]) => window.__hair!.render.showStrands(p, n, w, c), [positions, points, width, colour] as const);
  await idle(page);
}

test.describe('the hair renderer', () => {
  test('shades a strand by the Kajiya-Kay formula', async ({ page }) => {
    await openStudio(page, '/?style=empty');
    await page.evaluate(() => {
      window.__hair!.render.setRender({ shadows: false, antiAliasing: 'none', keyLight: { azimuth: 0.9, elevation: 0.4 } });
      window.__hair!.render.setCamera([0.35, 0, 0.5], [0.35, 0, 0]);
    });
    // A vertical strand off to the side of the head, 1 cm wide: it covers its pixels fully.
    await show(page, strand([0.35, 0.05, 0], [0.35, -0.05, 0], 9), 9, 0.01, '#808080');
    const [x, y] = await page.evaluate(() => window.__hair!.render.project([0.35, 0, 0]));
    const measured = await page.evaluate(([px, py]) => window.__hair!.render.scenePixel(px, py), [x, y] as const);
    const L = await page.evaluate(() => window.__hair!.render.lightDirection());
    const { light, ambient } = await page.evaluate(() => window.__hair!.render.lightColours());
    const T: V3 = [0, -1, 0];
    const E: V3 = norm([0, 0, 0.5]);
    const N = E;
    const r1 = hash(0);
    const r2 = hash(7919);
    const base = srgbToLinear(0x80 / 255);
    const colour: V3 = [0, 1, 2].map(() => base * (0.85 + 0.3 * r1) * (0.9 + (1.12 - 0.9) * 0.5)) as V3;
    const lit = kajiyaKay(T, N, L, E, colour, (r2 - 0.5) * 0.12, r2);
    const expected = [0, 1, 2].map((c) => ambient[c]! * colour[c]! + light[c]! * lit[c]!);
    expect(measured[3]).toBeCloseTo(1, 2); // fully covered
    for (let c = 0; c < 3; c++) expect(Math.abs(measured[c]! - expected[c]!) / expected[c]!).toBeLessThan(0.02);
    expect(await page.evaluate(() => window.__hair!.glError())).toBe(0);
  });

  test('shades a strand by the Marschner lobes, glowing when lit from behind', async ({ page }) => {
    await openStudio(page, '/?style=empty');
    await page.evaluate(() => window.__hair!.render.setCamera([0.35, 0, 0.5], [0.35, 0, 0]));
    await show(page, strand([0.35, 0.05, 0], [0.35, -0.05, 0], 9), 9, 0.01, '#808080');
    const [x, y] = await page.evaluate(() => window.__hair!.render.project([0.35, 0, 0]));
    const { light, ambient } = await page.evaluate(() => window.__hair!.render.lightColours());
    const T: V3 = [0, -1, 0];
    const E: V3 = norm([0, 0, 0.5]);
    const r1 = hash(0);
    const r2 = hash(7919);
    const base = srgbToLinear(0x80 / 255);
    const colour: V3 = [0, 1, 2].map(() => base * (0.85 + 0.3 * r1) * (0.9 + (1.12 - 0.9) * 0.5)) as V3;
    const shade = async (shading: 'kajiya-kay' | 'marschner', azimuth: number, elevation: number) => {
      await page.evaluate(([s, a, e]) => window.__hair!.render.setRender({ shading: s, shadows: false, antiAliasing: 'none', keyLight: { azimuth: a, elevation: e } }), [shading, azimuth, elevation] as const);
      await idle(page);
      const measured = await page.evaluate(([px, py]) => window.__hair!.render.scenePixel(px, py), [x, y] as const);
      const L = await page.evaluate(() => window.__hair!.render.lightDirection());
      return { measured, L };
    };
    for (const [azimuth, elevation] of [[0.9, 0.4], [2.9, 0.02]] as const) {
      const { measured, L } = await shade('marschner', azimuth, elevation);
      const lit = marschner(T, L, E, colour, 0.3, (r2 - 0.5) * 0.02);
      const expected = [0, 1, 2].map((c) => ambient[c]! * colour[c]! + light[c]! * lit[c]!);
      for (let c = 0; c < 3; c++) expect(Math.abs(measured[c]! - expected[c]!) / expected[c]!).toBeLessThan(0.03);
    }
    // Lit from behind, light passes through the fibre (TT): Marschner's strand glows, Kajiya-Kay's stays dim.
    const backlit = (await shade('marschner', 2.9, 0.02)).measured;
    const kajiya = (await shade('kajiya-kay', 2.9, 0.02)).measured;
    expect(backlit[1]!).toBeGreaterThan(2 * kajiya[1]!);
    expect(await page.evaluate(() => window.__hair!.glError())).toBe(0);
  });

  test('a strand behind a dense wisp, seen from the light, is in its shadow', async ({ page }) => {
    await openStudio(page, '/?style=empty');
    // Light from +z; a wall of strands at z = 0.05 between it and a strand at z = 0; another strand at z = 0.1 in front.
    await page.evaluate(() => {
      window.__hair!.render.setRender({ shadows: true, antiAliasing: 'none', placement: 'uniform', keyLight: { azimuth: 0, elevation: 0 } });
      window.__hair!.render.setCamera([0.8, 0, 0.05], [0.3, 0, 0.05]);
    });
    const wall: number[] = [];
    // Strands closer than a shadow-map texel, so the wall has no gaps in the map.
    for (let layer = 0; layer < 5; layer++) {
      for (let i = 0; i < 120; i++) {
        const x = 0.27 + (i / 119) * 0.06;
        const z = 0.045 + layer * 0.0025;
        wall.push(...strand([x, 0.03, z], [x, -0.03, z], 7));
      }
    }
    const behind = strand([0.3, 0.03, 0], [0.3, -0.03, 0], 7);
    const front = strand([0.3, 0.03, 0.1], [0.3, -0.03, 0.1], 7);
    await show(page, [...wall, ...behind, ...front], 7, 0.002, '#a08060');
    const luminance = async (point: V3): Promise<number> => {
      const [x, y] = await page.evaluate((p) => window.__hair!.render.project(p), point);
      const [r, g, b] = await page.evaluate(([px, py]) => window.__hair!.render.scenePixel(px, py), [x, y] as const);
      return 0.2126 * r! + 0.7152 * g! + 0.0722 * b!;
    };
    const shadowed = await luminance([0.3, 0, 0]);
    const lit = await luminance([0.3, 0, 0.1]);
    expect(shadowed).toBeLessThan(0.5 * lit);
    // Shadows off: the strand behind the wall is at least twice as bright (the wall takes over half its light).
    await page.evaluate(() => window.__hair!.render.setRender({ shadows: false }));
    await idle(page);
    expect(await luminance([0.3, 0, 0])).toBeGreaterThan(2 * shadowed);
  });

  test('one MRT pass and four passes make the same 16 layers', async ({ page }) => {
    await openPreset(page, 'curly-short', 0.15);
    const { maxDifference, maxValue } = await page.evaluate(() => window.__hair!.render.compareShadowBuilds());
    expect(maxValue).toBeGreaterThan(0.5);
    expect(maxDifference).toBeLessThan(1e-3 * maxValue + 1e-3);
  });

  test('the shaders read the 16 layers from one volume, a layer a slice, exactly as rendered', async ({ page }) => {
    await openPreset(page, 'curly-short', 0.15);
    const { maxDifference, maxValue } = await page.evaluate(() => window.__hair!.render.compareShadowVolume());
    expect(maxValue).toBeGreaterThan(0.5);
    expect(maxDifference).toBe(0);
  });

  test('the per-point frames pass writes exactly the points it is given, runs inside a band, across bands and whole bands', async ({ page }) => {
    await openPreset(page, 'curly-short', 0.15);
    // 4,096 pairs a band: a run inside one band, odd ends, one across three bands, one of whole bands.
    const ranges = [
      { from: 1001, to: 4467 },
      { from: 9000, to: 9001 },
      { from: 20000, to: 41111 },
      { from: 2 * 8192, to: 2 * 8192 + 1 },
      { from: 8192 * 5, to: 8192 * 7 },
    ].sort((a, b) => a.from - b.from);
    const { wrongInside, writtenOutside, written } = await page.evaluate((r) => window.__hair!.render.checkFrameRanges(r), ranges);
    expect(written).toBeGreaterThan(30000);
    expect(wrongInside).toBe(0);
    expect(writtenOutside).toBe(0);
  });

  test('camera moves reuse the shadow maps; hair edits rebuild them', async ({ page }) => {
    await openPreset(page, 'curly-short', 0.1);
    const rebuilds = () => page.evaluate(() => window.__hair!.render.shadowRebuilds());
    const before = await rebuilds();
    await page.evaluate(() => window.__hair!.setView('side'));
    await idle(page);
    await page.evaluate(() => window.__hair!.setView('back'));
    await idle(page);
    expect(await rebuilds()).toBe(before);
    await page.evaluate(() => window.__hair!.setHair({ seed: 5 }));
    await idle(page);
    expect(await rebuilds()).toBeGreaterThan(before);
    // Moving the light rebuilds them too.
    const afterEdit = await rebuilds();
    await page.evaluate(() => window.__hair!.render.setRender({ keyLight: { azimuth: -0.5, elevation: 0.3 } }));
    await idle(page);
    expect(await rebuilds()).toBe(afterEdit + 1);
  });

  test('strands under a pixel wide are drawn as lines that look like the ribbons they stand for', async ({ page }) => {
    await openPreset(page, 'smooth-medium', 0.25);
    await page.evaluate(() => {
      window.__hair!.render.setRender({ shadows: true, antiAliasing: 'none' });
      window.__hair!.setView('side');
    });
    await idle(page);
    expect(await page.evaluate(() => window.__hair!.render.primitive())).toBe('lines');
    const rect = (await page.evaluate(() => window.__hair!.render.hairRect()))!;
    const lines = await page.evaluate((r) => window.__hair!.render.sceneMean(r), rect);
    await page.evaluate(() => window.__hair!.render.setPrimitive('ribbons'));
    await idle(page);
    expect(await page.evaluate(() => window.__hair!.render.primitive())).toBe('ribbons');
    const ribbons = await page.evaluate((r) => window.__hair!.render.sceneMean(r), rect);
    // The same hair: as much colour and coverage over the hair's rectangle, within a few per cent.
    for (let c = 0; c < 3; c++) expect(Math.abs(lines[c]! - ribbons[c]!) / ribbons[c]!, `channel ${c}`).toBeLessThan(0.04);
    // Strands wider than a pixel (close up, or thick) are ribbons again.
    await page.evaluate(() => window.__hair!.render.setPrimitive('auto'));
    await show(page, strand([0.35, 0.05, 0], [0.35, -0.05, 0], 9), 9, 0.002, '#808080');
    expect(await page.evaluate(() => window.__hair!.render.primitive())).toBe('ribbons');
    expect(await page.evaluate(() => window.__hair!.glError())).toBe(0);
  });

  test('every anti-aliasing mode renders; the post filters touch only the hair’s rectangle', async ({ page }) => {
    await openPreset(page, 'curly-short', 0.1);
    await page.evaluate(() => window.__hair!.render.setRender({ antiAliasing: 'none' }));
    await idle(page);
    const none = await canvasPixels(page);
    const rect = (await page.evaluate(() => window.__hair!.render.hairRect()))!;
    expect(rect.width).toBeGreaterThan(50);
    for (const mode of ['box', 'gaussian', 'fxaa', 'ssaa2', 'ssaa2-gaussian', 'msaa4'] as const) {
      await page.evaluate((m) => window.__hair!.render.setRender({ antiAliasing: m }), mode);
      await idle(page);
      expect(await page.evaluate(() => window.__hair!.glError()), mode).toBe(0);
      const shot = await canvasPixels(page);
      let inside = 0;
      let outside = 0;
      for (let py = 0; py < shot.height; py++) {
        for (let px = 0; px < shot.width; px++) {
          const o = (py * shot.width + px) * 4;
          const differs = [0, 1, 2].some((c) => Math.abs(shot.data[o + c]! - none.data[o + c]!) > 2);
          if (!differs) continue;
          // Screenshots are top-down; the rectangle is bottom-up, in drawing-buffer pixels.
          const gy = shot.height - 1 - py;
          const within = px >= rect.x - 1 && px < rect.x + rect.width + 1 && gy >= rect.y - 1 && gy < rect.y + rect.height + 1;
          if (within) inside++;
          else outside++;
        }
      }
      expect(inside, `${mode} changes the hair`).toBeGreaterThan(50);
      if (mode === 'box' || mode === 'gaussian' || mode === 'fxaa') expect(outside, `${mode} stays inside the hair's rectangle`).toBe(0);
    }
  });

  test('an edit to one wisp uploads only that wisp’s points of the strand texture', async ({ page }) => {
    await openPreset(page, 'curly-short', 0.1);
    await page.evaluate(() => window.__hair!.render.takeUploadedBytes());
    const wisp = await page.evaluate(() => window.__hair!.style().wisps[17]!.id);
    await page.evaluate((id) => window.__hair!.setWispParams(id, { maxOffset: 0.006 }), wisp);
    await idle(page);
    const uploaded = await page.evaluate(() => window.__hair!.render.takeUploadedBytes());
    // One wisp of 240: its points alone, 12 bytes each (its strands keep their slots).
    const points = await page.evaluate((id) => window.__hair!.wispPositions(id)!.length / 3, wisp);
    expect(points).toBeGreaterThan(0);
    expect(uploaded).toBe(points * 12);
  });

  test('holds at most 32 GPU bytes per strand point', async ({ page }) => {
    await openPreset(page, 'curly-short', 0.1);
    const perPoint = await page.evaluate(() => window.__hair!.render.gpuBytesPerPoint());
    expect(perPoint).toBeGreaterThan(12);
    expect(perPoint).toBeLessThanOrEqual(32);
  });
});

test.describe('the hair renderer, as pictures', () => {
  for (const [name, settings] of [
    ['shadows-on', { shadows: true, placement: 'uniform', antiAliasing: 'gaussian' }],
    ['shadows-off', { shadows: false, antiAliasing: 'gaussian' }],
    ['deep-opacity-maps', { shadows: true, placement: 'deep', antiAliasing: 'gaussian' }],
    ['marschner', { shading: 'marschner', shadows: true, placement: 'uniform', antiAliasing: 'gaussian' }],
  ] as const) {
    test(`smooth medium length, ${name}`, async ({ page }) => {
      await openPreset(page, 'smooth-medium', 0.25);
      await page.evaluate((s) => window.__hair!.render.setRender(s), settings);
      await page.evaluate(() => window.__hair!.setView('back'));
      await idle(page);
      await expect(page.locator('#viewport canvas')).toHaveScreenshot(`smooth-medium-${name}.png`);
    });
  }

  test('anti-aliasing modes on curly short', async ({ page }) => {
    await openPreset(page, 'curly-short', 0.2);
    for (const mode of ['none', 'box', 'gaussian', 'fxaa', 'ssaa2', 'ssaa2-gaussian', 'msaa4'] as const) {
      await page.evaluate((m) => window.__hair!.render.setRender({ antiAliasing: m, shadows: true }), mode);
      await idle(page);
      await expect(page.locator('#viewport canvas')).toHaveScreenshot(`curly-short-aa-${mode}.png`);
    }
  });
});
