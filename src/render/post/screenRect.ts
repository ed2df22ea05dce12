import { Vector3, type Box3, type Camera } from 'three';
import type { PixelRect } from './FramePipeline';

const corner = new Vector3();

/**
 * The drawing-buffer rectangle (origin bottom left) that `box` covers seen
 * from `camera`, padded by `pad` pixels and clipped to the buffer; null when
 * the box is empty or off screen. A box reaching behind the camera covers all.
 */
export function screenRect(box: Box3, camera: Camera, width: number, height: number, pad = 3): PixelRect | null {
  if (box.isEmpty()) return null;
  let minX = Infinity;
  let minY = Infinity;
  let maxX = -Infinity;
  let maxY = -Infinity;
  for (let i = 0; i < 8; i++) {
    corner.set(i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y, i & 4 ? box.max.z : box.min.z);
    corner.applyMatrix4(camera.matrixWorldInverse);
    if (corner.z >= 0) return { x: 0, y: 0, width, height };
    corner.applyMatrix4(camera.projectionMatrix);
    minX = Math.min(minX, corner.x);
    minY = Math.min(minY, corner.y);
    maxX = Math.max(maxX, corner.x);
    maxY = Math.max(maxY, corner.y);
  }
  const x0 = Math.max(0, Math.floor(((minX + 1) / 2) * width) - pad);
  const y0 = Math.max(0, Math.floor(((minY + 1) / 2) * height) - pad);
  const x1 = Math.min(width, Math.ceil(((maxX + 1) / 2) * width) + pad);
  const y1 = Math.min(height, Math.ceil(((maxY + 1) / 2) * height) + pad);
  if (x1 <= x0 || y1 <= y0) return null;
  return { x: x0, y: y0, width: x1 - x0, height: y1 - y0 };
}
