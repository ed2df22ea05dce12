import { centripetalCatmullRom, curveEnd, evaluateCurve } from '../geometry/spline/catmullRom';
import type { HeadMesh } from '../geometry/head/HeadMesh';
import type { HairStyle, Vec3, Wisp } from '../model/HairStyle';

const owners = new WeakMap<HairStyle, Int32Array>();

/** Per head triangle, the index of the wisp that grows on it, or −1 (cached per document). */
export function triangleOwners(style: HairStyle, head: HeadMesh): Int32Array {
  let owner = owners.get(style);
  if (!owner) {
    owner = new Int32Array(head.indices.length / 3).fill(-1);
    style.wisps.forEach((wisp, w) => {
      for (const t of wisp.triangles) owner![t] = w;
    });
    owners.set(style, owner);
  }
  return owner;
}

const samples = new WeakMap<Wisp, Vec3[]>();

/** Points along a wisp's key strand curve, for picking it on screen (cached per wisp object). */
export function keyStrandSamples(wisp: Wisp, count = 24): Vec3[] {
  let points = samples.get(wisp);
  if (!points) {
    const curve = centripetalCatmullRom(wisp.keyStrand.flat());
    const end = curveEnd(curve);
    const p = new Float64Array(3);
    points = [];
    for (let i = 0; i < count; i++) {
      evaluateCurve(curve, (i / (count - 1)) * end, p);
      points.push([p[0]!, p[1]!, p[2]!]);
    }
    samples.set(wisp, points);
  }
  return points;
}

/** Where a new control point goes when inserted after `index`: halfway along the curve to the next, or beyond the tip. */
export function insertionPoint(keyStrand: readonly Vec3[], index: number): Vec3 {
  const n = keyStrand.length;
  if (index >= n - 1) {
    // Past the tip, continuing the last segment by half its length.
    const a = keyStrand[n - 2]!;
    const b = keyStrand[n - 1]!;
    return [b[0] + (b[0] - a[0]) / 2, b[1] + (b[1] - a[1]) / 2, b[2] + (b[2] - a[2]) / 2];
  }
  const curve = centripetalCatmullRom(keyStrand.flat());
  const t = (curve.knots[index + 1]! + curve.knots[index + 2]!) / 2;
  const p = new Float64Array(3);
  evaluateCurve(curve, t, p);
  return [p[0]!, p[1]!, p[2]!];
}
