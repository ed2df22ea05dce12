/**
 * Where hair grows on the mannequin: above a hairline that runs across the
 * forehead, recedes a little at the temples, drops in front of each ear as
 * a sideburn, arcs over and behind the ear, and falls to the nape.
 *
 * The hairline is a height y(θ) over the azimuth θ around the vertical axis
 * through the cranium (θ = 0 straight ahead, π straight behind), plus an
 * exclusion around each ear. It depends on |x| only, so it is symmetric.
 */

const AXIS_Z = -0.012; // the vertical axis the azimuth is measured around

/** Hairline height (metres) at azimuth θ (radians, 0 … π), as knots for a smooth curve. */
const HAIRLINE_KNOTS: ReadonlyArray<readonly [number, number]> = [
  [0, 0.077], // forehead centre
  [0.35, 0.079],
  [0.6, 0.072], // temple corner
  [0.82, 0.05],
  [0.98, 0.024],
  [1.05, 0.0], // in front of the sideburn the face begins
  [1.11, -0.022], // sideburn
  [1.42, -0.022],
  [1.75, -0.03], // behind the ear
  [2.2, -0.052],
  [2.7, -0.068],
  [Math.PI, -0.072], // nape
];

/** Monotone cubic (Fritsch–Carlson) through the knots, so the line never overshoots into the face. */
function hairlineHeight(theta: number): number {
  const knots = HAIRLINE_KNOTS;
  const last = knots.length - 1;
  if (theta <= knots[0]![0]) return knots[0]![1];
  if (theta >= knots[last]![0]) return knots[last]![1];
  let i = 0;
  while (theta > knots[i + 1]![0]) i++;
  const slope = (k: number): number => (knots[k + 1]![1] - knots[k]![1]) / (knots[k + 1]![0] - knots[k]![0]);
  const tangent = (k: number): number => {
    if (k === 0) return 0;
    if (k === last) return 0;
    const s0 = slope(k - 1);
    const s1 = slope(k);
    return s0 * s1 <= 0 ? 0 : (2 * s0 * s1) / (s0 + s1);
  };
  const [t0, y0] = knots[i]!;
  const [t1, y1] = knots[i + 1]!;
  const span = t1 - t0;
  const u = (theta - t0) / span;
  const u2 = u * u;
  const u3 = u2 * u;
  return (
    (2 * u3 - 3 * u2 + 1) * y0 +
    (u3 - 2 * u2 + u) * span * tangent(i) +
    (-2 * u3 + 3 * u2) * y1 +
    (u3 - u2) * span * tangent(i + 1)
  );
}

// The bare band around each ear: an ellipse in the side view, around the ear's root.
const EAR_Y = 0.0;
const EAR_Z = -0.012;
const EAR_HALF_HEIGHT = 0.04;
const EAR_HALF_DEPTH = 0.025;
const EAR_MIN_X = 0.045;

/** True where a point on the mannequin's skin grows hair. */
export function isScalpPoint(x: number, y: number, z: number): boolean {
  const ax = Math.abs(x);
  const theta = Math.atan2(ax, z - AXIS_Z);
  if (y < hairlineHeight(theta)) return false;
  if (ax > EAR_MIN_X) {
    const ey = (y - EAR_Y) / EAR_HALF_HEIGHT;
    const ez = (z - EAR_Z) / EAR_HALF_DEPTH;
    if (ey * ey + ez * ez < 1) return false;
  }
  return true;
}
