import type { Studio } from '../../app/Studio';
import type { Vec3 } from '../../model/HairStyle';

/** A canvas pixel (CSS) over a scalp triangle, with its centroid (head space, m). */
interface ScalpPixel {
  readonly x: number;
  readonly y: number;
  readonly centroid: Vec3;
}

/**
 * A canvas pixel (CSS) over the scalp, facing the camera: the centroid of a
 * scalp triangle the picker finds there. `skip` passes over that many such
 * pixels first, for a second, different place to click.
 */
export function scalpPixel(studio: Studio, skip = 0): { x: number; y: number } {
  const pixel = scalpPixels(studio, skip + 1)[skip];
  if (!pixel) throw new Error('no scalp in view to click on');
  return { x: pixel.x, y: pixel.y };
}

/**
 * Of the scalp pixels in view, the one whose triangle lies farthest along
 * `toward` (head space): the middle of the hair rather than its edge, where
 * wisps are few.
 */
export function scalpPixelToward(studio: Studio, toward: Vec3): { x: number; y: number } {
  const along = (p: ScalpPixel): number => p.centroid[0] * toward[0] + p.centroid[1] * toward[1] + p.centroid[2] * toward[2];
  let best: ScalpPixel | null = null;
  for (const pixel of scalpPixels(studio, Infinity)) if (!best || along(pixel) > along(best)) best = pixel;
  if (!best) throw new Error('no scalp in view to brush on');
  return { x: best.x, y: best.y };
}

/** Up to `most` pixels over scalp triangles the picker finds there (every 97th scalp triangle is tried). */
function scalpPixels(studio: Studio, most: number): ScalpPixel[] {
  const { editor, head } = studio;
  const c = head.topology.centroids;
  const found: ScalpPixel[] = [];
  for (let k = 0; k < head.scalpTriangles.length && found.length < most; k += 97) {
    const t = head.scalpTriangles[k]!;
    const centroid: Vec3 = [c[t * 3]!, c[t * 3 + 1]!, c[t * 3 + 2]!];
    const p = editor.screen.project(centroid);
    if (!p.inFront || p.x < 0 || p.y < 0 || p.x > editor.screen.width || p.y > editor.screen.height) continue;
    const ndc = editor.screen.ndc(p.x, p.y);
    const hit = editor.picker.pickScalp(editor.screen.camera, ndc.x, ndc.y, { width: editor.screen.width, height: editor.screen.height }, 0);
    if (hit?.triangle === t) found.push({ x: p.x, y: p.y, centroid });
  }
  return found;
}

/** Sends a pointer event of the primary button to the canvas at a canvas pixel (CSS), as a mouse would. */
export function firePointer(studio: Studio, type: 'pointerdown' | 'pointermove' | 'pointerup', at: { x: number; y: number }, pointerId: number): void {
  const canvas = studio.viewport.renderer.domElement;
  const rect = canvas.getBoundingClientRect();
  canvas.dispatchEvent(
    new PointerEvent(type, {
      clientX: rect.left + at.x,
      clientY: rect.top + at.y,
      pointerId,
      pointerType: 'mouse',
      button: type === 'pointermove' ? -1 : 0,
      buttons: type === 'pointerup' ? 0 : 1,
      bubbles: true,
      cancelable: true,
      isPrimary: true,
    }),
  );
}
