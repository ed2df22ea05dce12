import { centripetalCatmullRom, curveEnd, evaluateCurve } from '../geometry/spline/catmullRom';
import type { Vec3, Wisp } from './HairStyle';
import type { CutPlane, Modifier } from './modifiers';
import { snapCoordinate } from './precision';

/**
 * Cut planes (the cut modifier in 'plane' mode): where a new one goes, and
 * the patch of it worth showing over a wisp. Pure geometry in head space,
 * metres; the gizmo that moves a plane is the editor's.
 */

/** Samples along each key strand the default plane is worked out from. */
const SAMPLES = 32;
/** m: a wisp that drops less than this below its root (it stands up, or lies flat) is cut across its strand instead. */
const MIN_DROP = 0.01;
/** How far from the root toward the lowest point (or along the strand) the default plane cuts. */
const DEFAULT_SHARE = 2 / 3;

function keyStrandSamples(wisp: Wisp): Vec3[] {
  const curve = centripetalCatmullRom(wisp.keyStrand.flat());
  const end = curveEnd(curve);
  const p = new Float64Array(3);
  const out: Vec3[] = [];
  for (let i = 0; i < SAMPLES; i++) {
    evaluateCurve(curve, (i / (SAMPLES - 1)) * end, p);
    out.push([p[0]!, p[1]!, p[2]!]);
  }
  return out;
}

const lerp = (a: Vec3, b: Vec3, t: number): Vec3 => [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])];

/**
 * The plane a cut gets when it is first switched to plane mode: horizontal
 * (what lies below is cut away, normal [0, −1, 0]) at 2/3 of the way from
 * the wisps' root height down to their lowest key-strand point, placed
 * where the first wisp's key strand crosses that height. A wisp that does
 * not hang down is cut square across its key strand at 2/3 of its length.
 * Given several wisps, one plane for all: a fringe cut straight across.
 */
export function defaultCutPlane(wisps: readonly Wisp[]): CutPlane {
  const first = wisps[0];
  if (!first) throw new Error('defaultCutPlane needs a wisp');
  const strands = wisps.map(keyStrandSamples);
  const rootY = strands.reduce((sum, s) => sum + s[0]![1], 0) / strands.length;
  const lowest = Math.min(...strands.map((s) => Math.min(...s.map((p) => p[1]))));
  const samples = strands[0]!;
  if (rootY - lowest >= MIN_DROP) {
    const y = rootY - DEFAULT_SHARE * (rootY - lowest);
    // Where the first key strand first comes down to that height (else its lowest point).
    let at = samples.reduce((low, p) => (p[1] < low[1] ? p : low));
    for (let i = 1; i < samples.length; i++) {
      const a = samples[i - 1]!;
      const b = samples[i]!;
      if (a[1] >= y && b[1] < y) {
        at = lerp(a, b, (a[1] - y) / (a[1] - b[1]));
        break;
      }
    }
    return snapPlane({ origin: [at[0], y, at[2]], normal: [0, -1, 0] });
  }
  // Across the strand: at 2/3 of its length, facing on toward the tip.
  const lengths = [0];
  for (let i = 1; i < samples.length; i++) lengths.push(lengths[i - 1]! + distance(samples[i - 1]!, samples[i]!));
  const target = DEFAULT_SHARE * lengths[lengths.length - 1]!;
  let i = 1;
  while (i < samples.length - 1 && lengths[i]! < target) i++;
  const a = samples[i - 1]!;
  const b = samples[i]!;
  const span = lengths[i]! - lengths[i - 1]!;
  const origin = lerp(a, b, span > 0 ? (target - lengths[i - 1]!) / span : 0);
  const along: Vec3 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
  return snapPlane({ origin, normal: span > 0 ? unit(along) : [0, -1, 0] });
}

/**
 * A plane as the document keeps it: its origin on the control points' 10 µm
 * grid, its normal unit with six decimals (small, exact share links).
 */
export function snapPlane(plane: CutPlane): CutPlane {
  const n = unit(plane.normal);
  const round = (v: number): number => Math.round(v * 1e6) / 1e6 || 0;
  return {
    origin: [snapCoordinate(plane.origin[0]), snapCoordinate(plane.origin[1]), snapCoordinate(plane.origin[2])],
    normal: [round(n[0]), round(n[1]), round(n[2])],
  };
}

/** The place in `stack` of the cut in plane mode a gizmo edits: `preferred` if it is one, else the last one; null when there is none. */
export function planeCutIndex(stack: readonly Modifier[], preferred: number | null = null): number | null {
  const isPlaneCut = (m: Modifier | undefined): boolean => m?.type === 'cut' && m.mode === 'plane';
  if (preferred !== null && isPlaneCut(stack[preferred])) return preferred;
  for (let i = stack.length - 1; i >= 0; i--) if (isPlaneCut(stack[i])) return i;
  return null;
}

/** The part of a cut plane shown over a wisp: a rectangle about `centre`, spanned by unit `u` and `v`. */
export interface CutPlanePatch {
  /** On the plane, nearest the wisp's middle: where the move handle sits. */
  readonly centre: Vec3;
  /** Unit: the side that is cut away. */
  readonly normal: Vec3;
  readonly u: Vec3;
  readonly v: Vec3;
  /** m: half the rectangle's size along u and v. */
  readonly halfU: number;
  readonly halfV: number;
}

/** Margin around the wisp's outline, and the smallest half size (m). */
const PATCH_MARGIN = 1.15;
const MIN_HALF = 0.01;

/**
 * The rectangle of `plane` that covers a box's outline seen along the
 * normal (`box`: the wisp's bounds, m), centred where the box's middle
 * meets the plane. `u` lies along the head's x axis as far as the plane
 * allows (z where the plane faces sideways), so a horizontal plane's tilt
 * handle sits to the wisp's side.
 */
export function planePatch(plane: CutPlane, box: { readonly min: Vec3; readonly max: Vec3 }): CutPlanePatch {
  const n = unit(plane.normal);
  const mid: Vec3 = [(box.min[0] + box.max[0]) / 2, (box.min[1] + box.max[1]) / 2, (box.min[2] + box.max[2]) / 2];
  const half: Vec3 = [(box.max[0] - box.min[0]) / 2, (box.max[1] - box.min[1]) / 2, (box.max[2] - box.min[2]) / 2];
  const off = dot([mid[0] - plane.origin[0], mid[1] - plane.origin[1], mid[2] - plane.origin[2]], n);
  const centre: Vec3 = [mid[0] - n[0] * off, mid[1] - n[1] * off, mid[2] - n[2] * off];
  const reference: Vec3 = Math.abs(n[0]) < 0.9 ? [1, 0, 0] : [0, 0, 1];
  const u = unit(sub(reference, scale(n, dot(reference, n))));
  const v = cross(n, u);
  const extent = (axis: Vec3): number => Math.max(MIN_HALF, PATCH_MARGIN * (Math.abs(axis[0]) * half[0] + Math.abs(axis[1]) * half[1] + Math.abs(axis[2]) * half[2]));
  return { centre, normal: n, u, v, halfU: extent(u), halfV: extent(v) };
}

const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const scale = (a: Vec3, s: number): Vec3 => [a[0] * s, a[1] * s, a[2] * s];
const cross = (a: Vec3, b: Vec3): Vec3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const distance = (a: Vec3, b: Vec3): number => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

function unit(a: Vec3): Vec3 {
  const length = Math.hypot(a[0], a[1], a[2]);
  return length > 1e-12 ? [a[0] / length, a[1] / length, a[2] / length] : [0, -1, 0];
}
