import { PerspectiveCamera, Vector3 } from 'three';
import { CAMERA_VIEWS, ORBIT_TARGET, type CameraViewName } from '../render/cameraViews';
import type { Studio } from '../app/Studio';

/**
 * Read-only measures of the hair the renderer holds, for the browser tests
 * that compare a style made by hand with the preset it imitates
 * (e2e/gallery.spec.ts). Nothing here changes the document or the view.
 */

/** The studio's camera (30° field of view) at a named view, square, whatever the window's size. */
function viewCamera(view: CameraViewName): PerspectiveCamera {
  const camera = new PerspectiveCamera(30, 1, 0.01, 10);
  const o = CAMERA_VIEWS[view];
  camera.position.set(ORBIT_TARGET[0] + o[0], ORBIT_TARGET[1] + o[1], ORBIT_TARGET[2] + o[2]);
  camera.up.set(0, 1, 0);
  camera.lookAt(...ORBIT_TARGET);
  camera.updateMatrixWorld();
  camera.updateProjectionMatrix();
  return camera;
}

/** Every drawn wisp's generated points (xyz, m) and its points per strand. */
function* drawnStrands(studio: Studio): Generator<{ positions: Float32Array; strands: number; points: number }> {
  for (const wisp of studio.store.current.wisps) {
    const positions = studio.hair.wispPositions(wisp.id);
    const strands = studio.hair.strandCount(wisp.id);
    if (!positions || strands === 0) continue;
    yield { positions, strands, points: positions.length / 3 / strands };
  }
}

/**
 * The hair's silhouette from a named view as a `size` × `size` mask (1 hair,
 * 0 not; rows from the top): every generated strand segment projected with
 * the view's fixed camera and drawn one pixel wide where it is in front of
 * the head (the head's triangles in a depth buffer of the same size), then
 * closed (dilated and eroded by `close` pixels) so that the gaps between
 * strands of a reduced density do not count, only the outline.
 */
export function hairSilhouette(studio: Studio, view: CameraViewName, size: number, close: number): { mask: number[]; pixels: number } {
  const camera = viewCamera(view);
  const m = camera.matrixWorldInverse.clone().premultiply(camera.projectionMatrix);
  const v = new Vector3();
  /** Pixel x, y (top-left origin) and NDC depth of a point. */
  const project = (x: number, y: number, z: number, out: Float64Array, o: number): void => {
    v.set(x, y, z).applyMatrix4(m);
    out[o] = ((v.x + 1) / 2) * size;
    out[o + 1] = ((1 - v.y) / 2) * size;
    out[o + 2] = v.z;
  };
  const depth = headDepth(studio, size, project);
  const hair = new Uint8Array(size * size);
  const ends = new Float64Array(6);
  for (const { positions, strands, points } of drawnStrands(studio)) {
    for (let s = 0; s < strands; s++) {
      for (let k = 0; k + 1 < points; k++) {
        const o = (s * points + k) * 3;
        project(positions[o]!, positions[o + 1]!, positions[o + 2]!, ends, 0);
        project(positions[o + 3]!, positions[o + 4]!, positions[o + 5]!, ends, 3);
        drawSegment(hair, depth, size, ends);
      }
    }
  }
  const closed = erode(dilate(hair, size, close), size, close);
  let pixels = 0;
  for (const p of closed) pixels += p;
  return { mask: Array.from(closed), pixels };
}

/** Nearest depth of the head per pixel (NDC z; +Infinity where it is not). */
function headDepth(studio: Studio, size: number, project: (x: number, y: number, z: number, out: Float64Array, o: number) => void): Float64Array {
  const { positions, indices } = studio.head;
  const vertices = new Float64Array((positions.length / 3) * 3);
  for (let i = 0; i < positions.length / 3; i++) project(positions[i * 3]!, positions[i * 3 + 1]!, positions[i * 3 + 2]!, vertices, i * 3);
  const depth = new Float64Array(size * size).fill(Infinity);
  for (let t = 0; t < indices.length; t += 3) {
    const a = indices[t]! * 3;
    const b = indices[t + 1]! * 3;
    const c = indices[t + 2]! * 3;
    const [ax, ay, az, bx, by, bz, cx, cy, cz] = [vertices[a]!, vertices[a + 1]!, vertices[a + 2]!, vertices[b]!, vertices[b + 1]!, vertices[b + 2]!, vertices[c]!, vertices[c + 1]!, vertices[c + 2]!];
    const area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    if (area === 0) continue;
    const x0 = Math.max(0, Math.floor(Math.min(ax, bx, cx)));
    const x1 = Math.min(size - 1, Math.ceil(Math.max(ax, bx, cx)));
    const y0 = Math.max(0, Math.floor(Math.min(ay, by, cy)));
    const y1 = Math.min(size - 1, Math.ceil(Math.max(ay, by, cy)));
    for (let y = y0; y <= y1; y++) {
      for (let x = x0; x <= x1; x++) {
        const px = x + 0.5;
        const py = y + 0.5;
        const wa = ((bx - px) * (cy - py) - (by - py) * (cx - px)) / area;
        const wb = ((cx - px) * (ay - py) - (cy - py) * (ax - px)) / area;
        const wc = 1 - wa - wb;
        if (wa < 0 || wb < 0 || wc < 0) continue;
        const z = wa * az + wb * bz + wc * cz;
        const i = y * size + x;
        if (z < depth[i]!) depth[i] = z;
      }
    }
  }
  return depth;
}

/** A one-pixel line between two projected points, kept where it is nearer than the head. */
function drawSegment(hair: Uint8Array, depth: Float64Array, size: number, e: Float64Array): void {
  const steps = Math.max(1, Math.ceil(Math.max(Math.abs(e[3]! - e[0]!), Math.abs(e[4]! - e[1]!))));
  for (let i = 0; i <= steps; i++) {
    const u = i / steps;
    const x = Math.floor(e[0]! + (e[3]! - e[0]!) * u);
    const y = Math.floor(e[1]! + (e[4]! - e[1]!) * u);
    if (x < 0 || y < 0 || x >= size || y >= size) continue;
    const z = e[2]! + (e[5]! - e[2]!) * u;
    const p = y * size + x;
    if (z <= depth[p]!) hair[p] = 1;
  }
}

/** Square dilation by r pixels (separable). */
function dilate(mask: Uint8Array, size: number, r: number): Uint8Array {
  return morph(mask, size, r, 1);
}

/** Square erosion by r pixels (separable); outside the picture counts as empty. */
function erode(mask: Uint8Array, size: number, r: number): Uint8Array {
  return morph(mask, size, r, 0);
}

/** One pass along rows then columns: a pixel becomes `hit` where any pixel within r has that value. */
function morph(mask: Uint8Array, size: number, r: number, hit: number): Uint8Array {
  const row = new Uint8Array(mask.length);
  const out = new Uint8Array(mask.length);
  const at = (m: Uint8Array, x: number, y: number): number => (x < 0 || y < 0 || x >= size || y >= size ? 0 : m[y * size + x]!);
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      let v = 1 - hit;
      for (let d = -r; d <= r && v !== hit; d++) if (at(mask, x + d, y) === hit) v = hit;
      row[y * size + x] = v;
    }
  }
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      let v = 1 - hit;
      for (let d = -r; d <= r && v !== hit; d++) if (at(row, x, y + d) === hit) v = hit;
      out[y * size + x] = v;
    }
  }
  return out;
}

/** How many drawn strands there are and how many rise more than `rise` m above their root (highest point's y − the root's y). */
export function strandRise(studio: Studio, rise: number): { strands: number; rising: number } {
  let total = 0;
  let rising = 0;
  for (const { positions, strands, points } of drawnStrands(studio)) {
    for (let s = 0; s < strands; s++) {
      const o = s * points * 3;
      const rootY = positions[o + 1]!;
      let top = rootY;
      for (let k = 1; k < points; k++) top = Math.max(top, positions[o + k * 3 + 1]!);
      total++;
      if (top - rootY > rise) rising++;
    }
  }
  return { strands: total, rising };
}
