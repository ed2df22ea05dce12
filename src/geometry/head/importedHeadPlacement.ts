/**
 * Putting a mesh from a file into the head frame (metres, y up, face toward
 * +z, mirror plane x = 0) at the mannequin's size and place, so tools,
 * presets and the camera that suit the mannequin suit it too.
 *
 * Size and place come from the cranium band: the top of the mesh down to
 * the first depth d at which d ≥ ½·(the band's x-extent). On a head that
 * is the skull cap down to about the brow and the top of the ears (about
 * 8 cm on an adult), wherever the mesh ends below: a bare head, a bust or
 * a whole figure give the same band. The band's width is scaled to the
 * mannequin's band width, its top put at the mannequin's top and its
 * front-to-back middle at the mannequin's.
 */

import { triangleCross } from '../mesh/triangleTopology';

/** The mannequin's cranium band, as measureCranium measures it on buildMannequinHead() (checked by a test). */
export const MANNEQUIN_CRANIUM = Object.freeze({
  /** Highest point, metres. */
  top: 0.125225,
  /** x-extent of the band, metres. */
  width: 0.163706,
  /** Middle of the band's z-extent, metres. */
  midZ: -0.004307,
});

/** Band depth over band width at which the band stops. */
const BAND_DEPTH_PER_WIDTH = 0.5;
/** A band narrower than this fraction of the whole mesh's width is a spike on top, not the head. */
const MIN_BAND_WIDTH = 0.1;

export interface Cranium {
  readonly top: number;
  /** y of the band's bottom. */
  readonly bottom: number;
  readonly width: number;
  readonly minX: number;
  readonly maxX: number;
  readonly midZ: number;
}

/** The cranium band of vertices (xyz triples): see the module comment. */
export function measureCranium(positions: ArrayLike<number>): Cranium {
  const n = positions.length / 3;
  let fullMinX = Infinity;
  let fullMaxX = -Infinity;
  for (let v = 0; v < n; v++) {
    fullMinX = Math.min(fullMinX, positions[v * 3]!);
    fullMaxX = Math.max(fullMaxX, positions[v * 3]!);
  }
  const order = new Uint32Array(n);
  for (let v = 0; v < n; v++) order[v] = v;
  order.sort((a, b) => positions[b * 3 + 1]! - positions[a * 3 + 1]! || a - b);
  const top = positions[order[0]! * 3 + 1]!;
  let minX = Infinity;
  let maxX = -Infinity;
  let minZ = Infinity;
  let maxZ = -Infinity;
  let bottom = top;
  const minWidth = MIN_BAND_WIDTH * (fullMaxX - fullMinX);
  for (let r = 0; r < n; r++) {
    const v = order[r]!;
    const x = positions[v * 3]!;
    const y = positions[v * 3 + 1]!;
    const z = positions[v * 3 + 2]!;
    minX = Math.min(minX, x);
    maxX = Math.max(maxX, x);
    minZ = Math.min(minZ, z);
    maxZ = Math.max(maxZ, z);
    bottom = y;
    const width = maxX - minX;
    if (width > 0 && width >= minWidth && top - y >= BAND_DEPTH_PER_WIDTH * width) break;
  }
  return { top, bottom, width: maxX - minX, minX, maxX, midZ: (minZ + maxZ) / 2 };
}

/** Area-weighted mean x of the triangles whose centroid lies in the band (at or above `bottom`). */
export function bandMeanX(positions: ArrayLike<number>, indices: ArrayLike<number>, bottom: number): number {
  let sum = 0;
  let weight = 0;
  const cross = new Float64Array(3);
  for (let t = 0; t < indices.length / 3; t++) {
    const a = indices[t * 3]! * 3;
    const b = indices[t * 3 + 1]! * 3;
    const c = indices[t * 3 + 2]! * 3;
    if ((positions[a + 1]! + positions[b + 1]! + positions[c + 1]!) / 3 < bottom) continue;
    triangleCross(positions, indices, t, cross);
    const area = Math.hypot(cross[0]!, cross[1]!, cross[2]!);
    sum += area * (positions[a]! + positions[b]! + positions[c]!) / 3;
    weight += area;
  }
  return weight > 0 ? sum / weight : 0;
}

/** Column-major 4×4 affine transform. */
export type Affine = Float64Array;

export function affine(linear: ArrayLike<number>, translation: ArrayLike<number>): Affine {
  // linear: row-major 3×3.
  return Float64Array.of(
    linear[0]!, linear[3]!, linear[6]!, 0,
    linear[1]!, linear[4]!, linear[7]!, 0,
    linear[2]!, linear[5]!, linear[8]!, 0,
    translation[0]!, translation[1]!, translation[2]!, 1,
  );
}

export function composeAffine(a: Affine, b: Affine): Affine {
  const out = new Float64Array(16);
  for (let c = 0; c < 4; c++) {
    for (let r = 0; r < 4; r++) {
      let s = 0;
      for (let k = 0; k < 4; k++) s += a[k * 4 + r]! * b[c * 4 + k]!;
      out[c * 4 + r] = s;
    }
  }
  return out;
}

/** Applies m to every point of `positions` in place. */
export function transformPoints(m: Affine, positions: Float64Array): void {
  for (let i = 0; i < positions.length; i += 3) {
    const x = positions[i]!;
    const y = positions[i + 1]!;
    const z = positions[i + 2]!;
    positions[i] = m[0]! * x + m[4]! * y + m[8]! * z + m[12]!;
    positions[i + 1] = m[1]! * x + m[5]! * y + m[9]! * z + m[13]!;
    positions[i + 2] = m[2]! * x + m[6]! * y + m[10]! * z + m[14]!;
  }
}

/**
 * The scale-and-shift that puts `cranium` (measured with its band's mean x
 * `centreX`) where the mannequin's is: x = centreX to 0, top to the
 * mannequin's top, band middle z to the mannequin's.
 */
export function craniumPlacement(cranium: Cranium, centreX: number): { matrix: Affine; scale: number } {
  const scale = cranium.width > 0 ? MANNEQUIN_CRANIUM.width / cranium.width : 1;
  const matrix = affine(
    [scale, 0, 0, 0, scale, 0, 0, 0, scale],
    [-scale * centreX, MANNEQUIN_CRANIUM.top - scale * cranium.top, MANNEQUIN_CRANIUM.midZ - scale * cranium.midZ],
  );
  return { matrix, scale };
}
