import type { HeadMesh } from '../geometry/head/HeadMesh';
import { paintScalp, scalpTrianglesOf } from '../geometry/head/scalpPaint';
import { checkStyleOnHead } from '../model/checkStyleOnHead';
import type { HairStyle } from '../model/HairStyle';

/**
 * Where hair may grow on an imported head, as it is being painted: a mask
 * of the head's triangles (1: scalp), the paint brush's size and whether it
 * erases. Applying it is the app's (the head is built again with it); until
 * then the head's own scalp is unchanged.
 */
export class ScalpMask {
  private mask: Uint8Array;
  /** m. */
  radius = 0.012;
  erase = false;
  private readonly listeners = new Set<() => void>();

  constructor(private readonly head: HeadMesh) {
    this.mask = head.scalpMask.slice();
  }

  get painted(): Uint8Array {
    return this.mask;
  }

  /** Whether the painted scalp differs from the head's. */
  get changed(): boolean {
    const own = this.head.scalpMask;
    for (let t = 0; t < own.length; t++) if (own[t] !== this.mask[t]) return true;
    return false;
  }

  scalpTriangles(): number {
    return scalpTrianglesOf(this.mask).length;
  }

  /** Paints (or erases) under the brush at a head point, m. */
  paint(centre: readonly [number, number, number]): void {
    this.mask = paintScalp(this.head, this.mask, centre, this.radius, this.erase ? 0 : 1);
    this.tell();
  }

  /** Back to the head's own scalp. */
  discard(): void {
    this.mask = this.head.scalpMask.slice();
    this.tell();
  }

  /** Why `style` could not keep growing on the painted scalp, or null when it can. */
  problemWith(style: HairStyle): string | null {
    const painted: HeadMesh = { ...this.head, scalpMask: this.mask, scalpTriangles: scalpTrianglesOf(this.mask) };
    if (painted.scalpTriangles.length === 0) return 'The painted scalp is empty: paint where hair should grow.';
    const problem = checkStyleOnHead(style, painted);
    return problem ? `The style would not fit the painted scalp (${problem.message}). Paint back under its wisps, or delete them first.` : null;
  }

  /** Told after every change of the mask (the Head panel's count, the head's tint). */
  subscribe(listener: () => void): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  private tell(): void {
    for (const listener of this.listeners) listener();
  }
}
