import { describe, expect, it } from 'vitest';
import { checkExportSize, EXPORT_SUPERSAMPLE, exportLayout } from '../../src/render/exportTiles';
import { defaultExportSize, sideProblem } from '../../src/ui/ExportPngDialog';

describe('export sizes', () => {
  it('takes whole sides from 16 to 4096 and refuses the rest with a message', () => {
    expect(() => checkExportSize(16, 4096)).not.toThrow();
    for (const [w, h] of [[15, 100], [100, 4097], [5000, 480], [100.5, 100], [Number.NaN, 100], [100, Infinity]]) {
      expect(() => checkExportSize(w!, h!)).toThrow(/16 to 4096 pixels on each side/);
    }
  });

  it('offers twice the canvas, scaled down whole to fit', () => {
    expect(defaultExportSize({ width: 320, height: 240 })).toEqual({ width: 640, height: 480 });
    expect(defaultExportSize({ width: 3000, height: 1500 })).toEqual({ width: 4096, height: 2048 });
    expect(defaultExportSize({ width: 4, height: 2 })).toEqual({ width: 16, height: 16 });
  });

  it('says what is wrong with a typed side', () => {
    expect(sideProblem('Width', '640')).toBeNull();
    expect(sideProblem('Width', '')).toMatch(/number/);
    expect(sideProblem('Width', '12.5')).toMatch(/whole/);
    expect(sideProblem('Height', '5000')).toBe('Height: 16 to 4096 pixels (not 5000).');
  });
});

describe('exportLayout', () => {
  const covered = (width: number, height: number, limit: number): void => {
    const { tileWidth, tileHeight, tiles } = exportLayout(width, height, limit);
    expect(tileWidth * EXPORT_SUPERSAMPLE).toBeLessThanOrEqual(limit);
    expect(tileHeight * EXPORT_SUPERSAMPLE).toBeLessThanOrEqual(limit);
    const count = new Uint8Array(width * height);
    for (const t of tiles) {
      expect(t.width).toBeLessThanOrEqual(tileWidth);
      expect(t.height).toBeLessThanOrEqual(tileHeight);
      for (let y = t.y; y < t.y + t.height; y++) for (let x = t.x; x < t.x + t.width; x++) count[y * width + x]!++;
    }
    expect(count.every((c) => c === 1)).toBe(true);
  };

  it('draws a picture whose supersampled scene fits in one tile', () => {
    expect(exportLayout(640, 480, 2048)).toEqual({ tileWidth: 640, tileHeight: 480, tiles: [{ x: 0, y: 0, width: 640, height: 480 }] });
  });

  it('cuts bigger ones into equal tiles that cover every pixel once', () => {
    expect(exportLayout(4096, 4096, 2048).tiles).toHaveLength(16);
    expect(exportLayout(3000, 1100, 2048)).toMatchObject({ tileWidth: 1000, tileHeight: 550 });
    covered(3000, 1100, 2048);
    covered(301, 77, 64);
    covered(4096, 16, 2048);
  });
});
