import { Raycaster, Vector2, Vector3, type PerspectiveCamera } from 'three';
import type { Vec3 } from '../model/HairStyle';

/** Where a pointer is over the view: CSS pixels from the canvas's top left, and its modifier keys. */
export interface PointerInfo {
  readonly x: number;
  readonly y: number;
  readonly shift: boolean;
  readonly alt: boolean;
  readonly mod: boolean;
  /** 0..1: how hard a pen presses (1 for a mouse or a finger, which report no pressure worth reading). */
  readonly pressure?: number;
}

/** Between the head's space and the canvas's CSS pixels. */
export class ScreenSpace {
  private readonly v = new Vector3();
  private readonly raycaster = new Raycaster();

  constructor(
    readonly camera: PerspectiveCamera,
    private readonly canvas: HTMLElement,
  ) {}

  get width(): number {
    return Math.max(1, this.canvas.clientWidth);
  }

  get height(): number {
    return Math.max(1, this.canvas.clientHeight);
  }

  /** CSS pixels of a head-space point; `depth` is its distance from the camera. */
  project(p: Vec3): { x: number; y: number; depth: number; inFront: boolean } {
    this.camera.updateMatrixWorld();
    this.v.set(p[0], p[1], p[2]);
    const depth = this.v.distanceTo(this.camera.position);
    this.v.project(this.camera);
    return { x: ((this.v.x + 1) / 2) * this.width, y: ((1 - this.v.y) / 2) * this.height, depth, inFront: this.v.z < 1 };
  }

  /** Normalised device coordinates of a CSS pixel. */
  ndc(x: number, y: number): Vector2 {
    return new Vector2((x / this.width) * 2 - 1, 1 - (y / this.height) * 2);
  }

  /** The camera ray through a CSS pixel. */
  ray(x: number, y: number): { origin: Vector3; direction: Vector3 } {
    this.camera.updateMatrixWorld();
    this.raycaster.setFromCamera(this.ndc(x, y), this.camera);
    return { origin: this.raycaster.ray.origin.clone(), direction: this.raycaster.ray.direction.clone() };
  }
}

/** Distance in pixels from (x, y) to the segment a–b. */
export function distanceToSegment(x: number, y: number, a: { x: number; y: number }, b: { x: number; y: number }): number {
  const dx = b.x - a.x;
  const dy = b.y - a.y;
  const length2 = dx * dx + dy * dy;
  const t = length2 > 0 ? Math.min(1, Math.max(0, ((x - a.x) * dx + (y - a.y) * dy) / length2)) : 0;
  return Math.hypot(x - (a.x + t * dx), y - (a.y + t * dy));
}
