import { distanceAt, pushOutOfHead } from '../geometry/head/DistanceGrid';
import type { HeadMesh } from '../geometry/head/HeadMesh';
import { centripetalCatmullRom } from '../geometry/spline/catmullRom';
import { rotationMinimizingFrames } from '../geometry/spline/rotationMinimizingFrames';
import { sampleByArcLength } from '../geometry/spline/sampleByArcLength';
import { defaultKeyStrand, KEY_STRAND_CLEARANCE } from './defaultKeyStrand';
import type { Vec3, Wisp } from './HairStyle';
import { LIMITS } from './limits';
import { fromRootFrame, rootFrame, toRootFrame } from './rootFrame';
import { triangleCentroid } from './scalpAnchor';

/** How many of the nearest wisps a new key strand takes its shape from. */
export const NEIGHBOURS = 4;
/** Samples at even arc length a shape is read at: a 30 cm strand every 2.4 mm, where the chord strays from the curve by microns. */
const SAMPLES = 128;
/** m: a root closer than this counts as this close, so one neighbour on top of the anchor cannot take an infinite weight. */
const NEAREST = 1e-3;
const PUSH_TO = KEY_STRAND_CLEARANCE + 0.001;
/**
 * m: a key strand within this of the combed default everywhere is unshaped.
 * Documents keep control points on a 10 µm grid (precision.ts), so a
 * default strand read back from one is up to 9 µm off at each control
 * point; this leaves room for that and for reading between samples.
 */
const UNSHAPED = 5e-5;

/**
 * A key strand read in its root frame ([along, across, normal], m): its
 * control points, where each lies along it (fraction of its arc length),
 * and even-arc-length samples to read any other fraction from.
 */
interface Shape {
  readonly points: readonly Vec3[];
  readonly fractions: readonly number[];
  /** SAMPLES points, xyz, at arc length k / (SAMPLES − 1) of the whole. */
  readonly samples: Float64Array;
  /** Per sample, the rotation-minimising frame along the strand, started from the root frame's across: tangent, normal, binormal (xyz each). */
  readonly frames: Float64Array;
}

function shapeOf(points: readonly Vec3[]): Shape {
  const curve = centripetalCatmullRom(points.flat());
  const { positions, params, tangents } = sampleByArcLength(curve, SAMPLES);
  const { normals, binormals } = rotationMinimizingFrames(positions, tangents, SAMPLES, [0, 1, 0]);
  const frames = new Float64Array(SAMPLES * 9);
  for (let k = 0; k < SAMPLES; k++) {
    frames.set(tangents.subarray(k * 3, k * 3 + 3), k * 9);
    frames.set(normals.subarray(k * 3, k * 3 + 3), k * 9 + 3);
    frames.set(binormals.subarray(k * 3, k * 3 + 3), k * 9 + 6);
  }
  // Each control point's fraction: its knot found among the samples' parameters, interpolated.
  const fractions = points.map((_, i) => {
    const knot = curve.knots[i + 1]!;
    let k = 1;
    while (k < SAMPLES - 1 && params[k]! < knot) k++;
    const span = params[k]! - params[k - 1]!;
    const f = span > 0 ? (knot - params[k - 1]!) / span : 0;
    return Math.min(1, Math.max(0, (k - 1 + f) / (SAMPLES - 1)));
  });
  fractions[0] = 0;
  fractions[fractions.length - 1] = 1;
  return { points, fractions, samples: Float64Array.from(positions), frames };
}

/** The point `f` (0..1) of the way along a shape by arc length, into out[0..2]. */
function readAt(shape: Shape, f: number, out: number[]): void {
  const x = Math.min(1, Math.max(0, f)) * (SAMPLES - 1);
  const k = Math.min(SAMPLES - 2, Math.floor(x));
  const u = x - k;
  const s = shape.samples;
  for (let c = 0; c < 3; c++) out[c] = s[k * 3 + c]! * (1 - u) + s[k * 3 + 3 + c]! * u;
}

/** m: the farthest two shapes' samples at the same fraction of arc length lie apart. */
function apart(a: Shape, b: Shape): number {
  let most = 0;
  for (let k = 0; k < SAMPLES * 3; k += 3) {
    const d = Math.hypot(a.samples[k]! - b.samples[k]!, a.samples[k + 1]! - b.samples[k + 1]!, a.samples[k + 2]! - b.samples[k + 2]!);
    if (d > most) most = d;
  }
  return most;
}

/** The sample nearest fraction f. */
const sampleAt = (f: number): number => Math.round(Math.min(1, Math.max(0, f)) * (SAMPLES - 1));

/** d (xyz) in the strand frame of `shape` at sample k, into out: [along the strand, normal, binormal]. */
function intoFrame(shape: Shape, k: number, d: readonly number[], out: number[]): void {
  const F = shape.frames;
  for (let r = 0; r < 3; r++) out[r] = d[0]! * F[k * 9 + r * 3]! + d[1]! * F[k * 9 + r * 3 + 1]! + d[2]! * F[k * 9 + r * 3 + 2]!;
}

/** The inverse of intoFrame: frame coordinates c back to xyz, into out. */
function outOfFrame(shape: Shape, k: number, c: readonly number[], out: number[]): void {
  const F = shape.frames;
  for (let x = 0; x < 3; x++) out[x] = c[0]! * F[k * 9 + x]! + c[1]! * F[k * 9 + 3 + x]! + c[2]! * F[k * 9 + 6 + x]!;
}

const local = (head: HeadMesh, anchor: number, keyStrand: readonly Vec3[]): Vec3[] => {
  const frame = rootFrame(head, anchor);
  const root = keyStrand[0]!;
  return keyStrand.map((p) => toRootFrame(frame, root, p));
};

/** A wisp as a neighbour: its root, its shape, and the shape a new wisp there would start with (what the stylist changed is the difference). */
interface Neighbour {
  readonly wisp: Wisp;
  readonly root: Vec3;
  shape?: Shape;
  combed?: Shape;
  /** Whether its key strand differs from the combed default at its anchor by more than the document's grid can explain. */
  shaped?: boolean;
}

/**
 * The key strands of a style's wisps, ready to shape new wisps from: each
 * new key strand continues the shapes of the NEIGHBOURS wisps whose roots
 * are nearest its anchor. Build one per document (the shapes are read once).
 */
export class NeighbourShapes {
  private readonly neighbours: Neighbour[];
  private readonly combed = new Map<number, Shape>();

  /** `wisps`: the wisps new ones take their shape from (a style's wisps, on `head`). */
  constructor(
    private readonly head: HeadMesh,
    wisps: readonly Wisp[],
    private readonly k = NEIGHBOURS,
  ) {
    this.neighbours = wisps.map((wisp) => ({ wisp, root: wisp.keyStrand[0]! }));
  }

  /**
   * The key strand for a new wisp anchored on triangle `anchor` (head space,
   * m; the root exactly on its centroid), from the k wisps whose roots are
   * nearest it. Each neighbour is read in its root frame as the combed
   * default there (defaultKeyStrand) plus what its stylist changed, point
   * by point at the same fractions of arc length; the change at each
   * fraction is taken in the rotation-minimising frame of the combed strand
   * there (started from the root frame), blended over the neighbours with
   * inverse squared root-distance weights, and laid the same way along the
   * combed default at the anchor, in the anchor's root frame. So unshaped
   * neighbours give the combed default, which falls with gravity wherever
   * it grows, and a shaped one passes its length and lie on to the wisps
   * around it, fading among the others with distance; hair lengthened
   * downwards on the side of the head hangs down the back from the crown
   * instead of standing out behind it, as a shape carried rigidly in the
   * root frame would. The control points sit at the nearest neighbour's
   * fractions of its length. Points closer than KEY_STRAND_CLEARANCE to the
   * skin are pushed out and the strand after them follows (it drapes).
   * With no neighbours, or a shape that cannot be pushed clear, the combed
   * default.
   */
  keyStrandAt(anchor: number): Vec3[] {
    const head = this.head;
    if (this.neighbours.length === 0) return defaultKeyStrand(head, anchor);
    const root = triangleCentroid(head, anchor);
    const nearest = this.nearest(root);
    const here = this.combedShape(anchor);
    for (const { neighbour: n } of nearest) {
      // Read only when first needed: a Fill or a new wisp meets a few of a style's wisps, not all.
      n.shape ??= shapeOf(local(head, n.wisp.triangles[0]!, n.wisp.keyStrand));
      n.combed ??= this.combedShape(n.wisp.triangles[0]!);
      n.shaped ??= apart(n.shape, n.combed) > UNSHAPED;
    }
    // Neighbours as they grew: the combed default here, exactly (as createWisp always gave).
    if (!nearest.some(({ neighbour }) => neighbour.shaped)) return defaultKeyStrand(head, anchor);
    const first = nearest[0]!.neighbour;
    const totalWeight = nearest.reduce((sum, n) => sum + n.weight, 0);
    const a = [0, 0, 0];
    const b = [0, 0, 0];
    const d = [0, 0, 0];
    const e = [0, 0, 0];
    const target = first.shape!.fractions.map((f, i): Vec3 => {
      if (i === 0) return [0, 0, 0];
      const k = sampleAt(f);
      readAt(here, f, a);
      const p = [a[0]!, a[1]!, a[2]!];
      for (const { neighbour, weight } of nearest) {
        const w = weight / totalWeight;
        // The nearest neighbour's own control points rather than a reading between samples: its corners stay sharp.
        if (neighbour === first) {
          const q = neighbour.shape!.points[i]!;
          b[0] = q[0];
          b[1] = q[1];
          b[2] = q[2];
        } else readAt(neighbour.shape!, f, b);
        readAt(neighbour.combed!, f, a);
        for (let c = 0; c < 3; c++) d[c] = b[c]! - a[c]!;
        // What the stylist changed, read in the frame of the neighbour's combed strand there, laid along the combed strand here.
        intoFrame(neighbour.combed!, k, d, e);
        outOfFrame(here, k, e, d);
        for (let c = 0; c < 3; c++) p[c] = p[c]! + w * d[c]!;
      }
      return [p[0]!, p[1]!, p[2]!];
    });
    const frame = rootFrame(head, anchor);
    return drape(head, target.map((l, i) => (i === 0 ? root : fromRootFrame(frame, root, l)))) ?? defaultKeyStrand(head, anchor);
  }

  /** The k wisps whose roots are nearest `p`, nearest first, with inverse squared distance weights; ties go to the earlier wisp. */
  private nearest(p: Vec3): Array<{ neighbour: Neighbour; weight: number }> {
    const found: Array<{ neighbour: Neighbour; distance: number }> = [];
    for (const neighbour of this.neighbours) {
      const r = neighbour.root;
      const distance = Math.hypot(r[0] - p[0], r[1] - p[1], r[2] - p[2]);
      if (found.length === this.k && distance >= found[found.length - 1]!.distance) continue;
      let at = found.length;
      while (at > 0 && found[at - 1]!.distance > distance) at--;
      found.splice(at, 0, { neighbour, distance });
      if (found.length > this.k) found.pop();
    }
    return found.map(({ neighbour, distance }) => ({ neighbour, weight: 1 / Math.max(distance, NEAREST) ** 2 }));
  }

  /** The combed default key strand at `anchor` as a shape in its root frame (cached per anchor). */
  private combedShape(anchor: number): Shape {
    let shape = this.combed.get(anchor);
    if (!shape) {
      shape = shapeOf(local(this.head, anchor, defaultKeyStrand(this.head, anchor)));
      this.combed.set(anchor, shape);
    }
    return shape;
  }
}

/**
 * `points` (head space, point 0 the root) with every later point kept at
 * least KEY_STRAND_CLEARANCE from the skin: from the first point that is
 * too close, each segment is laid from where the one before ended, pushed
 * out and put back at its own length, so the strand drapes over the scalp
 * the way defaultKeyStrand's does. Points before any push stay exactly as
 * given. Null where a point cannot be pushed clear or two points end up
 * closer than the spline allows.
 */
function drape(head: HeadMesh, points: readonly Vec3[]): Vec3[] | null {
  const grid = head.distance;
  const out: Vec3[] = [points[0]!];
  let moved = false;
  for (let i = 1; i < points.length; i++) {
    const q = points[i]!;
    const from = out[i - 1]!;
    const seg: Vec3 = [q[0] - points[i - 1]![0], q[1] - points[i - 1]![1], q[2] - points[i - 1]![2]];
    let p: Vec3 = moved ? [from[0] + seg[0], from[1] + seg[1], from[2] + seg[2]] : q;
    if (distanceAt(grid, p[0], p[1], p[2]) < KEY_STRAND_CLEARANCE) {
      moved = true;
      const length = Math.hypot(seg[0], seg[1], seg[2]);
      const pushed = pushedOut(head, p);
      if (!pushed) return null;
      const d: Vec3 = [pushed[0] - from[0], pushed[1] - from[1], pushed[2] - from[2]];
      const l = Math.hypot(d[0], d[1], d[2]);
      if (!(l > 0)) return null;
      p = pushedOut(head, [from[0] + (d[0] / l) * length, from[1] + (d[1] / l) * length, from[2] + (d[2] / l) * length]) ?? pushed;
    }
    if (p.some((x) => !(Math.abs(x) <= LIMITS.maxCoordinate))) return null;
    if (Math.hypot(p[0] - from[0], p[1] - from[1], p[2] - from[2]) < LIMITS.minControlPointSpacing * 2) return null;
    out.push(p);
  }
  return out;
}

/** p moved to PUSH_TO above the skin, or null where the push fails or stops short. */
function pushedOut(head: HeadMesh, p: Vec3): Vec3 | null {
  const xyz = Float64Array.of(p[0], p[1], p[2]);
  if (!pushOutOfHead(head.distance, xyz, 0, PUSH_TO)) return null;
  if (distanceAt(head.distance, xyz[0]!, xyz[1]!, xyz[2]!) < KEY_STRAND_CLEARANCE) return null;
  return [xyz[0]!, xyz[1]!, xyz[2]!];
}

/** The key strand for a new wisp on `anchor` from the NEIGHBOURS nearest of `wisps` (NeighbourShapes.keyStrandAt); defaultKeyStrand when there are none. */
export function keyStrandFromNeighbours(head: HeadMesh, wisps: readonly Wisp[], anchor: number): Vec3[] {
  return new NeighbourShapes(head, wisps).keyStrandAt(anchor);
}
