import {
  GLSL3,
  LinearFilter,
  RawShaderMaterial,
  Vector2,
  WebGLRenderTarget,
  type Camera,
  type Texture,
  type WebGLRenderer,
} from 'three';
import fullscreenVertex from '../../../shaders/post/fullscreen.vert?raw';
import outputFragment from '../../../shaders/post/output.frag?raw';
import { frameTargetType } from '../colourTargets';
import type { FrameRedraw } from '../FrameChanges';
import type { PassTimer } from '../PassTimer';
import { FrameLayers, type FrameParts, type LayerDraws } from './FrameLayers';
import { FullscreenQuad } from './FullscreenQuad';

export type { FrameParts, LayerDraws };

/** The anti-aliasing the studio offers (the paper's post filters and supersampling, and today's). */
export type AntiAliasing = 'none' | 'box' | 'gaussian' | 'fxaa' | 'ssaa2' | 'ssaa2-gaussian' | 'msaa4';

export const ANTI_ALIASING: readonly AntiAliasing[] = ['none', 'box', 'gaussian', 'fxaa', 'ssaa2', 'ssaa2-gaussian', 'msaa4'];

/** A screen rectangle in drawing-buffer pixels (origin bottom left, as GL has it). */
export interface PixelRect {
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

const KERNEL = { tap: 0, box: 1, gaussian: 2, down2: 3, down2Gaussian: 4, fxaa: 5 } as const;

/** The parts of a width x height frame outside `rect` (up to four bands: below, above, left, right). */
export function bandsAround(rect: PixelRect, frame: { width: number; height: number }): PixelRect[] {
  const x0 = Math.max(0, Math.min(frame.width, rect.x));
  const y0 = Math.max(0, Math.min(frame.height, rect.y));
  const x1 = Math.max(x0, Math.min(frame.width, rect.x + rect.width));
  const y1 = Math.max(y0, Math.min(frame.height, rect.y + rect.height));
  const bands: PixelRect[] = [
    { x: 0, y: 0, width: frame.width, height: y0 },
    { x: 0, y: y1, width: frame.width, height: frame.height - y1 },
    { x: 0, y: y0, width: x0, height: y1 - y0 },
    { x: x1, y: y0, width: frame.width - x1, height: y1 - y0 },
  ];
  return bands.filter((band) => band.width > 0 && band.height > 0);
}

/**
 * Renders a frame: the scene in linear light into a half-float target (twice
 * the size for supersampling, multisampled for MSAA), then tone mapping and
 * sRGB encoding to the canvas through the chosen filter. The paper's post
 * filters and FXAA run only inside the rectangle around the hair (a scissor),
 * since skin and background have no hair-fine detail to smooth.
 * The scene is drawn in layers that are kept (FrameLayers): a frame that
 * changes only the editor's handles draws only those again, one that changes
 * the head's colours the head too. MSAA frames are one multisampled pass,
 * drawn whole every time (multisampled targets cannot share the head's depth).
 */
export class FramePipeline {
  mode: AntiAliasing = 'gaussian';
  /** The one multisampled target MSAA frames are drawn into whole. */
  private multisampled: WebGLRenderTarget | null = null;
  private multisampledKey = '';
  private readonly layers = new FrameLayers();
  private shown: WebGLRenderTarget | null = null;
  private readonly quad = new FullscreenQuad();
  private readonly outputs = new Map<string, RawShaderMaterial>();
  private readonly size = new Vector2();
  private readonly wholeFrames: LayerDraws = { head: 0, hair: 0, overlay: 0 };

  /** The frame's scene texture (linear, before output, handles included): tests read it back. */
  get sceneTarget(): WebGLRenderTarget | null {
    return this.shown;
  }

  /** How often the head, the hair and the handles were drawn since start. */
  get draws(): LayerDraws {
    const kept = this.layers.drawn;
    const whole = this.wholeFrames;
    return { head: kept.head + whole.head, hair: kept.hair + whole.hair, overlay: kept.overlay + whole.overlay };
  }

  /**
   * Draws the frame from `camera` to the canvas: of the scene, what `redraw`
   * says changed (more where the kept layers cannot serve: new targets,
   * MSAA), then the output pass. `hairRect` bounds the hair on screen (null: no hair).
   */
  render(renderer: WebGLRenderer, parts: FrameParts, camera: Camera, hairRect: PixelRect | null, redraw: FrameRedraw = 'all', timer?: PassTimer): void {
    const run = (name: string, pass: () => void): void => (timer ? timer.time(name, pass) : pass());
    renderer.getDrawingBufferSize(this.size);
    const width = Math.max(1, this.size.x);
    const height = Math.max(1, this.size.y);
    let source: Texture;
    if (this.mode === 'msaa4') {
      this.layers.dispose();
      const target = this.multisampledTargetFor(renderer, width, height);
      run('scene', () => {
        renderer.setRenderTarget(target);
        renderer.render(parts.scene, camera);
        renderer.setRenderTarget(null);
      });
      this.wholeFrames.head++;
      this.wholeFrames.hair++;
      this.wholeFrames.overlay++;
      this.shown = target;
      source = target.texture;
    } else {
      this.multisampled?.dispose();
      this.multisampled = null;
      const factor = this.mode === 'ssaa2' || this.mode === 'ssaa2-gaussian' ? 2 : 1;
      source = this.layers.render(renderer, parts, camera, width * factor, height * factor, redraw, run);
      this.shown = this.layers.target;
    }
    run('output', () => this.renderOutput(renderer, source, hairRect));
  }

  /** The kept layers are gone (the GL context was lost and is back): made and drawn anew on the next frame. */
  forgetLayers(): void {
    this.layers.forget();
  }

  private renderOutput(renderer: WebGLRenderer, source: Texture, hairRect: PixelRect | null): void {
    switch (this.mode) {
      case 'none':
      case 'msaa4':
        this.output(renderer, source, KERNEL.tap, null);
        return;
      case 'ssaa2':
        this.output(renderer, source, KERNEL.down2, null);
        return;
      case 'ssaa2-gaussian':
        this.output(renderer, source, KERNEL.down2Gaussian, null);
        return;
      case 'box':
      case 'gaussian':
      case 'fxaa':
        // The frame around the hair's rectangle goes to the screen as it is,
        // the rectangle through the filter, each pixel once.
        if (!hairRect) {
          this.output(renderer, source, KERNEL.tap, null);
          return;
        }
        for (const band of bandsAround(hairRect, source.image as { width: number; height: number })) this.output(renderer, source, KERNEL.tap, band);
        this.output(renderer, source, KERNEL[this.mode], hairRect);
        return;
    }
  }

  /**
   * An export's last step: `source`, a scene drawn at twice the size of
   * `into`, averaged 2x2 into it (RGBA8). The 2x2 box reads only its own
   * block, so tiles of one picture filtered apart meet without seams.
   * `alpha`: the scene was cleared to transparent; colour and coverage come
   * out as straight (un-premultiplied) RGBA, as PNG has them.
   */
  resolveExport(renderer: WebGLRenderer, source: Texture, into: WebGLRenderTarget, alpha: boolean): void {
    this.output(renderer, source, KERNEL.down2, null, into, alpha);
  }

  dispose(): void {
    this.multisampled?.dispose();
    this.layers.destroy();
    for (const material of this.outputs.values()) material.dispose();
    this.quad.dispose();
  }

  private output(renderer: WebGLRenderer, source: Texture, kernel: number, rect: PixelRect | null, into: WebGLRenderTarget | null = null, alpha = false): void {
    const key = `${kernel}${alpha ? ' alpha' : ''}`;
    let material = this.outputs.get(key);
    if (!material) {
      material = new RawShaderMaterial({
        glslVersion: GLSL3,
        vertexShader: fullscreenVertex,
        fragmentShader: outputFragment,
        defines: alpha ? { OUTPUT_KERNEL: kernel, OUTPUT_ALPHA: 1 } : { OUTPUT_KERNEL: kernel },
        uniforms: { uScene: { value: null }, uSourceTexel: { value: new Vector2() } },
        depthTest: false,
        depthWrite: false,
      });
      this.outputs.set(key, material);
    }
    const image = source.image as { width: number; height: number };
    (material.uniforms.uSourceTexel!.value as Vector2).set(1 / image.width, 1 / image.height);
    material.uniforms.uScene!.value = source;
    this.quad.draw(renderer, material, into, rect);
  }

  private multisampledTargetFor(renderer: WebGLRenderer, width: number, height: number): WebGLRenderTarget {
    const key = `${width}x${height}`;
    if (!this.multisampled || this.multisampledKey !== key) {
      this.multisampled?.dispose();
      this.multisampled = new WebGLRenderTarget(width, height, {
        type: frameTargetType(renderer),
        samples: 4,
        depthBuffer: true,
        minFilter: LinearFilter,
        magFilter: LinearFilter,
      });
      this.multisampledKey = key;
    }
    return this.multisampled;
  }
}
