import { EXPORT_MAX_SIDE, EXPORT_MIN_SIDE } from '../io/pngExport';

/** Scene pixels per exported pixel, each way: exports are always supersampled. */
export const EXPORT_SUPERSAMPLE = 2;

/**
 * The largest scene tile an export draws at once, pixels a side. A 4096 px
 * export supersampled is 8192² scene pixels: 768 MB of half-float colour
 * and depth in one target, more than many GPUs will hand a web page, and
 * over MAX_TEXTURE_SIZE on some. Tiles of 2048² (48 MB) fit every WebGL2
 * implementation (2048 is the least MAX_TEXTURE_SIZE, MAX_RENDERBUFFER_SIZE
 * and MAX_VIEWPORT_DIMS WebGL2 allows), so supersampling is never dropped.
 */
export const EXPORT_TILE_LIMIT = 2048;

/** A rectangle of the exported picture, pixels, origin bottom left (as GL has it). */
export interface ExportTile {
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

export interface ExportLayout {
  /** Every tile is drawn this large (exported pixels); those at the right and top edges are cut to the picture. */
  readonly tileWidth: number;
  readonly tileHeight: number;
  readonly tiles: readonly ExportTile[];
}

/** Throws a message fit for the person asking unless both sides are whole pixels within the limits. */
export function checkExportSize(width: number, height: number): void {
  const ok = (side: number): boolean => Number.isInteger(side) && side >= EXPORT_MIN_SIDE && side <= EXPORT_MAX_SIDE;
  if (!ok(width) || !ok(height)) {
    throw new Error(`A PNG export is ${EXPORT_MIN_SIDE} to ${EXPORT_MAX_SIDE} pixels on each side, in whole pixels; ${width} × ${height} is not.`);
  }
}

/**
 * Cuts a width x height picture into equal tiles whose supersampled scene
 * fits `maxScene` pixels a side: as few as will do, sized to the picture so
 * that little is drawn past its edges.
 */
export function exportLayout(width: number, height: number, maxScene: number): ExportLayout {
  const maxTile = Math.floor(maxScene / EXPORT_SUPERSAMPLE);
  if (maxTile < 1) throw new Error(`the GPU cannot draw ${EXPORT_SUPERSAMPLE} × ${EXPORT_SUPERSAMPLE} supersampled tiles (limit ${maxScene} px)`);
  const columns = Math.ceil(width / maxTile);
  const rows = Math.ceil(height / maxTile);
  const tileWidth = Math.ceil(width / columns);
  const tileHeight = Math.ceil(height / rows);
  const tiles: ExportTile[] = [];
  for (let y = 0; y < height; y += tileHeight) {
    for (let x = 0; x < width; x += tileWidth) {
      tiles.push({ x, y, width: Math.min(tileWidth, width - x), height: Math.min(tileHeight, height - y) });
    }
  }
  return { tileWidth, tileHeight, tiles };
}
