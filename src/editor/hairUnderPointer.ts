import { Matrix4, Vector3, type PerspectiveCamera } from 'three';
import { centripetalCatmullRom } from '../geometry/spline/catmullRom';
import { sampleByArcLength } from '../geometry/spline/sampleByArcLength';
import type { Vec3, Wisp } from '../model/HairStyle';
import { ballOf, type Ball } from '../model/ops/brushes/brushReach';

/** Samples along each key strand that picking looks at: a few per centimetre of a typical strand. */
const SAMPLES = 24;

/** A key strand's spline samples (xyz), and a ball around them all. */
interface StrandSamples extends Ball {
  readonly points: Float64Array;
}

/** Spline samples of a key strand, kept while the key strand (an immutable array) lives. */
const samplesOf = new WeakMap<readonly Vec3[], StrandSamples>();

function keyStrandSamples(keyStrand: readonly Vec3[]): StrandSamples {
  let samples = samplesOf.get(keyStrand);
  if (!samples) {
    const points = sampleByArcLength(centripetalCatmullRom(keyStrand.flat()), SAMPLES).positions.slice();
    const { x, y, z, r } = ballOf(points.length / 3, (i, axis) => points[i * 3 + axis]!);
    // Rounding to spare: the ball must hold every sample.
    samples = { points, x, y, z, r: r * (1 + 1e-9) + 1e-9 };
    samplesOf.set(keyStrand, samples);
  }
  return samples;
}

/** Samples the key strands `strands` for picking ahead of the pointer move that will look at them (see sampleAhead). */
export function samplePickingAhead(strands: Iterable<readonly Vec3[]>): void {
  for (const keyStrand of strands) keyStrandSamples(keyStrand);
}

const viewProjection = new Matrix4();
const pointerRay = new Vector3();

/**
 * How far from the camera the nearest hair under a brush at (x, y) CSS
 * pixels is: the closest key-strand sample whose projection lies within the
 * ring (`reach(depth)` CSS px wide at that sample's depth) widened by how
 * far the wisp's members spread around it (`spread`, m: the hair seen is
 * mostly members, not the one key strand), or
 * null with none there. Lets a brush land on the hair the user sees — a
 * fringe in front of the face, hair hanging off the head's outline —
 * rather than only on the skin beneath.
 */
export function hairDepthUnder(camera: PerspectiveCamera, width: number, height: number, wisps: readonly Wisp[], x: number, y: number, reach: (depth: number) => number, spread: (wisp: Wisp) => number = () => 0): number | null {
  camera.updateMatrixWorld();
  const m = viewProjection.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse).elements;
  const [cx, cy, cz] = [camera.position.x, camera.position.y, camera.position.z];
  // CSS px a metre spans at unit depth.
  const focal = height / 2 / Math.tan((camera.fov * Math.PI) / 360);
  const p = camera.projectionMatrix.elements;
  // CSS px a radian spans at least, anywhere in view: the projection never shrinks angles below this (its scale grows off the axis).
  const leastFocal = 0.5 * Math.min(width * p[0]!, height * p[5]!);
  const ray = pointerRay.set((x / width) * 2 - 1, 1 - (y / height) * 2, 0.5).unproject(camera).sub(camera.position).normalize();
  let best: number | null = null;
  for (const wisp of wisps) {
    const samples = keyStrandSamples(wisp.keyStrand);
    const around = spread(wisp) * focal;
    if (missed(samples, cx, cy, cz, ray, leastFocal, reach, around)) continue;
    const s = samples.points;
    for (let i = 0; i < s.length; i += 3) {
      const px = s[i]!;
      const py = s[i + 1]!;
      const pz = s[i + 2]!;
      const w = m[3]! * px + m[7]! * py + m[11]! * pz + m[15]!;
      if (w <= 0) continue;
      const sx = ((m[0]! * px + m[4]! * py + m[8]! * pz + m[12]!) / w + 1) * 0.5 * width;
      const sy = (1 - (m[1]! * px + m[5]! * py + m[9]! * pz + m[13]!) / w) * 0.5 * height;
      const depth = Math.hypot(px - cx, py - cy, pz - cz);
      const r = reach(depth) + around / depth;
      if ((sx - x) ** 2 + (sy - y) ** 2 > r * r) continue;
      if (best === null || depth < best) best = depth;
    }
  }
  return best;
}

/**
 * Whether no sample in the ball can be under the ring: a wisp far from the
 * pointer is passed over without projecting its samples. The angle from
 * the pointer's ray to the ball, times the least CSS px a radian spans,
 * is no more than how far on screen any sample in the ball lands from the
 * pointer; the ring is widest at the ball's nearest depth (reach and the
 * spread's share both shrink with depth). A pixel to spare.
 */
function missed(ball: StrandSamples, cx: number, cy: number, cz: number, ray: Vector3, leastFocal: number, reach: (depth: number) => number, around: number): boolean {
  const vx = ball.x - cx;
  const vy = ball.y - cy;
  const vz = ball.z - cz;
  const distance = Math.hypot(vx, vy, vz);
  if (!(distance > 2 * ball.r)) return false;
  const cos = Math.min(1, Math.max(-1, (vx * ray.x + vy * ray.y + vz * ray.z) / distance));
  const apart = Math.acos(cos) - Math.asin(ball.r / distance);
  if (!(apart > 0) || apart >= Math.PI / 2) return false;
  const nearest = distance - ball.r;
  return leastFocal * apart > reach(nearest) + around / nearest + 1;
}
