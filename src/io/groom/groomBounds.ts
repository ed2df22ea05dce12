import type { Groom } from './Groom';

/** An axis-aligned box, in the groom's own units. */
export interface Bounds {
  readonly min: readonly [number, number, number];
  readonly max: readonly [number, number, number];
}

/** The box around xyz triples; null when there are none. */
export function pointBounds(xyz: Float32Array): Bounds | null {
  if (xyz.length < 3) return null;
  let x0 = Infinity;
  let y0 = Infinity;
  let z0 = Infinity;
  let x1 = -Infinity;
  let y1 = -Infinity;
  let z1 = -Infinity;
  for (let i = 0; i + 2 < xyz.length; i += 3) {
    const x = xyz[i]!;
    const y = xyz[i + 1]!;
    const z = xyz[i + 2]!;
    if (x < x0) x0 = x;
    if (x > x1) x1 = x;
    if (y < y0) y0 = y;
    if (y > y1) y1 = y;
    if (z < z0) z0 = z;
    if (z > z1) z1 = z;
  }
  return { min: [x0, y0, z0], max: [x1, y1, z1] };
}

/** The box around every point of the groom. */
export function groomBounds(groom: Pick<Groom, 'points'>): Bounds | null {
  return pointBounds(groom.points);
}

/**
 * The root cloud: each strand's first point, xyz per strand. Placing an
 * imported groom fits this to the scalp (FORMATS.md, units and placement),
 * since the roots are what must land on the head.
 */
export function groomRoots(groom: Pick<Groom, 'strandCount' | 'firstPoint' | 'points'>): Float32Array {
  const roots = new Float32Array(groom.strandCount * 3);
  for (let s = 0; s < groom.strandCount; s++) {
    const p = groom.firstPoint[s]! * 3;
    roots[s * 3] = groom.points[p]!;
    roots[s * 3 + 1] = groom.points[p + 1]!;
    roots[s * 3 + 2] = groom.points[p + 2]!;
  }
  return roots;
}

/** The box around the roots. */
export function rootBounds(groom: Pick<Groom, 'strandCount' | 'firstPoint' | 'points'>): Bounds | null {
  return pointBounds(groomRoots(groom));
}

/** The centre of a box and its largest side: what a fit to the head starts from. */
export function boundsCentreAndSize(bounds: Bounds): { centre: [number, number, number]; size: number } {
  const { min, max } = bounds;
  return {
    centre: [(min[0] + max[0]) / 2, (min[1] + max[1]) / 2, (min[2] + max[2]) / 2],
    size: Math.max(max[0] - min[0], max[1] - min[1], max[2] - min[2]),
  };
}
