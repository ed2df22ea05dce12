import type { PerspectiveCamera } from 'three';
import type { BrushRadiusUnit } from '../model/ops/brushes/brushSize';

/** The brush's size settings (EditorState has them). */
export interface BrushSize {
  readonly brushRadiusUnit: BrushRadiusUnit;
  /** CSS px, in `view` units. */
  readonly brushPixels: number;
  /** m, in `scene` units. */
  readonly brushRadius: number;
}

/** The camera and the view's height in CSS px (ScreenSpace has both). */
export interface BrushView {
  readonly camera: PerspectiveCamera;
  readonly height: number;
}

/** CSS px a metre spans one metre from the camera (a length l at distance d spans l × focal / d px). */
export function focalPixels(view: BrushView): number {
  return view.height / 2 / Math.tan((view.camera.fov * Math.PI) / 360);
}

/** m the brush's radius spans on something `distance` m from the camera. */
export function brushRadiusAt(size: BrushSize, view: BrushView, distance: number): number {
  if (size.brushRadiusUnit === 'scene') return size.brushRadius;
  return (size.brushPixels * Math.max(distance, 1e-6)) / focalPixels(view);
}

/** CSS px the brush's radius spans on screen, by distance (m) from the camera: worked out once for a pointer move's many samples. */
export function brushPixelsAt(size: BrushSize, view: BrushView): (distance: number) => number {
  if (size.brushRadiusUnit === 'view') {
    const pixels = size.brushPixels;
    return () => pixels;
  }
  const across = size.brushRadius * focalPixels(view);
  return (distance) => across / Math.max(distance, 1e-6);
}

