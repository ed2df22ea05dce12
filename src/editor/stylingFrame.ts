/**
 * The styling arrows of the paper's key-strand editor, and the moves they
 * make: three orthonormal arrows at a control point (along the strand, away
 * from the scalp, and across), turned by a rotation the user keeps, and a
 * drag that moves the point along one arrow by the mouse motion seen on
 * screen. Pure functions on plain tuples, so they run in tests and workers.
 */
import { distanceAt, type DistanceGrid } from '../geometry/head/DistanceGrid';
import { centripetalCatmullRom, curveDerivative } from '../geometry/spline/catmullRom';
import type { Vec3 } from '../model/HairStyle';

/** A unit quaternion x, y, z, w: the user's turn of the arrows, in the base frame's own axes. */
export type FrameRotation = readonly [number, number, number, number];

export const IDENTITY_ROTATION: FrameRotation = Object.freeze([0, 0, 0, 1] as const);

export interface StylingFrame {
  /** [along the strand, away from the scalp, across], unit and orthonormal, right-handed, after the rotation. */
  readonly axes: readonly [Vec3, Vec3, Vec3];
}

const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: Vec3, b: Vec3): Vec3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const scale = (a: Vec3, s: number): Vec3 => [a[0] * s, a[1] * s, a[2] * s];
const addScaled = (a: Vec3, b: Vec3, s: number): Vec3 => [a[0] + b[0] * s, a[1] + b[1] * s, a[2] + b[2] * s];
const norm = (a: Vec3): number => Math.hypot(a[0], a[1], a[2]);

/** Unit tangent of the key strand's spline at control point `index` (root: start of the first segment; tip: end of the last). */
export function curveTangentAt(keyStrand: readonly Vec3[], index: number): Vec3 {
  if (!Number.isInteger(index) || index < 0 || index >= keyStrand.length) {
    throw new RangeError(`control point ${index} of a ${keyStrand.length}-point key strand`);
  }
  const curve = centripetalCatmullRom(keyStrand.flat());
  const d = new Float64Array(3);
  // The knot of a control point belongs to the segment it starts, the last knot to the last segment.
  curveDerivative(curve, curve.knots[index + 1]!, d);
  let t: Vec3 = [d[0]!, d[1]!, d[2]!];
  // Coincident control points give no derivative: fall back to the chord through the neighbours.
  if (!(norm(t) > 1e-12)) {
    const a = keyStrand[Math.max(0, index - 1)]!;
    const b = keyStrand[Math.min(keyStrand.length - 1, index + 1)]!;
    t = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
  }
  const length = norm(t);
  return length > 1e-12 ? scale(t, 1 / length) : [0, -1, 0];
}

/** Below this angle (rad) between tangent and normal, the normal says nothing about "away from the scalp". */
const PARALLEL = 0.05;

/** A unit vector perpendicular to unit t, from the world axis least aligned with t: stable, with no jump for small changes of t. */
function anyPerpendicular(t: Vec3): Vec3 {
  const ax = Math.abs(t[0]);
  const ay = Math.abs(t[1]);
  const az = Math.abs(t[2]);
  const w: Vec3 = ax <= ay && ax <= az ? [1, 0, 0] : ay <= az ? [0, 1, 0] : [0, 0, 1];
  const p = addScaled(w, t, -dot(w, t));
  return scale(p, 1 / norm(p));
}

/** Columns of the rotation matrix of unit quaternion q: column k is where the base frame's axis k goes. */
function rotationColumns(q: FrameRotation): [Vec3, Vec3, Vec3] {
  const [x, y, z, w] = q;
  return [
    [1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w)],
    [2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w)],
    [2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y)],
  ];
}

/**
 * The three arrows at a control point: the base frame (tangent; scalp normal
 * made perpendicular to it; their cross product) turned by `rotation` read
 * in that base frame (axes'_k = Σ_j R_jk · axes_j). Because the rotation is
 * relative to the base frame, a turn the user made rides along with the
 * strand as the point moves and the tangent changes.
 */
export function stylingFrame(tangent: Vec3, scalpNormal: Vec3, rotation: FrameRotation): StylingFrame {
  const tl = norm(tangent);
  const t: Vec3 = tl > 1e-12 ? scale(tangent, 1 / tl) : [0, -1, 0];
  const nl = norm(scalpNormal);
  const along = nl > 0 ? dot(scalpNormal, t) / nl : 1;
  let n: Vec3;
  if (nl > 0 && Math.sqrt(Math.max(0, 1 - along * along)) >= Math.sin(PARALLEL)) {
    const p = addScaled(scalpNormal, t, -dot(scalpNormal, t));
    n = scale(p, 1 / norm(p));
  } else {
    n = anyPerpendicular(t);
  }
  const base: [Vec3, Vec3, Vec3] = [t, n, cross(t, n)];
  const q = normalizeQuaternion(rotation);
  const columns = rotationColumns(q);
  const turned = columns.map((c) => {
    let v: Vec3 = [0, 0, 0];
    for (let j = 0; j < 3; j++) v = addScaled(v, base[j]!, c[j]!);
    return v;
  });
  return { axes: [turned[0]!, turned[1]!, turned[2]!] };
}

function normalizeQuaternion(q: FrameRotation): FrameRotation {
  const l = Math.hypot(q[0], q[1], q[2], q[3]);
  return l > 1e-12 ? [q[0] / l, q[1] / l, q[2] / l, q[3] / l] : IDENTITY_ROTATION;
}

/** Hamilton product a·b: b applied first, then a. */
function multiply(a: FrameRotation, b: FrameRotation): FrameRotation {
  const [ax, ay, az, aw] = a;
  const [bx, by, bz, bw] = b;
  return [
    aw * bx + ax * bw + ay * bz - az * by,
    aw * by - ax * bz + ay * bw + az * bx,
    aw * bz + ax * by - ay * bx + az * bw,
    aw * bw - ax * bx - ay * by - az * bz,
  ];
}

/**
 * `rotation` followed by a turn of `angle` (rad, right-handed) about the
 * arrow `axis` as it currently points. A turn about the current arrow k is
 * R·Rot(e_k, angle) in base-frame terms (R Rot(e_k) R⁻¹ · R), so the arrow
 * stays put whatever the base frame is. Renormalised against drift.
 */
export function rotateFrameAbout(rotation: FrameRotation, axis: 0 | 1 | 2, angle: number): FrameRotation {
  const s = Math.sin(angle / 2);
  const turn: FrameRotation = [axis === 0 ? s : 0, axis === 1 ? s : 0, axis === 2 ? s : 0, Math.cos(angle / 2)];
  return normalizeQuaternion(multiply(normalizeQuaternion(rotation), turn));
}

/** m: how far along the arrow the drag looks to find the arrow's direction on screen. */
const PROBE = 0.01;
/** px: an arrow shorter than this on screen points (nearly) at the viewer and cannot be dragged along. */
const MIN_SCREEN_LENGTH = 2;

/**
 * The paper's styling drag: the mouse motion (pixels) projected onto the
 * arrow's direction on screen, turned back into metres along the arrow.
 * With d the screen image of a PROBE-long arrow, the point moves
 * (delta·d)/|d|² · PROBE along it. An arrow pointing at the viewer (under
 * 2 px on screen) gives no motion. `project` maps head space to pixels.
 */
export function dragAlongAxis(
  start: Vec3,
  axis: Vec3,
  pointerDeltaPx: readonly [number, number],
  project: (p: Vec3) => readonly [number, number],
): Vec3 {
  const length = norm(axis);
  if (!(length > 1e-12)) return start;
  const unit = scale(axis, 1 / length);
  const a = project(start);
  const b = project(addScaled(start, unit, PROBE));
  const dx = b[0] - a[0];
  const dy = b[1] - a[1];
  const d2 = dx * dx + dy * dy;
  // Also catches a probe behind the camera, which projects to NaN or Infinity.
  if (!(d2 >= MIN_SCREEN_LENGTH * MIN_SCREEN_LENGTH) || !Number.isFinite(d2)) return start;
  const t = ((pointerDeltaPx[0] * dx + pointerDeltaPx[1] * dy) / d2) * PROBE;
  return addScaled(start, unit, t);
}

/** m: the longest step between distance checks along a move. */
const STEP = 0.001;
/** Bisection rounds on the first failing step: 1 mm / 2^20 ≈ 1 nm. */
const BISECTIONS = 20;

/**
 * The farthest point toward `to` on the segment from → to such that the way
 * there stays ≥ `clearance` above the skin: samples at most 1 mm apart, then
 * bisection inside the first step that comes too close. A point already
 * too close at `from` cannot move (returns `from`), so a drag never drives
 * a control point deeper in; a move that stays clear returns `to`.
 */
export function keepOutsideHead(grid: DistanceGrid, from: Vec3, to: Vec3, clearance: number): Vec3 {
  const clear = (p: Vec3): boolean => distanceAt(grid, p[0], p[1], p[2]) >= clearance;
  if (!clear(from)) return from;
  const delta: Vec3 = [to[0] - from[0], to[1] - from[1], to[2] - from[2]];
  const steps = Math.max(1, Math.ceil(norm(delta) / STEP));
  for (let i = 1; i <= steps; i++) {
    if (clear(addScaled(from, delta, i / steps))) continue;
    // The last clear fraction stays lo; the first failing one hi.
    let lo = (i - 1) / steps;
    let hi = i / steps;
    for (let k = 0; k < BISECTIONS; k++) {
      const mid = (lo + hi) / 2;
      if (clear(addScaled(from, delta, mid))) lo = mid;
      else hi = mid;
    }
    return lo === 0 ? from : addScaled(from, delta, lo);
  }
  return to;
}
