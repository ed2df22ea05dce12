import { Vector3, type WebGLRenderer, type WebGLRenderTarget } from 'three';
import type { WispId } from '../model/HairStyle';
import type { StrandPrimitive } from '../render/hair/StrandGeometry';
import { frameTexel } from '../render/hair/frameSlivers';
import type { RenderSettings } from '../render/StudioScene';
import { encodePng, renderViewPixels } from '../render/exportPng';
import type { PngBackground } from '../io/pngExport';
import type { Studio } from '../app/Studio';
import type { CameraViewName } from '../render/cameraViews';
import { hairSilhouette, strandRise } from './hairMeasures';

/** The wisp id synthetic test strands are shown under. */
const TEST_WISP = '__test' as WispId;

/** Renderer probes for the browser tests: synthetic strands, read-backs, counters. */
export interface RenderTestHandle {
  /** Replaces all hair with these strands (xyz per point), drawn like any wisp. */
  showStrands(positions: number[], pointsPerStrand: number, strandWidth: number, colour: string): void;
  setRender(changes: Partial<RenderSettings>): void;
  /** Puts the camera at `position` looking at `target` (anywhere: the orbit's limits are lifted). */
  setCamera(position: [number, number, number], target: [number, number, number]): void;
  /** Drawing-buffer pixel (origin bottom left) where a world point appears. */
  project(point: [number, number, number]): [number, number];
  /** Linear RGBA of the scene (before output) at a drawing-buffer pixel, averaged over a square of `radius`. */
  scenePixel(x: number, y: number, radius?: number): [number, number, number, number];
  /** The unit vector toward the key light. */
  lightDirection(): [number, number, number];
  /** The key light's and the ambient's linear colours. */
  lightColours(): { light: [number, number, number]; ambient: [number, number, number] };
  /** The screen rectangle the post filters work in this frame (drawing-buffer pixels, origin bottom left). */
  hairRect(): { x: number; y: number; width: number; height: number } | null;
  /** What the opacity maps hold where a world point falls: its light depth, the layers' placement and the 16 values. */
  shadowLayersAt(point: [number, number, number]): { depth: number; first: number; spacing: number; layers: number[] };
  /** How often the opacity shadow maps were built. */
  shadowRebuilds(): number;
  /** The 16 layer maps of both builds, compared: the largest difference and the largest value. */
  compareShadowBuilds(): { maxDifference: number; maxValue: number };
  /** The opacity volume the shaders sample against the 16 layers it is copied from: the largest difference and the largest value. */
  compareShadowVolume(): { maxDifference: number; maxValue: number };
  /**
   * Every point's frame worked out at once, then the target cleared and only
   * `ranges` (point indices [from, to)) worked out again: the texels that
   * differ from the first inside the ranges' points, the texels written
   * outside them (but for the point paired with each end), and those written.
   */
  checkFrameRanges(ranges: readonly { from: number; to: number }[]): { wrongInside: number; writtenOutside: number; written: number };
  /** Bytes uploaded to the strand texture since the last call. */
  takeUploadedBytes(): number;
  /** Hair GPU bytes per strand point. */
  gpuBytesPerPoint(): number;
  /** How strands are drawn: 'auto' picks lines when every strand is under a pixel wide; tests can insist. */
  setPrimitive(choice: 'auto' | StrandPrimitive): void;
  /** How the last frame drew the strands. */
  primitive(): StrandPrimitive;
  /** Mean linear RGBA of the scene (before output) over a drawing-buffer rectangle. */
  sceneMean(rect: { x: number; y: number; width: number; height: number }): [number, number, number, number];
  /** Whether the GL context is lost now, and how many times it was restored. */
  context(): { lost: boolean; restores: number };
  /** How often the head, the hair and the handles were drawn since start (a frame that changes only handles draws no hair). */
  layerDraws(): { head: number; hair: number; overlay: number };
  /** Draws the next frame whole, whatever it would keep. */
  redrawFull(): void;
  /**
   * Exports the view as a PNG (renderViewToPng's two steps) and decodes it
   * again: its size from the IHDR chunk, its length, alpha at the top-left
   * pixel and at the centre, and how the export drew the strands.
   * `extra.withData` adds the file itself, base64 (keep such exports small);
   * `extra.tileLimit` draws it in tiles of at most that many scene pixels a side.
   */
  exportPng(width: number, height: number, background: PngBackground, extra?: { withData?: boolean; tileLimit?: number }): Promise<PngExportProbe>;
  /**
   * Read-only: the silhouette of the strands the renderer holds from a named view's fixed camera (not the
   * view shown), `size`² pixels, rows from the top, 1 where hair is in front of the head, closed by `close` px.
   */
  hairSilhouette(view: CameraViewName, size: number, close: number): { mask: number[]; pixels: number };
  /** Read-only: strands the renderer holds, and how many rise more than `rise` m above their root. */
  strandRise(rise: number): { strands: number; rising: number };
}

export interface PngExportProbe {
  width: number;
  height: number;
  bytes: number;
  cornerAlpha: number;
  centreAlpha: number;
  pngSignature: boolean;
  primitive: StrandPrimitive;
  base64?: string;
}

const PNG_SIGNATURE = [137, 80, 78, 71, 13, 10, 26, 10];

async function probePng(blob: Blob, primitive: StrandPrimitive, withData: boolean): Promise<PngExportProbe> {
  const bytes = new Uint8Array(await blob.arrayBuffer());
  const pngSignature = PNG_SIGNATURE.every((b, i) => bytes[i] === b);
  // The first chunk is IHDR: length, type, then width and height, big-endian.
  const header = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const width = header.getUint32(16);
  const height = header.getUint32(20);
  const bitmap = await createImageBitmap(blob, { premultiplyAlpha: 'none', colorSpaceConversion: 'none' });
  if (bitmap.width !== width || bitmap.height !== height) throw new Error(`IHDR says ${width}x${height}, the decoded picture is ${bitmap.width}x${bitmap.height}`);
  const canvas = new OffscreenCanvas(width, height);
  const context = canvas.getContext('2d')!;
  context.drawImage(bitmap, 0, 0);
  bitmap.close();
  const alphaAt = (x: number, y: number): number => context.getImageData(x, y, 1, 1).data[3]!;
  const probe: PngExportProbe = { width, height, bytes: bytes.length, cornerAlpha: alphaAt(0, 0), centreAlpha: alphaAt(width >> 1, height >> 1), pngSignature, primitive };
  if (withData) {
    let text = '';
    for (let i = 0; i < bytes.length; i += 0x8000) text += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
    probe.base64 = btoa(text);
  }
  return probe;
}

function readFloats(renderer: WebGLRenderer, target: WebGLRenderTarget, attachment: number, x: number, y: number, width: number, height: number): Float32Array {
  const gl = renderer.getContext() as WebGL2RenderingContext;
  const out = new Float32Array(width * height * 4);
  renderer.setRenderTarget(target);
  if (target.textures.length > 1) gl.readBuffer(gl.COLOR_ATTACHMENT0 + attachment);
  gl.readPixels(x, y, width, height, gl.RGBA, gl.FLOAT, out);
  if (target.textures.length > 1) gl.readBuffer(gl.COLOR_ATTACHMENT0);
  renderer.setRenderTarget(null);
  return out;
}

export function renderTestHandle(need: () => Studio): RenderTestHandle {
  return {
    showStrands(positions, pointsPerStrand, strandWidth, colour) {
      const s = need();
      for (const wisp of s.store.current.wisps) s.scene.hair.setWisp(wisp.id, null);
      const data = Float32Array.from(positions);
      s.scene.hair.setWisp(TEST_WISP, { positions: data, strandCount: data.length / 3 / pointsPerStrand, pointsPerStrand });
      s.scene.hair.setStrandWidth(strandWidth);
      s.scene.hair.setColour(colour);
      s.viewport.frames.request();
    },
    setRender(changes) {
      need().scene.apply(changes);
    },
    setCamera(position, target) {
      const v = need().viewport;
      v.controls.maxTargetRadius = Infinity;
      v.controls.maxDistance = Infinity;
      v.controls.target.set(...target);
      v.camera.position.set(...position);
      v.controls.update();
      v.frames.request();
    },
    project(point) {
      const v = need().viewport;
      v.camera.updateMatrixWorld();
      const p = new Vector3(...point).project(v.camera);
      const width = v.renderer.domElement.width;
      const height = v.renderer.domElement.height;
      return [((p.x + 1) / 2) * width, ((p.y + 1) / 2) * height];
    },
    scenePixel(x, y, radius = 0) {
      const v = need().viewport;
      const target = v.pipeline.sceneTarget;
      if (!target) throw new Error('no frame drawn yet');
      const size = 2 * radius + 1;
      const data = readFloats(v.renderer, target, 0, Math.round(x) - radius, Math.round(y) - radius, size, size);
      const sum = [0, 0, 0, 0];
      for (let i = 0; i < data.length; i++) sum[i % 4]! += data[i]!;
      const n = size * size;
      return [sum[0]! / n, sum[1]! / n, sum[2]! / n, sum[3]! / n];
    },
    setPrimitive(choice) {
      need().scene.primitiveChoice = choice;
      need().viewport.frames.request();
    },
    primitive() {
      return need().scene.hair.primitive;
    },
    sceneMean(rect) {
      const v = need().viewport;
      const target = v.pipeline.sceneTarget;
      if (!target) throw new Error('no frame drawn yet');
      const data = readFloats(v.renderer, target, 0, rect.x, rect.y, rect.width, rect.height);
      const sum = [0, 0, 0, 0];
      for (let i = 0; i < data.length; i++) sum[i % 4]! += data[i]!;
      const n = rect.width * rect.height;
      return [sum[0]! / n, sum[1]! / n, sum[2]! / n, sum[3]! / n];
    },
    lightDirection() {
      const d = need().scene.lighting.direction;
      return [d.x, d.y, d.z];
    },
    lightColours() {
      const u = need().scene.lighting.uniforms;
      return { light: [u.uLightColour.value.r, u.uLightColour.value.g, u.uLightColour.value.b], ambient: [u.uAmbient.value.r, u.uAmbient.value.g, u.uAmbient.value.b] };
    },
    hairRect() {
      return need().viewport.hairRect();
    },
    shadowRebuilds() {
      return need().scene.shadows.rebuilds;
    },
    shadowLayersAt(point) {
      const s = need();
      const maps = s.scene.shadows;
      const p = new Vector3(...point).applyMatrix4(maps.uniforms.uLightViewProjection.value);
      const x = Math.min(maps.size - 1, Math.max(0, Math.floor((p.x * 0.5 + 0.5) * maps.size)));
      const y = Math.min(maps.size - 1, Math.max(0, Math.floor((p.y * 0.5 + 0.5) * maps.size)));
      const layers: number[] = [];
      for (let group = 0; group < 4; group++) {
        const { target, attachment } = maps.layerTarget(group);
        layers.push(...readFloats(s.viewport.renderer, target, attachment, x, y, 1, 1));
      }
      const l = maps.uniforms.uLayers.value;
      return { depth: p.z * 0.5 + 0.5, first: l.x, spacing: l.y, layers };
    },
    checkFrameRanges(ranges) {
      const s = need();
      const renderer = s.viewport.renderer;
      const gl = renderer.getContext() as WebGL2RenderingContext;
      const frames = s.scene.hair.frames;
      const target = frames.renderTarget;
      const read = (): Uint32Array => {
        const out = new Uint32Array(target.width * target.height * 4);
        renderer.setRenderTarget(target);
        gl.readPixels(0, 0, target.width, target.height, gl.RGBA_INTEGER, gl.UNSIGNED_INT, out);
        renderer.setRenderTarget(null);
        return out;
      };
      frames.update(renderer);
      const all = read();
      renderer.setRenderTarget(target);
      gl.clearBufferuiv(gl.COLOR, 0, new Uint32Array(4));
      renderer.setRenderTarget(null);
      frames.update(renderer, ranges);
      const some = read();
      const width = target.width;
      const wanted = new Uint8Array(target.width * target.height);
      for (const { from, to } of ranges) {
        for (let i = from - (from & 1); i < to + (to & 1); i++) wanted[frameTexel(i, width)] = 1;
      }
      let wrongInside = 0;
      let writtenOutside = 0;
      let written = 0;
      for (let t = 0; t < wanted.length; t++) {
        const value = some[t * 4]!;
        if (value !== 0) written++;
        if (wanted[t]) wrongInside += value === all[t * 4] ? 0 : 1;
        else if (value !== 0) writtenOutside++;
      }
      frames.update(renderer);
      return { wrongInside, writtenOutside, written };
    },
    compareShadowVolume() {
      const s = need();
      const maps = s.scene.shadows;
      const renderer = s.viewport.renderer;
      const gl = renderer.getContext() as WebGL2RenderingContext;
      const size = maps.size;
      s.scene.rebuildShadows(renderer);
      let maxDifference = 0;
      let maxValue = 0;
      for (let group = 0; group < 4; group++) {
        const { target, attachment } = maps.layerTarget(group);
        const layers = readFloats(renderer, target, attachment, 0, 0, size, size);
        for (let channel = 0; channel < 4; channel++) {
          const slice = new Float32Array(size * size * 4);
          renderer.setRenderTarget(maps.volumeTarget, group * 4 + channel);
          gl.readPixels(0, 0, size, size, gl.RGBA, gl.FLOAT, slice);
          renderer.setRenderTarget(null);
          for (let i = 0; i < size * size; i++) {
            maxValue = Math.max(maxValue, layers[i * 4 + channel]!);
            maxDifference = Math.max(maxDifference, Math.abs(slice[i * 4]! - layers[i * 4 + channel]!));
          }
        }
      }
      return { maxDifference, maxValue };
    },
    compareShadowBuilds() {
      const s = need();
      const maps = s.scene.shadows;
      const renderer = s.viewport.renderer;
      const size = maps.size;
      const read = (): Float32Array[] =>
        [0, 1, 2, 3].map((group) => {
          const { target, attachment } = maps.layerTarget(group);
          return readFloats(renderer, target, attachment, 0, 0, size, size);
        });
      const previous = maps.build;
      s.scene.apply({ build: 'mrt' });
      s.scene.rebuildShadows(renderer);
      const mrt = read();
      s.scene.apply({ build: 'four-pass' });
      s.scene.rebuildShadows(renderer);
      const passes = read();
      s.scene.apply({ build: previous });
      let maxDifference = 0;
      let maxValue = 0;
      for (let g = 0; g < 4; g++) {
        const a = mrt[g]!;
        const b = passes[g]!;
        for (let i = 0; i < a.length; i++) {
          maxDifference = Math.max(maxDifference, Math.abs(a[i]! - b[i]!));
          maxValue = Math.max(maxValue, a[i]!);
        }
      }
      return { maxDifference, maxValue };
    },
    takeUploadedBytes() {
      return need().scene.hair.takeUploadedBytes();
    },
    gpuBytesPerPoint() {
      return need().scene.hairMemory().perPoint;
    },
    context() {
      const v = need().viewport;
      return { lost: v.lost, restores: v.restores };
    },
    layerDraws() {
      return need().viewport.layerDraws;
    },
    redrawFull() {
      need().viewport.frames.requestFull();
    },
    hairSilhouette: (view, size, close) => hairSilhouette(need(), view, size, close),
    strandRise: (rise) => strandRise(need(), rise),
    async exportPng(width, height, background, extra = {}) {
      const { withData = false, tileLimit } = extra;
      const s = need();
      const pixels = renderViewPixels(s.viewport, { width, height, background, ...(tileLimit ? { tileLimit } : {}) });
      // Read before the screen's next frame picks its own.
      const primitive = s.scene.hair.primitive;
      return probePng(await encodePng(pixels), primitive, withData);
    },
  };
}
