import { Color, Group, PerspectiveCamera, Scene, TOUCH, Vector2, WebGLRenderer, type Object3D } from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { CAMERA_VIEWS, ORBIT_TARGET, type CameraViewName } from './cameraViews';
import { FrameChanges, type FrameRevisions } from './FrameChanges';
import { FrameScheduler, type WorkTracker } from './FrameScheduler';
import { PassTimer } from './PassTimer';
import { FramePipeline, type FrameParts, type PixelRect } from './post/FramePipeline';

const MAX_PIXEL_RATIO = 2;
const BACKGROUND = new Color('#2a2c31');
const scratchSize = new Vector2();

/** userData flag of scene objects drawn on screen only (the editor's handles): exports leave them out. */
export const SCREEN_ONLY = 'screenOnly';

/** The size of a scene drawn off screen (an export's tile), pixels: ribbon widths and the lines-or-ribbons choice follow it. */
export interface OffscreenFrame {
  readonly width: number;
  readonly height: number;
}

/**
 * The canvas, its renderer, camera and orbit controls. It draws only when
 * asked: after a camera move, a resize or a scene change; and of the scene
 * only what changed since the last frame (FrameChanges): a change to the
 * editor's handles alone draws them over the kept head and hair.
 */
export class Viewport {
  readonly renderer: WebGLRenderer;
  readonly scene = new Scene();
  /** Where the hair's objects go: the layer drawn apart from the head's (FrameLayers). */
  readonly hair = new Group();
  readonly camera = new PerspectiveCamera(30, 1, 0.01, 10);
  readonly controls: OrbitControls;
  readonly frames: FrameScheduler;
  private readonly resizeObserver: ResizeObserver;

  constructor(
    private readonly container: HTMLElement,
    idle: WorkTracker,
  ) {
    // The frame is rendered off screen and anti-aliased by the pipeline, so
    // the canvas itself needs no multisampling.
    this.renderer = new WebGLRenderer({ antialias: false, powerPreference: 'high-performance' });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, MAX_PIXEL_RATIO));
    this.renderer.domElement.tabIndex = 0;
    this.renderer.domElement.setAttribute('aria-label', 'Head and hair view; drag to orbit, wheel to zoom');
    container.appendChild(this.renderer.domElement);
    this.timer = new PassTimer(this.renderer.getContext() as WebGL2RenderingContext);
    this.scene.background = BACKGROUND;
    this.hair.name = 'hair layer';
    this.scene.add(this.hair);

    this.frames = new FrameScheduler((full) => this.draw(full), idle);

    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.set(...ORBIT_TARGET);
    this.controls.cursor.set(...ORBIT_TARGET);
    // Keep the head in view: no flipping over the poles, no zooming inside
    // the head or out to a speck, panning only a hand's width off centre.
    this.controls.minDistance = 0.2;
    this.controls.maxDistance = 1.4;
    this.controls.minPolarAngle = 0.05;
    this.controls.maxPolarAngle = Math.PI * 0.8;
    this.controls.maxTargetRadius = 0.12;
    this.controls.enableDamping = false; // damping needs a frame loop; we draw on demand
    // The wheel zooms toward what is under the pointer (the part being groomed), not the middle of the view.
    this.controls.zoomToCursor = true;
    // On a touch screen one finger styles (or orbits off the hair); two orbit and pinch to zoom.
    this.controls.touches.TWO = TOUCH.DOLLY_ROTATE;
    this.controls.addEventListener('change', () => this.frames.request());
    this.setView('front');

    const canvas = this.renderer.domElement;
    canvas.addEventListener('webglcontextlost', this.onContextLost);
    canvas.addEventListener('webglcontextrestored', this.onContextRestored);

    this.resizeObserver = new ResizeObserver(() => this.resize());
    this.resizeObserver.observe(container);
    window.addEventListener('resize', this.onWindowResize);
    this.resize();
  }

  /**
   * Called before every frame is drawn (uploads, shadow maps, uniforms that
   * follow the drawing size); `offscreen` is given for a scene drawn at a
   * size of its own rather than the screen's (see prepareOffscreen).
   */
  readonly beforeDraw: Array<(renderer: WebGLRenderer, offscreen?: OffscreenFrame) => void> = [];
  readonly pipeline = new FramePipeline();
  readonly timer: PassTimer;
  /** Calls after every frame (the stats panel). */
  readonly afterDraw: Array<() => void> = [];
  /** Calls when the GL context is lost (the notice). */
  readonly contextLost: Array<() => void> = [];
  /**
   * Calls when the context is back, before the next frame: three.js has made
   * its own state again and re-uploads what it holds a CPU copy of (meshes,
   * data textures) on first use, but render targets come back empty, so
   * whatever we computed on the GPU must be computed again.
   */
  readonly contextRestored: Array<() => void> = [];
  /** Where the hair is on screen this frame, for the filters that work only there. */
  hairRect: () => PixelRect | null = () => null;
  /** What the picture under the handles is drawn from (the scene's counters); a frame whose revisions, camera and size are the last one's draws the handles alone. */
  revisions: FrameRevisions = { scene: () => 0, head: () => 0 };
  private readonly changes = new FrameChanges();
  private readonly overlay: Object3D[] = [];
  private readonly parts: FrameParts = { scene: this.scene, hair: this.hair, overlay: this.overlay };

  /** Draws a whole frame now, outside the scheduler (benchmarks). */
  drawNow(): void {
    if (this.lost) return;
    this.draw(true);
  }

  /** How often the head, the hair and the handles were drawn since start (tests: a brush ring's move draws no hair). */
  get layerDraws(): { head: number; hair: number; overlay: number } {
    return this.pipeline.draws;
  }

  /**
   * Readies the scene for drawing at `frame`'s size somewhere other than the
   * screen (an export), as a frame would: uploads, current shadow maps, all
   * the strands. The next screen frame sets the screen's sizes back.
   */
  prepareOffscreen(frame: OffscreenFrame): void {
    for (const hook of this.beforeDraw) hook(this.renderer, frame);
    this.camera.updateMatrixWorld();
  }

  /** Whether the GL context is lost (nothing is drawn until the browser restores it). */
  get lost(): boolean {
    return this.lostContext;
  }

  /** Contexts restored since start (tests wait for the next one). */
  get restores(): number {
    return this.restoreCount;
  }

  private lostContext = false;
  private restoreCount = 0;

  private readonly onContextLost = (event: Event): void => {
    // Without preventDefault the browser never restores the context (three.js
    // does the same; saying it here keeps it true whatever three does).
    event.preventDefault();
    this.lostContext = true;
    this.frames.suspend();
    for (const hook of this.contextLost) hook();
  };

  // Three's own listener, added when the renderer was made, has already run.
  private readonly onContextRestored = (): void => {
    this.lostContext = false;
    this.restoreCount++;
    this.timer.restore();
    // Render targets come back empty: nothing kept can be laid under the next frame's handles.
    this.pipeline.forgetLayers();
    this.changes.forget();
    for (const hook of this.contextRestored) hook();
    this.frames.resume();
  };

  private draw(full: boolean): void {
    for (const hook of this.beforeDraw) hook(this.renderer);
    this.camera.updateMatrixWorld();
    // The handles: children of the scene drawn on screen only.
    this.overlay.length = 0;
    for (const child of this.scene.children) if (child.userData[SCREEN_ONLY] === true) this.overlay.push(child);
    const size = this.renderer.getDrawingBufferSize(scratchSize);
    const redraw = this.changes.settle(full, this.camera, size.x, size.y, this.revisions);
    this.pipeline.render(this.renderer, this.parts, this.camera, this.hairRect(), redraw, this.timer);
    for (const hook of this.afterDraw) hook();
  }

  /** Puts the camera at a named view around the orbit target. */
  setView(name: CameraViewName): void {
    const offset = CAMERA_VIEWS[name];
    this.setCameraState({ target: ORBIT_TARGET, position: [ORBIT_TARGET[0] + offset[0], ORBIT_TARGET[1] + offset[1], ORBIT_TARGET[2] + offset[2]] });
  }

  /** Puts the camera where `state` says (a studio built again on another head keeps the view it had). */
  setCameraState(state: { readonly position: readonly [number, number, number]; readonly target: readonly [number, number, number] }): void {
    this.controls.target.set(...state.target);
    this.camera.position.set(...state.position);
    this.camera.up.set(0, 1, 0);
    this.controls.update();
    this.frames.request();
  }

  cameraState(): { position: [number, number, number]; target: [number, number, number] } {
    const p = this.camera.position;
    const t = this.controls.target;
    return { position: [p.x, p.y, p.z], target: [t.x, t.y, t.z] };
  }

  dispose(): void {
    this.resizeObserver.disconnect();
    this.renderer.domElement.removeEventListener('webglcontextlost', this.onContextLost);
    this.renderer.domElement.removeEventListener('webglcontextrestored', this.onContextRestored);
    window.removeEventListener('resize', this.onWindowResize);
    this.controls.dispose();
    this.pipeline.dispose();
    this.renderer.dispose();
    // The context itself goes now, not when the canvas is collected: a page has room for only a few.
    this.renderer.forceContextLoss();
    this.renderer.domElement.remove();
  }

  // Device pixel ratio changes (moving the window to another screen, zoom) arrive as window resizes.
  private readonly onWindowResize = (): void => this.resize();

  private resize(): void {
    const width = Math.max(1, this.container.clientWidth);
    const height = Math.max(1, this.container.clientHeight);
    const ratio = Math.min(window.devicePixelRatio || 1, MAX_PIXEL_RATIO);
    const size = this.renderer.getSize(scratchSize);
    if (size.x === width && size.y === height && this.renderer.getPixelRatio() === ratio) return;
    this.renderer.setPixelRatio(ratio);
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.frames.request();
  }
}
