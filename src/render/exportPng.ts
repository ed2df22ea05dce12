import { Color, LinearFilter, NearestFilter, UnsignedByteType, WebGLRenderTarget } from 'three';
import { frameTargetType } from './colourTargets';
import { checkExportSize, EXPORT_SUPERSAMPLE, EXPORT_TILE_LIMIT, exportLayout } from './exportTiles';
import { SCREEN_ONLY, type Viewport } from './Viewport';
import type { PngExportRequest } from '../io/pngExport';

/** What to export: the picture's size in pixels (16…4096 a side) and its background. */
export interface PngExportOptions extends PngExportRequest {
  /** Largest scene tile, pixels a side (default EXPORT_TILE_LIMIT; tests draw the tiled path at small sizes with less). */
  readonly tileLimit?: number;
}

/** An exported picture: sRGB RGBA8 with straight alpha, top row first (as PNG and ImageData have it). */
export interface ViewPixels {
  readonly width: number;
  readonly height: number;
  readonly rgba: Uint8Array;
}

/** The largest scene tile the GL allows, capped at `cap`. */
function sceneLimit(gl: WebGL2RenderingContext, cap: number): number {
  const dims = gl.getParameter(gl.MAX_VIEWPORT_DIMS) as Int32Array;
  return Math.min(cap, gl.getParameter(gl.MAX_TEXTURE_SIZE) as number, gl.getParameter(gl.MAX_RENDERBUFFER_SIZE) as number, dims[0]!, dims[1]!);
}

/**
 * Renders the camera's current view at the requested size through the
 * screen's scene (shading, opacity shadow maps, every strand) and returns
 * its pixels. The camera keeps its fov; the picture's own shape sets the
 * aspect. Always supersampled 2x2 and box-filtered down; a picture whose
 * supersampled scene is over EXPORT_TILE_LIMIT (or the GL's limits) a side
 * is drawn in tiles (camera view offsets) rather than losing supersampling.
 * Strands are sized in the supersampled scene's pixels (the hair's viewport
 * uniform, and ribbons or 1-pixel lines chosen from its height): a big
 * export of a close view draws ribbons where the screen draws lines.
 * A transparent background is cleared to (0,0,0,0), so the scene holds
 * colour premultiplied by coverage; the output pass un-premultiplies it.
 * Everything the screen uses is put back; a screen frame is requested.
 */
export function renderViewPixels(viewport: Viewport, options: PngExportOptions): ViewPixels {
  const { width, height } = options;
  checkExportSize(width, height);
  if (viewport.lost) throw new Error('The view cannot be exported while the graphics context is lost; try again when it is back.');
  const { renderer, scene, camera, pipeline } = viewport;
  const transparent = options.background === 'transparent';
  const layout = exportLayout(width, height, sceneLimit(renderer.getContext() as WebGL2RenderingContext, options.tileLimit ?? EXPORT_TILE_LIMIT));
  const f = EXPORT_SUPERSAMPLE;
  const sceneWidth = layout.tileWidth * f;
  const sceneHeight = layout.tileHeight * f;
  const tiled = layout.tiles.length > 1;

  const raster = new WebGLRenderTarget(sceneWidth, sceneHeight, { type: frameTargetType(renderer), depthBuffer: true, minFilter: LinearFilter, magFilter: LinearFilter });
  const resolved = new WebGLRenderTarget(layout.tileWidth, layout.tileHeight, { type: UnsignedByteType, depthBuffer: false, minFilter: NearestFilter, magFilter: NearestFilter });
  const rgba = new Uint8Array(width * height * 4);
  const readback = new Uint8Array(layout.tileWidth * layout.tileHeight * 4);

  const saved = {
    target: renderer.getRenderTarget(),
    aspect: camera.aspect,
    view: camera.view ? { ...camera.view } : null,
    background: scene.background,
    clearColour: renderer.getClearColor(new Color()),
    clearAlpha: renderer.getClearAlpha(),
  };
  const hidden = scene.children.filter((object) => object.userData[SCREEN_ONLY] === true && object.visible);
  // Tiles are anchored at their bottom left; those on the right and top
  // edges are drawn whole, past the picture, and cut when read back.
  const placeCamera = (x: number, y: number): void => {
    camera.aspect = width / height;
    if (tiled) camera.setViewOffset(width * f, height * f, x * f, (height - y - layout.tileHeight) * f, sceneWidth, sceneHeight);
    camera.updateProjectionMatrix();
  };
  try {
    // The hooks pick ribbons or lines from the camera's projection, so it is set first.
    placeCamera(layout.tiles[0]!.x, layout.tiles[0]!.y);
    viewport.prepareOffscreen({ width: sceneWidth, height: sceneHeight });
    for (const object of hidden) object.visible = false;
    if (transparent) {
      scene.background = null;
      renderer.setClearColor(0x000000, 0);
    }
    for (const tile of layout.tiles) {
      placeCamera(tile.x, tile.y);
      renderer.setRenderTarget(raster);
      renderer.render(scene, camera);
      pipeline.resolveExport(renderer, raster.texture, resolved, transparent);
      renderer.readRenderTargetPixels(resolved, 0, 0, tile.width, tile.height, readback);
      // GL rows run bottom up; the picture's top down.
      const rowBytes = tile.width * 4;
      for (let j = 0; j < tile.height; j++) {
        rgba.set(readback.subarray(j * rowBytes, (j + 1) * rowBytes), ((height - 1 - tile.y - j) * width + tile.x) * 4);
      }
    }
  } finally {
    for (const object of hidden) object.visible = true;
    scene.background = saved.background;
    renderer.setClearColor(saved.clearColour, saved.clearAlpha);
    camera.aspect = saved.aspect;
    camera.view = saved.view;
    camera.updateProjectionMatrix();
    renderer.setRenderTarget(saved.target);
    raster.dispose();
    resolved.dispose();
    // The hair's pixel sizes and strand primitive were the export's: a
    // screen frame sets them back, drawn whole.
    viewport.frames.requestFull();
  }
  return { width, height, rgba };
}

/** Encodes pixels as a PNG through a 2D canvas (OffscreenCanvas where there is one). */
export async function encodePng(pixels: ViewPixels): Promise<Blob> {
  const { width, height, rgba } = pixels;
  const image = new ImageData(new Uint8ClampedArray(rgba.buffer as ArrayBuffer, rgba.byteOffset, rgba.byteLength), width, height);
  if (typeof OffscreenCanvas !== 'undefined') {
    const canvas = new OffscreenCanvas(width, height);
    const context = canvas.getContext('2d');
    if (!context) throw new Error('This browser cannot encode a PNG here (no 2D canvas).');
    context.putImageData(image, 0, 0);
    return canvas.convertToBlob({ type: 'image/png' });
  }
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  const context = canvas.getContext('2d');
  if (!context) throw new Error('This browser cannot encode a PNG here (no 2D canvas).');
  context.putImageData(image, 0, 0);
  return new Promise((resolve, reject) => canvas.toBlob((blob) => (blob ? resolve(blob) : reject(new Error('The PNG could not be encoded.'))), 'image/png'));
}

/** The current view as a PNG of the requested size and background (see renderViewPixels); rejects with a message for sizes out of range. */
export async function renderViewToPng(viewport: Viewport, options: PngExportOptions): Promise<Blob> {
  return encodePng(renderViewPixels(viewport, options));
}
