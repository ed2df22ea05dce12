import { distanceAt, type DistanceGrid } from '../../geometry/head/DistanceGrid';
import { orientationMatrix } from '../../geometry/head/headOrientation';
import type { Bounds } from './groomBounds';

/** The units a groom file may have been written in, as metres per file unit. */
export const GROOM_UNITS = Object.freeze({ m: 1, cm: 0.01, mm: 0.001, in: 0.0254 });
export type GroomUnit = keyof typeof GROOM_UNITS;

/** Which of the file's axes points up from the head (files come y-up, z-up, and other ways). */
export type GroomUp = '+x' | '-x' | '+y' | '-y' | '+z' | '-z';
export const GROOM_UPS: readonly GroomUp[] = ['+y', '+z', '+x', '-y', '-z', '-x'];

/**
 * The rotation (row-major 3x3) that turns the file's `up` axis to the head's
 * +y and then the whole groom by `turn` degrees about it. At no turn the
 * file's axes stand up as an imported head's do (orientationMatrix): with +y
 * up its +z faces forward (y-up tools), with +z up its −y does (z-up tools),
 * and a groom and a head from one scene, given the same up and turn, face
 * the same way.
 */
export function orientation(up: GroomUp, turn: number): number[] {
  const h = orientationMatrix({ up, turn: 0 });
  // Rows: where the head's x, y, z come from in file coordinates (the affine is column-major).
  const b = [h[0]!, h[4]!, h[8]!, h[1]!, h[5]!, h[9]!, h[2]!, h[6]!, h[10]!];
  const a = (turn * Math.PI) / 180;
  const c = Math.cos(a);
  const s = Math.sin(a);
  // Turn about the head's y: x' = c x + s z, z' = −s x + c z.
  const r = [c, 0, s, 0, 1, 0, -s, 0, c];
  const m: number[] = [];
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) m.push(r[i * 3]! * b[j]! + r[i * 3 + 1]! * b[3 + j]! + r[i * 3 + 2]! * b[6 + j]!);
  return m;
}

/**
 * The file's up axis, guessed from the mean root-to-tip direction `hang`.
 * Most tools write y up, so y up is kept unless the hair would then run
 * sideways (along x): hair hangs, or is swept back, but does not all lean to
 * one side, so then x is up. Hair along z is swept back in y-up files as
 * often as it hangs in z-up ones: y up is kept, and the panel offers the rest.
 */
export function guessUp(hang: readonly [number, number, number]): GroomUp {
  const [x, y, z] = hang.map(Math.abs) as [number, number, number];
  if (x > 2 * Math.max(y, z)) return hang[0] < 0 ? '+x' : '-x';
  return '+y';
}

/**
 * How an imported groom sits on the head: head point = rotation × (scale ×
 * file point) + offset; or, in the same frame as an imported head, head
 * point = `frame` × file point, the very transform that placed the head.
 */
export interface GroomPlacement {
  readonly scale: number;
  readonly offset: readonly [number, number, number];
  readonly up: GroomUp;
  /** Degrees about the head's vertical, after `up`. */
  readonly turn: number;
  /** The unit the scale was taken for, or 'fitted' when no unit gave a plausible size. */
  readonly unit: GroomUnit | 'fitted';
  /** Column-major 4x4, file units to head metres: the head's own import transform, when the groom shares its file frame. */
  readonly frame?: readonly number[];
}

/** What the fit needs of the head: where its scalp is and how far any point is from its skin. */
export interface PlacementTarget {
  /** Bounds of the scalp triangles' centroids, metres. */
  readonly scalp: Bounds;
  readonly distance: DistanceGrid;
  /** An imported head's transform from its file to the head frame (column-major 4x4); absent for the mannequin. */
  readonly headFrame?: readonly number[];
}

/** Roots this close to the skin (median, metres) once put through the head's transform: the groom was made on that head, in its file's frame. */
export const SAME_FRAME_MEDIAN = 0.003;
/** …with nine in ten of them within this. */
const SAME_FRAME_MOST = 0.01;

/**
 * The head's frame, if the groom's roots lie on the head in it: a head and
 * a groom from one scene (a groom on the bust it was made for) then keep
 * the relative position their files give, exactly, rather than two guesses.
 * Returns the frame and the roots' median distance to the skin, or null.
 */
export function sameFrameAsHead(roots: Float32Array, target: PlacementTarget): { frame: readonly number[]; median: number } | null {
  const m = target.headFrame;
  if (!m) return null;
  const count = roots.length / 3;
  if (count === 0) return null;
  const step = Math.max(1, Math.floor(count / FIT_ROOTS));
  const distances: number[] = [];
  for (let i = 0; i < count; i += step) {
    const x = roots[i * 3]!;
    const y = roots[i * 3 + 1]!;
    const z = roots[i * 3 + 2]!;
    distances.push(Math.abs(distanceAt(target.distance, m[0]! * x + m[4]! * y + m[8]! * z + m[12]!, m[1]! * x + m[5]! * y + m[9]! * z + m[13]!, m[2]! * x + m[6]! * y + m[10]! * z + m[14]!)));
  }
  distances.sort((a, b) => a - b);
  const median = distances[Math.floor(distances.length / 2)]!;
  const most = distances[Math.floor(distances.length * 0.9)]!;
  return median <= SAME_FRAME_MEDIAN && most <= SAME_FRAME_MOST ? { frame: m, median } : null;
}

/** The placement that puts the groom in the head's frame: the frame, with the scale and offset it implies shown beside it. */
export function framePlacement(frame: readonly number[], unit: GroomUnit | 'fitted'): GroomPlacement {
  const scale = Math.cbrt(Math.abs(frame[0]! * (frame[5]! * frame[10]! - frame[9]! * frame[6]!) - frame[4]! * (frame[1]! * frame[10]! - frame[9]! * frame[2]!) + frame[8]! * (frame[1]! * frame[6]! - frame[5]! * frame[2]!)));
  return { scale, offset: [frame[12]!, frame[13]!, frame[14]!], up: '+y', turn: 0, unit, frame };
}

/** A groom's overall size (its bounding box's largest side) in metres is about this… */
const TYPICAL_SIZE = 0.3;
/** …and certainly within these: a short tuft to hair down to the knees. */
const PLAUSIBLE = [0.02, 1.6] as const;
/** Roots used to pull the groom onto the skin (a sample is enough for a translation). */
const FIT_ROOTS = 2000;
const FIT_STEPS = 24;

/**
 * The unit a groom was most likely written in: of the units whose reading
 * gives a plausible size, the one nearest a typical groom's size (in
 * ratio); with none plausible, a scale that gives it the typical size.
 */
export function guessUnit(size: number): { unit: GroomUnit | 'fitted'; scale: number } {
  let best: { unit: GroomUnit; scale: number; miss: number } | null = null;
  for (const [unit, scale] of Object.entries(GROOM_UNITS) as [GroomUnit, number][]) {
    const metres = size * scale;
    if (metres < PLAUSIBLE[0] || metres > PLAUSIBLE[1]) continue;
    const miss = Math.abs(Math.log(metres / TYPICAL_SIZE));
    if (!best || miss < best.miss) best = { unit, scale, miss };
  }
  if (best) return { unit: best.unit, scale: best.scale };
  return { unit: 'fitted', scale: size > 0 ? TYPICAL_SIZE / size : 1 };
}

/**
 * Places a groom on the head from its root cloud (xyz per strand, file
 * units), its bounds and the mean root-to-tip direction (`hang`): turned
 * so the guessed up axis is up, scaled by the guessed unit, the roots' top
 * centred over the scalp's top, then moved (translation only) so the roots
 * lie on the skin, by gradient steps on their mean squared distance to it.
 * What the user has `chosen` (up axis, turn, scale) is kept, not guessed.
 * Files come in their own frames; this gets the groom onto the head, and the
 * user adjusts from there.
 */
export function fitGroomToHead(
  roots: Float32Array,
  bounds: Bounds,
  hang: readonly [number, number, number],
  target: PlacementTarget,
  chosen: { readonly up?: GroomUp; readonly turn?: number; readonly scale?: number; readonly unit?: GroomUnit | 'fitted' } = {},
): GroomPlacement {
  // Nothing chosen yet: a groom that lies on the imported head in its file's frame takes that frame.
  if (chosen.up === undefined && chosen.turn === undefined && chosen.scale === undefined) {
    const same = sameFrameAsHead(roots, target);
    if (same) return framePlacement(same.frame, guessUnit(Math.max(bounds.max[0] - bounds.min[0], bounds.max[1] - bounds.min[1], bounds.max[2] - bounds.min[2])).unit);
  }
  const size = Math.max(bounds.max[0] - bounds.min[0], bounds.max[1] - bounds.min[1], bounds.max[2] - bounds.min[2]);
  const guessed = guessUnit(size);
  const scale = chosen.scale ?? guessed.scale;
  const unit = chosen.scale !== undefined ? (chosen.unit ?? 'fitted') : guessed.unit;
  const up = chosen.up ?? guessUp(hang);
  const turn = chosen.turn ?? 0;
  const m = orientation(up, turn);
  const count = roots.length / 3;
  const step = Math.max(1, Math.floor(count / FIT_ROOTS));
  const sample: number[] = [];
  for (let i = 0; i < count; i += step) {
    const x = roots[i * 3]! * scale;
    const y = roots[i * 3 + 1]! * scale;
    const z = roots[i * 3 + 2]! * scale;
    sample.push(m[0]! * x + m[1]! * y + m[2]! * z, m[3]! * x + m[4]! * y + m[5]! * z, m[6]! * x + m[7]! * y + m[8]! * z);
  }
  const n = sample.length / 3;
  if (n === 0) return { unit, scale, offset: [0, 0, 0], up, turn };

  let minX = Infinity, maxX = -Infinity, maxY = -Infinity, minZ = Infinity, maxZ = -Infinity;
  for (let i = 0; i < n; i++) {
    minX = Math.min(minX, sample[i * 3]!);
    maxX = Math.max(maxX, sample[i * 3]!);
    maxY = Math.max(maxY, sample[i * 3 + 1]!);
    minZ = Math.min(minZ, sample[i * 3 + 2]!);
    maxZ = Math.max(maxZ, sample[i * 3 + 2]!);
  }
  const scalp = target.scalp;
  const offset: [number, number, number] = [
    (scalp.min[0] + scalp.max[0]) / 2 - (minX + maxX) / 2,
    scalp.max[1] - maxY,
    (scalp.min[2] + scalp.max[2]) / 2 - (minZ + maxZ) / 2,
  ];

  const grid = target.distance;
  const e = grid.cell * 0.5;
  for (let k = 0; k < FIT_STEPS; k++) {
    let mx = 0, my = 0, mz = 0;
    for (let i = 0; i < n; i++) {
      const x = sample[i * 3]! + offset[0];
      const y = sample[i * 3 + 1]! + offset[1];
      const z = sample[i * 3 + 2]! + offset[2];
      const d = distanceAt(grid, x, y, z);
      const gx = (distanceAt(grid, x + e, y, z) - distanceAt(grid, x - e, y, z)) / (2 * e);
      const gy = (distanceAt(grid, x, y + e, z) - distanceAt(grid, x, y - e, z)) / (2 * e);
      const gz = (distanceAt(grid, x, y, z + e) - distanceAt(grid, x, y, z - e)) / (2 * e);
      mx += d * gx;
      my += d * gy;
      mz += d * gz;
    }
    offset[0] -= mx / n;
    offset[1] -= my / n;
    offset[2] -= mz / n;
  }
  return { unit, scale, offset, up, turn };
}
