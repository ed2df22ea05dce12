import { Raycaster, Vector2 } from 'three';
import type { HeadMesh } from '../geometry/head/HeadMesh';
import { paintScalp, scalpTrianglesOf } from '../geometry/head/scalpPaint';
import { checkStyleOnHead } from '../model/checkStyleOnHead';
import type { HairStyle } from '../model/HairStyle';
import type { Studio } from './Studio';

/**
 * Painting where hair grows on an imported head: while on, a drag over the
 * head adds scalp under a round brush (or, erasing, takes it away), shown
 * tinted; the styling tools leave the pointer alone meanwhile. The painted
 * scalp is a new mask; applying it is the caller's (the head is rebuilt).
 */
export class ScalpPainting {
  private mask: Uint8Array;
  private active = false;
  private painting: number | null = null;
  radius = 0.012;
  erase = false;
  /** Keeps the painted scalp (set by whoever shows the Head panel). */
  applyHere: () => Promise<boolean> = async () => false;
  /** Told after every brush stroke step (the panel's scalp count). */
  changed$: () => void = () => {};
  private readonly raycaster = new Raycaster();
  private readonly ndc = new Vector2();

  constructor(
    private readonly studio: Studio,
    private readonly head: HeadMesh,
  ) {
    this.mask = head.scalpMask.slice();
    const canvas = studio.viewport.renderer.domElement;
    // Capture on the document: before the editor's and the orbit's own handlers.
    document.addEventListener('pointerdown', (event) => {
      if (!this.active || event.target !== canvas || event.button !== 0) return;
      event.stopPropagation();
      event.preventDefault();
      this.painting = event.pointerId;
      canvas.setPointerCapture?.(event.pointerId);
      this.paintAt(event);
    }, { capture: true });
    document.addEventListener('pointermove', (event) => {
      if (!this.active || this.painting !== event.pointerId) return;
      event.stopPropagation();
      this.paintAt(event);
    }, { capture: true });
    const end = (event: PointerEvent): void => {
      if (this.painting !== event.pointerId) return;
      event.stopPropagation();
      this.painting = null;
    };
    document.addEventListener('pointerup', end, { capture: true });
    document.addEventListener('pointercancel', end, { capture: true });
  }

  get on(): boolean {
    return this.active;
  }

  /** Starts or stops painting (the painted scalp stays shown until applied or discarded). */
  set on(on: boolean) {
    this.active = on;
    this.studio.scene.headModel.setScalpPreview(on || this.changed ? this.mask : null);
    this.studio.viewport.frames.request();
  }

  /** Whether the painted scalp differs from the head's. */
  get changed(): boolean {
    const own = this.head.scalpMask;
    for (let t = 0; t < own.length; t++) if (own[t] !== this.mask[t]) return true;
    return false;
  }

  get painted(): Uint8Array {
    return this.mask;
  }

  scalpTriangles(): number {
    return scalpTrianglesOf(this.mask).length;
  }

  /** Paints at a head point (metres) as a drag would. */
  paint(centre: [number, number, number]): void {
    this.mask = paintScalp(this.head, this.mask, centre, this.radius, this.erase ? 0 : 1);
    this.studio.scene.headModel.setScalpPreview(this.mask);
    this.studio.viewport.frames.request();
    this.changed$();
  }

  /** Back to the head's own scalp. */
  discard(): void {
    this.mask = this.head.scalpMask.slice();
    this.on = this.active;
  }

  /** Why `style` could not keep growing on the painted scalp, or null when it can. */
  problemWith(style: HairStyle): string | null {
    const painted: HeadMesh = { ...this.head, scalpMask: this.mask, scalpTriangles: scalpTrianglesOf(this.mask) };
    if (painted.scalpTriangles.length === 0) return 'The painted scalp is empty: paint where hair should grow.';
    const problem = checkStyleOnHead(style, painted);
    return problem ? `The style would not fit the painted scalp (${problem.message}). Paint back under its wisps, or delete them first.` : null;
  }

  private paintAt(event: PointerEvent): void {
    const canvas = this.studio.viewport.renderer.domElement;
    const rect = canvas.getBoundingClientRect();
    this.ndc.set(((event.clientX - rect.left) / rect.width) * 2 - 1, -((event.clientY - rect.top) / rect.height) * 2 + 1);
    this.raycaster.setFromCamera(this.ndc, this.studio.viewport.camera);
    const hit = this.studio.editor.picker.pick(this.raycaster.ray.origin, this.raycaster.ray.direction);
    if (hit) this.paint([hit.point.x, hit.point.y, hit.point.z]);
  }
}
