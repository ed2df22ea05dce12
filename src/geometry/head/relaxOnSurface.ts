import type { ScalarField } from './symmetricSurfaceNets';

const GRADIENT_STEP = 1e-5; // metres: far below a cell, far above float noise

/** Gradient of `field` at (x, y, z) by central differences, written into `out`. */
export function fieldGradient(field: ScalarField, x: number, y: number, z: number, out: Float64Array): void {
  const e = GRADIENT_STEP;
  out[0] = (field(x + e, y, z) - field(x - e, y, z)) / (2 * e);
  out[1] = (field(x, y + e, z) - field(x, y - e, z)) / (2 * e);
  out[2] = (field(x, y, z + e) - field(x, y, z - e)) / (2 * e);
}

/**
 * One Newton step toward the zero set from (x, y, z), written into `out`
 * as [x, y, z, gx, gy, gz]: the new point and the gradient it used (forward
 * differences, four evaluations: this runs for every vertex every iteration).
 */
function newtonStep(field: ScalarField, x: number, y: number, z: number, out: Float64Array): void {
  const e = GRADIENT_STEP;
  const f = field(x, y, z);
  const gx = (field(x + e, y, z) - f) / e;
  const gy = (field(x, y + e, z) - f) / e;
  const gz = (field(x, y, z + e) - f) / e;
  const g2 = gx * gx + gy * gy + gz * gz;
  const s = g2 > 0 ? f / g2 : 0;
  out[0] = x - s * gx;
  out[1] = y - s * gy;
  out[2] = z - s * gz;
  out[3] = gx;
  out[4] = gy;
  out[5] = gz;
}

/** Moves `point` (xyz, in place) onto the zero set of `field` by Newton steps. */
export function projectOntoSurface(field: ScalarField, point: Float64Array, steps = 3): void {
  const out = new Float64Array(6);
  for (let i = 0; i < steps; i++) {
    newtonStep(field, point[0]!, point[1]!, point[2]!, out);
    point[0] = out[0]!;
    point[1] = out[1]!;
    point[2] = out[2]!;
  }
}

export interface RelaxOptions {
  iterations: number;
  /** Fraction of the tangential move toward the neighbours' average taken per iteration (0…1). */
  step: number;
}

/**
 * Evens out a mesh of quads or triangles in place: each vertex moves toward
 * the area-weighted centre of the faces around it, within the tangent plane, and is then
 * pulled back onto the zero set by a Newton step. Surface-nets vertices sit
 * wherever the grid happened to cut the surface; this makes quads of even
 * size, which the scalp needs (its triangles carry hair by area).
 *
 * Only "master" vertices (right half and the plane x = 0) are computed; each
 * iteration copies them onto their mirrors, so symmetry is exact.
 */
export function relaxOnSurface(
  positions: Float64Array,
  faces: Uint32Array,
  faceSize: 3 | 4,
  vertexMirror: Int32Array,
  field: ScalarField,
  options: RelaxOptions,
): void {
  const vertexCount = positions.length / 3;
  const sum = new Float64Array(vertexCount * 3);
  const weight = new Float64Array(vertexCount);
  const step = new Float64Array(6);
  const next = new Float64Array(positions.length);
  // Surface normal per vertex, refreshed by each Newton step.
  const normal = new Float64Array(vertexCount * 3);
  for (let v = 0; v < vertexCount; v++) {
    const mirror = vertexMirror[v]!;
    if (mirror < v) continue;
    newtonStep(field, positions[v * 3]!, positions[v * 3 + 1]!, positions[v * 3 + 2]!, step);
    const gl = Math.hypot(step[3]!, step[4]!, step[5]!) || 1;
    normal[v * 3] = step[3]! / gl;
    normal[v * 3 + 1] = step[4]! / gl;
    normal[v * 3 + 2] = step[5]! / gl;
    normal[mirror * 3] = -normal[v * 3]!;
    normal[mirror * 3 + 1] = normal[v * 3 + 1]!;
    normal[mirror * 3 + 2] = normal[v * 3 + 2]!;
  }

  for (let iteration = 0; iteration < options.iterations; iteration++) {
    // Target of each vertex: the area-weighted centre of the faces around it.
    // Small faces pull their corners in less than large ones push theirs, so
    // sizes even out (plain neighbour averaging leaves small faces small).
    sum.fill(0);
    weight.fill(0);
    for (let f = 0; f < faces.length; f += faceSize) {
      const a = faces[f]! * 3;
      const b = faces[f + 1]! * 3;
      const c = faces[f + 2]! * 3;
      const d = faceSize === 4 ? faces[f + 3]! * 3 : a;
      // Twice the area: |diagonal × diagonal| for a quad, |edge × edge| for a triangle.
      const e1x = positions[c]! - positions[a]!;
      const e1y = positions[c + 1]! - positions[a + 1]!;
      const e1z = positions[c + 2]! - positions[a + 2]!;
      const e2x = positions[d]! - positions[b]!;
      const e2y = positions[d + 1]! - positions[b + 1]!;
      const e2z = positions[d + 2]! - positions[b + 2]!;
      const area = Math.hypot(e1y * e2z - e1z * e2y, e1z * e2x - e1x * e2z, e1x * e2y - e1y * e2x);
      let cx = 0;
      let cy = 0;
      let cz = 0;
      for (let k = 0; k < faceSize; k++) {
        const v = faces[f + k]! * 3;
        cx += positions[v]!;
        cy += positions[v + 1]!;
        cz += positions[v + 2]!;
      }
      cx /= faceSize;
      cy /= faceSize;
      cz /= faceSize;
      for (let k = 0; k < faceSize; k++) {
        const v = faces[f + k]!;
        sum[v * 3] += area * cx;
        sum[v * 3 + 1] += area * cy;
        sum[v * 3 + 2] += area * cz;
        weight[v] += area;
      }
    }
    for (let v = 0; v < vertexCount; v++) {
      const mirror = vertexMirror[v]!;
      if (mirror < v) continue; // written from its master
      const o = v * 3;
      let x = positions[o]!;
      let y = positions[o + 1]!;
      let z = positions[o + 2]!;
      const n = weight[v]!;
      if (n > 0) {
        const nx = normal[o]!;
        const ny = normal[o + 1]!;
        const nz = normal[o + 2]!;
        let dx = sum[o]! / n - x;
        let dy = sum[o + 1]! / n - y;
        let dz = sum[o + 2]! / n - z;
        const along = dx * nx + dy * ny + dz * nz;
        dx -= along * nx;
        dy -= along * ny;
        dz -= along * nz;
        x += options.step * dx;
        y += options.step * dy;
        z += options.step * dz;
      }
      if (mirror === v) x = 0;
      newtonStep(field, x, y, z, step);
      x = mirror === v ? 0 : step[0]!;
      y = step[1]!;
      z = step[2]!;
      const gl = Math.hypot(step[3]!, step[4]!, step[5]!) || 1;
      normal[o] = step[3]! / gl;
      normal[o + 1] = step[4]! / gl;
      normal[o + 2] = step[5]! / gl;
      next[o] = x;
      next[o + 1] = y;
      next[o + 2] = z;
      if (mirror !== v) {
        const m = mirror * 3;
        next[m] = -x;
        next[m + 1] = y;
        next[m + 2] = z;
        normal[m] = -normal[o]!;
        normal[m + 1] = normal[o + 1]!;
        normal[m + 2] = normal[o + 2]!;
      }
    }
    positions.set(next);
  }
}
