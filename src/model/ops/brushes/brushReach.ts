import type { CatmullRomCurve } from '../../../geometry/spline/catmullRom';
import { writeSegmentCubics } from '../../../geometry/spline/segmentCubics';
import type { BrushCylinder } from './strandsUnderBrush';

/** m: slack on the reach test, far above rounding and far below a sample's spacing. */
const SLACK = 1e-9;

let cubics = new Float64Array(12 * 16);

/** Per spline (kept while its key strand lives), the ball around each segment's Bézier points: x, y, z and radius per segment. */
const segmentBalls = new WeakMap<CatmullRomCurve, Float64Array>();

/**
 * Whether any point of the spline can lie under the brush: a cheap test
 * before sampling it. Each segment is a cubic, so it lies inside the convex
 * hull of its four Bézier control points (Hermite ends and end tangents
 * over three), and so inside the sphere around their mean that holds them;
 * a segment whose sphere misses the cylinder (or lies wholly behind its
 * depth) has no point under the brush. Exact in what it keeps: the
 * samples lie on the curve. The old bound (every control point within
 * radius + the longest span) let some 70 of a full head's 160 wisps
 * through a 25 mm dab that touched ten, each then sampled every millimetre.
 * `widen`: the brush taken as that much wider and deeper (a wisp's spread).
 * The spheres are worked out once per spline: most strands are the same
 * dab after dab.
 */
export function splineMayReach(c: BrushCylinder, curve: CatmullRomCurve, widen = 0): boolean {
  const balls = segmentBallsOf(curve);
  for (let o = 0; o < balls.length; o += 4) {
    if (ballMayReach(c, balls[o]!, balls[o + 1]!, balls[o + 2]!, balls[o + 3]! + SLACK + widen)) return true;
  }
  return false;
}

function segmentBallsOf(curve: CatmullRomCurve): Float64Array {
  let balls = segmentBalls.get(curve);
  if (balls) return balls;
  const segments = curve.count - 1;
  if (cubics.length < segments * 12) cubics = new Float64Array(segments * 12);
  writeSegmentCubics(curve, cubics);
  balls = new Float64Array(segments * 4);
  for (let s = 0; s < segments; s++) {
    const o = s * 12;
    // Power form a + b·u + c·u² + d·u³ as Bézier points: a, a + b/3, a + 2b/3 + c/3, a + b + c + d.
    let mx = 0;
    let my = 0;
    let mz = 0;
    for (let i = 0; i < 4; i++) {
      bezier(o, i);
      mx += _b[0]! / 4;
      my += _b[1]! / 4;
      mz += _b[2]! / 4;
    }
    let r2 = 0;
    for (let i = 0; i < 4; i++) {
      bezier(o, i);
      r2 = Math.max(r2, (_b[0]! - mx) ** 2 + (_b[1]! - my) ** 2 + (_b[2]! - mz) ** 2);
    }
    balls[s * 4] = mx;
    balls[s * 4 + 1] = my;
    balls[s * 4 + 2] = mz;
    balls[s * 4 + 3] = Math.sqrt(r2);
  }
  segmentBalls.set(curve, balls);
  return balls;
}

const _b = new Float64Array(3);

/** Bézier control point i (0…3) of the power-form cubic at offset o, into _b. */
function bezier(o: number, i: number): void {
  for (let k = 0; k < 3; k++) {
    const a = cubics[o + k]!;
    const b = cubics[o + 3 + k]!;
    const c = cubics[o + 6 + k]!;
    const d = cubics[o + 9 + k]!;
    _b[k] = i === 0 ? a : i === 1 ? a + b / 3 : i === 2 ? a + (2 * b) / 3 + c / 3 : a + b + c + d;
  }
}

/** A ball holding points: centre and radius, m. */
export interface Ball {
  readonly x: number;
  readonly y: number;
  readonly z: number;
  readonly r: number;
}

/**
 * Per triangle list (a wisp's, kept by identity while its triangles stay as
 * they are: every brush on key strands leaves them), the ball holding their
 * centroids, with the centroid array it was made from (another head's
 * centroids make another ball).
 */
const rootBalls = new WeakMap<readonly number[], { readonly centroids: Float64Array; readonly ball: Ball }>();

/**
 * Whether any of the triangles' centroids can lie under the brush: false
 * where the ball holding them all misses the cylinder, so the dab need not
 * weigh each of a full head's some twenty thousand wisp triangles.
 */
export function rootsMayReach(c: BrushCylinder, triangles: readonly number[], centroids: Float64Array): boolean {
  const { x, y, z, r } = rootBall(triangles, centroids);
  return ballMayReach(c, x, y, z, r + SLACK);
}

/**
 * m: how far a wisp's member strands spread from its key strand, about: the
 * radius of the ball around its root triangles. Members grow from all of
 * them and follow the key strand's shape, so the wisp's hair fills a tube
 * about this wide around its key strand.
 */
export function wispSpread(triangles: readonly number[], centroids: Float64Array): number {
  return rootBall(triangles, centroids).r;
}

function rootBall(triangles: readonly number[], centroids: Float64Array): Ball {
  let held = rootBalls.get(triangles);
  if (!held || held.centroids !== centroids) {
    held = { centroids, ball: ballAround(triangles, centroids) };
    rootBalls.set(triangles, held);
  }
  return held.ball;
}

function ballAround(triangles: readonly number[], centroids: Float64Array): Ball {
  return ballOf(triangles.length, (i, axis) => centroids[triangles[i]! * 3 + axis]!);
}

/** The ball around `count` points' mean that holds them all; `coordinate(i, axis)` is point i's x, y or z. */
export function ballOf(count: number, coordinate: (i: number, axis: number) => number): Ball {
  let x = 0;
  let y = 0;
  let z = 0;
  for (let i = 0; i < count; i++) {
    x += coordinate(i, 0) / count;
    y += coordinate(i, 1) / count;
    z += coordinate(i, 2) / count;
  }
  let r2 = 0;
  for (let i = 0; i < count; i++) r2 = Math.max(r2, (coordinate(i, 0) - x) ** 2 + (coordinate(i, 1) - y) ** 2 + (coordinate(i, 2) - z) ** 2);
  return { x, y, z, r: Math.sqrt(r2) };
}

/** Whether a ball at (x, y, z) of radius r can hold a point under the brush (within its radius of the line, not beyond its depth). */
function ballMayReach(c: BrushCylinder, x: number, y: number, z: number, r: number): boolean {
  const dx = x - c.cx;
  const dy = y - c.cy;
  const dz = z - c.cz;
  const along = dx * c.ax + dy * c.ay + dz * c.az;
  if (along - r > c.depth) return false;
  return dx * dx + dy * dy + dz * dz - along * along < (c.radius + r) ** 2;
}
