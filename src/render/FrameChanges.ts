import { Matrix4, type Camera } from 'three';

/**
 * How much of a frame is drawn again: the editor's handles alone over the
 * kept head and hair, the head's layer with them (its colours changed: the
 * selection and ownership marks, the scalp tint), or everything.
 */
export type FrameRedraw = 'overlay' | 'head' | 'all';

/**
 * What the picture under the handles is drawn from besides the camera and
 * the size: counters that only ever grow, so any change shows as a new value.
 */
export interface FrameRevisions {
  /** The hair, its look, the light, the render settings: a change draws everything again. */
  scene(): number;
  /** The head's colours: a change draws the head's layer again (the hair's is kept). */
  head(): number;
}

/**
 * Remembers what the last frame was drawn from and tells the next one how
 * much of it still holds. Handles, the brush ring and the gizmo are not
 * among the inputs: they are drawn every frame, over the kept layers.
 */
export class FrameChanges {
  private readonly world = new Matrix4();
  private readonly projection = new Matrix4();
  private width = 0;
  private height = 0;
  private scene = 0;
  private head = 0;
  private known = false;

  /**
   * What this frame draws (`full`: everything, whatever changed), from the
   * camera (its matrices as they are now), the drawing buffer's size in
   * pixels and the revisions; remembers them for the next.
   */
  settle(full: boolean, camera: Camera, width: number, height: number, revisions: FrameRevisions): FrameRedraw {
    const scene = revisions.scene();
    const head = revisions.head();
    let redraw: FrameRedraw = 'overlay';
    const moved = !camera.matrixWorld.equals(this.world) || !camera.projectionMatrix.equals(this.projection);
    if (full || !this.known || moved || width !== this.width || height !== this.height || scene !== this.scene) redraw = 'all';
    else if (head !== this.head) redraw = 'head';
    this.world.copy(camera.matrixWorld);
    this.projection.copy(camera.projectionMatrix);
    this.width = width;
    this.height = height;
    this.scene = scene;
    this.head = head;
    this.known = true;
    return redraw;
  }

  /** The kept layers are gone (the GL context was lost): the next frame draws everything. */
  forget(): void {
    this.known = false;
  }
}
