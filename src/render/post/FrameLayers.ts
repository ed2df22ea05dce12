import { Color, DepthTexture, GLSL3, LinearFilter, NoBlending, RawShaderMaterial, WebGLRenderTarget, type Camera, type Object3D, type Scene, type Texture, type WebGLRenderer } from 'three';
import fullscreenVertex from '../../../shaders/post/fullscreen.vert?raw';
import layersFragment from '../../../shaders/post/layers.frag?raw';
import { frameTargetType } from '../colourTargets';
import type { FrameRedraw } from '../FrameChanges';
import { FullscreenQuad } from './FullscreenQuad';

/** What a frame is made of. */
export interface FrameParts {
  /** Everything: the background, the head, and (left out of the head's layer) the hair and the handles. */
  readonly scene: Scene;
  /** The hair's objects, a child of `scene`. */
  readonly hair: Object3D;
  /** The editor's handles, children of `scene`: drawn last, over everything. */
  readonly overlay: readonly Object3D[];
}

/** How often each layer was drawn (tests check that a brush ring's move draws no hair). */
export interface LayerDraws {
  head: number;
  hair: number;
  overlay: number;
}

const savedClear = new Color();
/** Which handles were shown while the head's layer hid them. */
const shown: boolean[] = [];

/**
 * A frame drawn as layers kept from one frame to the next, so that what
 * changes only the editor's handles (the brush ring following the pointer,
 * a selection, the gizmo) draws just the handles again over the kept
 * picture, and a change of the head's colours (selection marks) the head's
 * layer alone; the hair, which costs seconds a frame in software, is drawn
 * only when it, the camera, the light or the size changes.
 *  - head: the scene without hair and handles, over the background, with its depth;
 *  - hair: the strands alone over transparent black, tested against the head's
 *    depth (colour premultiplied by coverage, coverage in alpha);
 *  - frame: the hair laid over the head (layers.frag), then the handles,
 *    tested against the same depth, as they were when all was one pass.
 * The three share one depth texture, the head's: neither hair nor handles write depth.
 * Multisampled targets cannot share one, so MSAA frames are drawn in one pass (FramePipeline).
 */
export class FrameLayers {
  private head: WebGLRenderTarget | null = null;
  private hair: WebGLRenderTarget | null = null;
  private frame: WebGLRenderTarget | null = null;
  private depth: DepthTexture | null = null;
  private key = '';
  private readonly quad = new FullscreenQuad();
  private readonly laying = new RawShaderMaterial({
    glslVersion: GLSL3,
    vertexShader: fullscreenVertex,
    fragmentShader: layersFragment,
    uniforms: { uHead: { value: null }, uHair: { value: null } },
    depthTest: false,
    depthWrite: false,
    blending: NoBlending,
  });
  readonly drawn: LayerDraws = { head: 0, hair: 0, overlay: 0 };

  /** The frame's target (the hair over the head, with the handles), once one is drawn. */
  get target(): WebGLRenderTarget | null {
    return this.frame;
  }

  /**
   * Draws what `redraw` says (everything when the targets are new: a first
   * frame, a new size) at `width` x `height` pixels; `run` times each pass.
   * Returns the frame's texture, linear, for the output pass.
   */
  render(renderer: WebGLRenderer, parts: FrameParts, camera: Camera, width: number, height: number, redraw: FrameRedraw, run: (name: string, pass: () => void) => void): Texture {
    if (this.resize(renderer, width, height)) redraw = 'all';
    const head = this.head!;
    const hair = this.hair!;
    const frame = this.frame!;
    if (redraw !== 'overlay') run('head', () => this.drawHead(renderer, parts, camera, head));
    if (redraw === 'all') run('hair', () => this.drawHair(renderer, parts, camera, hair));
    run('overlay', () => {
      this.laying.uniforms.uHead!.value = head.texture;
      this.laying.uniforms.uHair!.value = hair.texture;
      // Over the whole frame and nothing cleared: the head's depth stays for the handles.
      this.quad.draw(renderer, this.laying, frame);
      const autoClear = renderer.autoClear;
      renderer.autoClear = false;
      for (const handles of parts.overlay) if (handles.visible) renderer.render(handles, camera);
      renderer.autoClear = autoClear;
      renderer.setRenderTarget(null);
      this.drawn.overlay++;
    });
    return frame.texture;
  }

  /** Lets the targets go (the next frame makes them again and draws everything). */
  dispose(): void {
    for (const target of [this.head, this.hair, this.frame]) target?.dispose();
    this.depth?.dispose();
    this.head = this.hair = this.frame = null;
    this.depth = null;
    this.key = '';
  }

  /**
   * The GL context was lost and is back: the targets' GL objects went with
   * the old context, so they are dropped, not disposed (deleting an object
   * of a lost context is an INVALID_OPERATION), and made anew next frame.
   */
  forget(): void {
    this.head = this.hair = this.frame = null;
    this.depth = null;
    this.key = '';
  }

  /** Frees what is held, for good. */
  destroy(): void {
    this.dispose();
    this.laying.dispose();
    this.quad.dispose();
  }

  private drawHead(renderer: WebGLRenderer, parts: FrameParts, camera: Camera, into: WebGLRenderTarget): void {
    const hairShown = parts.hair.visible;
    parts.hair.visible = false;
    parts.overlay.forEach((handles, i) => {
      shown[i] = handles.visible;
      handles.visible = false;
    });
    const autoClear = renderer.autoClear;
    renderer.autoClear = true;
    renderer.setRenderTarget(into);
    try {
      renderer.render(parts.scene, camera);
    } finally {
      renderer.autoClear = autoClear;
      parts.hair.visible = hairShown;
      parts.overlay.forEach((handles, i) => (handles.visible = shown[i]!));
    }
    this.drawn.head++;
  }

  private drawHair(renderer: WebGLRenderer, parts: FrameParts, camera: Camera, into: WebGLRenderTarget): void {
    renderer.setRenderTarget(into);
    renderer.getClearColor(savedClear);
    const clearAlpha = renderer.getClearAlpha();
    renderer.setClearColor(0x000000, 0);
    // Colour only: the depth is the head's, drawn into the shared texture just before.
    renderer.clear(true, false, false);
    renderer.setClearColor(savedClear, clearAlpha);
    const autoClear = renderer.autoClear;
    renderer.autoClear = false;
    if (parts.hair.visible) renderer.render(parts.hair, camera);
    renderer.autoClear = autoClear;
    this.drawn.hair++;
  }

  /** Makes the targets for this size if they are not; whether it did. */
  private resize(renderer: WebGLRenderer, width: number, height: number): boolean {
    const key = `${width}x${height}`;
    if (this.key === key && this.frame) return false;
    this.dispose();
    const depth = new DepthTexture(width, height);
    const type = frameTargetType(renderer);
    const layer = (): WebGLRenderTarget =>
      new WebGLRenderTarget(width, height, { type, depthBuffer: true, depthTexture: depth, minFilter: LinearFilter, magFilter: LinearFilter });
    this.depth = depth;
    this.head = layer();
    this.hair = layer();
    this.frame = layer();
    this.key = key;
    return true;
  }
}
