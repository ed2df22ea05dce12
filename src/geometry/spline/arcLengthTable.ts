/**
 * Arc length along a strand's segments, tabulated so a length can be
 * turned back into a parameter.
 *
 * Each segment is cut into STEPS pieces of equal parameter, each measured
 * by 3-point Gauss–Legendre on the speed. Where a piece's Gauss and
 * Simpson estimates disagree the speed is not smooth enough at that scale,
 * which happens beside a sharp corner, where the centripetal speed dips
 * almost to zero at a control point; such pieces are halved until they
 * agree (adaptive quadrature, as in Guenter and Parent 1990, "Computing
 * the arc length of parametric curves", IEEE CG&A 10(3)). Without halving,
 * four pieces per segment left samples up to 0.5 % out of even beside such
 * corners on random strands; with it, 0.01 % (see the tests).
 *
 * Inverting a length inside one piece: a cubic Hermite guess in arc length
 * (slopes du/ds = 1/speed at the piece's ends), then Newton steps on the
 * measured length, kept inside a bisection bracket. Linear interpolation
 * of the parameter alone is second order and needed 128 steps per segment
 * to keep samples within 0.5 % of even beside two key points a millimetre
 * apart.
 *
 * The table is module scratch that only ever grows: this runs on every
 * wisp edit.
 */

import { cubicSpeed } from './segmentCubics';

export interface ArcLengthTable {
  /** Entries in use. Each segment's entries run from u = 0 to u = 1. */
  entries: number;
  /** Per entry: the segment it lies on. */
  segment: Int32Array;
  /** Per entry: parameter u ∈ [0, 1] within its segment. */
  u: Float64Array;
  /** Per entry: arc length from the first control point, metres. */
  length: Float64Array;
  /** Per entry: |dC/du|, metres per unit u. */
  speed: Float64Array;
  /** Arc length of the whole curve, metres. */
  total: number;
}

const STEPS = 4; // pieces per segment before any halving
const MAX_DEPTH = 6; // a piece is halved at most this often (64 sub-pieces)
const SPLIT_TOLERANCE = 1e-3; // relative Gauss–Simpson disagreement that halves a piece
const MIN_PIECE = 1e-12; // metres: shorter pieces are never worth halving
const MAX_NEWTON = 8;
const CONVERGED = 1e-3; // a Newton correction this small (of the piece's u-width) leaves ~1e-6 error

// Gauss–Legendre, 3 points on [−1, 1]: exact for quintics.
const GL_X = Math.sqrt(3 / 5);
const GL_W0 = 8 / 9;
const GL_W1 = 5 / 9;

const table: ArcLengthTable = {
  entries: 0,
  segment: new Int32Array(256),
  u: new Float64Array(256),
  length: new Float64Array(256),
  speed: new Float64Array(256),
  total: 0,
};

/** Arc-length table of `segments` power-form cubics (see segmentCubics); the returned table is shared scratch. */
export function buildArcLengthTable(cubics: Float64Array, segments: number): ArcLengthTable {
  table.entries = 0;
  table.total = 0;
  for (let s = 0; s < segments; s++) {
    const c = s * 12;
    let va = cubicSpeed(cubics, c, 0);
    push(s, 0, va);
    for (let q = 1; q <= STEPS; q++) {
      const vb = cubicSpeed(cubics, c, q / STEPS);
      addPiece(cubics, s, (q - 1) / STEPS, q / STEPS, va, vb, 0);
      va = vb;
    }
  }
  return table;
}

function addPiece(cubics: Float64Array, s: number, ua: number, ub: number, va: number, vb: number, depth: number): void {
  const c = s * 12;
  const h = (ub - ua) / 2;
  const m = ua + h;
  const vm = cubicSpeed(cubics, c, m);
  const gauss = h * (GL_W0 * vm + GL_W1 * (cubicSpeed(cubics, c, m - h * GL_X) + cubicSpeed(cubics, c, m + h * GL_X)));
  const simpson = (h / 3) * (va + 4 * vm + vb);
  if (depth < MAX_DEPTH && gauss > MIN_PIECE && Math.abs(gauss - simpson) > SPLIT_TOLERANCE * gauss) {
    addPiece(cubics, s, ua, m, va, vm, depth + 1);
    addPiece(cubics, s, m, ub, vm, vb, depth + 1);
    return;
  }
  table.total += gauss;
  push(s, ub, vb);
}

function push(s: number, u: number, speed: number): void {
  if (table.entries === table.u.length) grow();
  const e = table.entries++;
  table.segment[e] = s;
  table.u[e] = u;
  table.length[e] = table.total;
  table.speed[e] = speed;
}

function grow(): void {
  const size = table.u.length * 2;
  const segment = new Int32Array(size);
  const u = new Float64Array(size);
  const length = new Float64Array(size);
  const speed = new Float64Array(size);
  segment.set(table.segment);
  u.set(table.u);
  length.set(table.length);
  speed.set(table.speed);
  table.segment = segment;
  table.u = u;
  table.length = length;
  table.speed = speed;
}

/**
 * The u, on the segment of entries j and j + 1, where arc length reaches
 * `target` (metres, between their lengths).
 */
export function parameterAtLength(t: ArcLengthTable, cubics: Float64Array, j: number, target: number): number {
  const c = t.segment[j + 1]! * 12;
  const u0 = t.u[j]!;
  const u1 = t.u[j + 1]!;
  const l0 = t.length[j]!;
  const span = t.length[j + 1]! - l0;
  if (!(span > 0)) return u0;
  const f = Math.min(Math.max((target - l0) / span, 0), 1);
  const v0 = t.speed[j]!;
  const v1 = t.speed[j + 1]!;
  let u = u0 + f * (u1 - u0);
  if (v0 > 0 && v1 > 0) {
    const f2 = f * f;
    const f3 = f2 * f;
    u = (2 * f3 - 3 * f2 + 1) * u0 + (f3 - 2 * f2 + f) * (span / v0) + (3 * f2 - 2 * f3) * u1 + (f3 - f2) * (span / v1);
    u = u < u0 ? u0 : u > u1 ? u1 : u; // a fast-changing speed can throw the guess out of the piece
  }
  let lo = u0;
  let hi = u1;
  for (let step = 0; step < MAX_NEWTON; step++) {
    const h = (u - u0) / 2;
    const m = u0 + h;
    const measured = h * (GL_W0 * cubicSpeed(cubics, c, m) + GL_W1 * (cubicSpeed(cubics, c, m - h * GL_X) + cubicSpeed(cubics, c, m + h * GL_X)));
    const residual = l0 + measured - target;
    if (residual === 0) return u;
    if (residual > 0) hi = u;
    else lo = u;
    const v = cubicSpeed(cubics, c, u);
    let next = u - residual / v;
    if (!(next >= lo && next <= hi)) next = (lo + hi) / 2; // Newton left the bracket (or v = 0): bisect
    const moved = Math.abs(next - u);
    u = next;
    if (moved <= CONVERGED * (u1 - u0)) break;
  }
  return u;
}
