import {
  BufferAttribute,
  BufferGeometry,
  GLSL3,
  HalfFloatType,
  LinearFilter,
  Mesh,
  OrthographicCamera,
  RawShaderMaterial,
  Scene,
  Vector2,
  Vector4,
  WebGLRenderTarget,
  type Camera,
  type Texture,
  type WebGLRenderer,
} from 'three';
import fullscreenVertex from '../../../shaders/post/fullscreen.vert?raw';
import outputFragment from '../../../shaders/post/output.frag?raw';
import type { PassTimer } from '../PassTimer';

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

function fullscreenTriangle(): BufferGeometry {
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new BufferAttribute(new Float32Array([-1, -1, 0, 3, -1, 0, -1, 3, 0]), 3));
  return geometry;
}

/**
 * Renders a frame: the scene in linear light into a half-float target (twice
 * the size for supersampling, multisampled for MSAA), then tone mapping and
 * sRGB encoding to the canvas through the chosen filter. The paper's post
 * filters and FXAA run only inside the rectangle around the hair (a scissor),
 * since skin and background have no hair-fine detail to smooth.
 */
export class FramePipeline {
  mode: AntiAliasing = 'gaussian';
  private scene: WebGLRenderTarget | null = null;
  private sceneKey = '';
  private readonly quadScene = new Scene();
  private readonly quad: Mesh;
  private readonly quadCamera = new OrthographicCamera(-1, 1, 1, -1, 0, 1);
  private readonly outputs = new Map<string, RawShaderMaterial>();
  private readonly size = new Vector2();
  private readonly scissor = new Vector4();

  constructor() {
    this.quad = new Mesh(fullscreenTriangle());
    this.quad.frustumCulled = false;
    this.quadScene.add(this.quad);
  }

  /** The frame's scene texture (linear, before output): tests read it back. */
  get sceneTarget(): WebGLRenderTarget | null {
    return this.scene;
  }

  /** Draws `scene` from `camera` to the canvas; `hairRect` bounds the hair on screen (null: no hair). */
  render(renderer: WebGLRenderer, scene: Scene, camera: Camera, hairRect: PixelRect | null, timer?: PassTimer): void {
    const run = (name: string, pass: () => void): void => (timer ? timer.time(name, pass) : pass());
    let source: Texture | null = null;
    run('scene', () => {
      source = this.renderScene(renderer, scene, camera);
    });
    run('output', () => this.renderOutput(renderer, source!, hairRect));
  }

  private renderScene(renderer: WebGLRenderer, scene: Scene, camera: Camera): Texture {
    renderer.getDrawingBufferSize(this.size);
    const width = Math.max(1, this.size.x);
    const height = Math.max(1, this.size.y);
    const factor = this.mode === 'ssaa2' || this.mode === 'ssaa2-gaussian' ? 2 : 1;
    const target = this.sceneTargetFor(width * factor, height * factor, this.mode === 'msaa4' ? 4 : 0);

    renderer.setRenderTarget(target);
    renderer.render(scene, camera);
    renderer.setRenderTarget(null);
    return target.texture;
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
    this.scene?.dispose();
    for (const material of this.outputs.values()) material.dispose();
    this.quad.geometry.dispose();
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
    this.pass(renderer, material, source, rect, into);
  }

  private pass(renderer: WebGLRenderer, material: RawShaderMaterial, source: Texture, rect: PixelRect | null, into: WebGLRenderTarget | null = null): void {
    if (material.uniforms.uScene) material.uniforms.uScene.value = source;
    this.quad.material = material;
    renderer.setRenderTarget(into);
    const autoClear = renderer.autoClear;
    renderer.autoClear = false;
    if (rect) {
      // Scissor rectangles are in CSS pixels for the canvas in three.js.
      const ratio = into ? 1 : renderer.getPixelRatio();
      this.scissor.set(rect.x / ratio, rect.y / ratio, rect.width / ratio, rect.height / ratio);
      renderer.setScissor(this.scissor);
      renderer.setScissorTest(true);
    }
    renderer.render(this.quadScene, this.quadCamera);
    if (rect) renderer.setScissorTest(false);
    renderer.autoClear = autoClear;
  }

  private sceneTargetFor(width: number, height: number, samples: number): WebGLRenderTarget {
    const key = `${width}x${height}x${samples}`;
    if (!this.scene || this.sceneKey !== key) {
      this.scene?.dispose();
      this.scene = new WebGLRenderTarget(width, height, {
        type: HalfFloatType,
        samples,
        depthBuffer: true,
        minFilter: LinearFilter,
        magFilter: LinearFilter,
      });
      this.sceneKey = key;
    }
    return this.scene;
  }


}
