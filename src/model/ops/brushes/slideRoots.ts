import { distanceAt, pushOutOfHead } from '../../../geometry/head/DistanceGrid';
import { triangleCount, type HeadMesh } from '../../../geometry/head/HeadMesh';
import { CentroidGrid } from '../../../geometry/mesh/CentroidGrid';
import { deepFreeze } from '../../deepFreeze';
import { densityAt, expectedStrandCount } from '../../density';
import type { HairStyle, Vec3, Wisp } from '../../HairStyle';
import { LIMITS } from '../../limits';
import { OpError } from '../OpError';
import { requireHead, requireNumber, requirePoint, requireSpacing } from '../opChecks';
import type { StrokeDab } from './BrushDab';

const OP = 'slideRoots';

/** m: how far out of the skin a slid key strand's points (after the root) are kept. */
export const SLIDE_CLEARANCE = 0.002;

/**
 * The Slide brush: moves the roots of the wisps under the brush along the
 * scalp by the stroke's last step, each wisp's triangles with it.
 *
 * A wisp is under the brush where its root lies within `radius` of the
 * brush line through `previous` (where the step began, so a root is moved
 * from where it was seen) and not more than `depth` behind it. It moves by
 * (center − previous) × strength × (1 − (d/r)²)², d its root's distance from
 * the line. Its new anchor is the triangle of the head nearest the old
 * anchor's centroid so moved; its other triangles are the scalp triangles,
 * free of other wisps, whose centroids moved back as far are nearest one of
 * its old ones (the patch translated and laid on the mesh again), in the
 * order of the triangles they came from, the anchor first. A wisp whose
 * anchor would stay, leave the scalp or land on another wisp does not move
 * at all: a step shorter than a triangle must not wear it away.
 *
 * The key strand goes with its root, translated, then each point after the
 * root kept SLIDE_CLEARANCE out of the skin (a translation along a chord of
 * the curved head sinks the far points into it). A wisp whose strand cannot
 * be kept clear, or apart, stays where it was. Triangles of wisps not under
 * the brush are never taken: a sliding wisp loses what would overlap them.
 * A stroke that would grow more strands than LIMITS.totalStrands does
 * nothing. Returns the same style when nothing moves.
 */
export function slideRoots(style: HairStyle, dab: StrokeDab): HairStyle {
  const { head } = dab;
  requireHead(OP, style, head);
  const center = requirePoint(OP, 'center', dab.center);
  const previous = requirePoint(OP, 'previous', dab.previous);
  const axis = requirePoint(OP, 'axis', dab.axis);
  const radius = requireNumber(OP, 'radius', dab.radius, 0, LIMITS.maxCoordinate);
  const strength = requireNumber(OP, 'strength', dab.strength, 0, 1);
  const depth = requireNumber(OP, 'depth', dab.depth ?? radius + 0.01, 0, Infinity);
  const axisLength = Math.hypot(axis[0], axis[1], axis[2]);
  if (!(axisLength > 0)) throw new OpError(OP, 'the brush axis must be a non-zero vector');
  const step: Vec3 = [center[0] - previous[0], center[1] - previous[1], center[2] - previous[2]];
  if (strength === 0 || radius === 0 || (step[0] === 0 && step[1] === 0 && step[2] === 0)) return style;

  const sliding = wispsUnderBrush(style.wisps, previous, axis, axisLength, radius, depth, strength, step);
  if (sliding.length === 0) return style;
  // Front to back along the step: the leading wisps move first and clear the
  // ground the ones behind them move onto (a wisp's old triangles stay its
  // own, and block the others, until it has moved).
  sliding.sort((a, b) => b.lead - a.lead);

  const support = slideSupport(head);
  const { owner } = support;
  owner.fill(-1);
  style.wisps.forEach((wisp, w) => {
    for (const t of wisp.triangles) owner[t] = w;
  });

  let wisps: Wisp[] | null = null;
  let strandChange = 0;
  for (const { index, shift } of sliding) {
    const wisp = style.wisps[index]!;
    const moved = slideWisp(head, support, wisp, index, shift);
    if (!moved) continue;
    for (const t of wisp.triangles) if (owner[t] === index) owner[t] = -1;
    for (const t of moved.triangles) owner[t] = index;
    strandChange += strandWeight(style, head, moved.triangles) - strandWeight(style, head, wisp.triangles);
    wisps ??= style.wisps.slice();
    wisps[index] = moved;
  }
  if (!wisps) return style;
  const next: HairStyle = { ...style, wisps };
  // Only a slide that adds area (or moves onto denser triangles) can break the budget: only then is the whole style counted.
  if (strandChange > 0 && expectedStrandCount(next, head) > LIMITS.totalStrands) return style;
  return deepFreeze(next);
}

interface SlidingWisp {
  readonly index: number;
  /** m: how far its triangles move. */
  readonly shift: Vec3;
  /** Its root's position along the step: larger is further ahead. */
  readonly lead: number;
}

function wispsUnderBrush(
  wisps: readonly Wisp[],
  previous: Vec3,
  axis: Vec3,
  axisLength: number,
  radius: number,
  depth: number,
  strength: number,
  step: Vec3,
): SlidingWisp[] {
  const [ax, ay, az] = [axis[0] / axisLength, axis[1] / axisLength, axis[2] / axisLength];
  const r2 = radius * radius;
  const out: SlidingWisp[] = [];
  wisps.forEach((wisp, index) => {
    const root = wisp.keyStrand[0]!;
    const vx = root[0] - previous[0];
    const vy = root[1] - previous[1];
    const vz = root[2] - previous[2];
    const along = vx * ax + vy * ay + vz * az;
    if (along > depth) return;
    const off2 = vx * vx + vy * vy + vz * vz - along * along;
    if (!(off2 < r2)) return;
    const falloff = 1 - off2 / r2;
    const s = strength * falloff * falloff;
    const shift: Vec3 = [step[0] * s, step[1] * s, step[2] * s];
    out.push({ index, shift, lead: root[0] * step[0] + root[1] * step[1] + root[2] * step[2] });
  });
  return out;
}

/** The wisp moved by `shift`, or null where it stays (see slideRoots). Reads `owner`, does not write it. */
function slideWisp(head: HeadMesh, support: SlideSupport, wisp: Wisp, index: number, shift: Vec3): Wisp | null {
  const { grid, owner, tested, inWisp, place } = support;
  const adjacency = head.topology.adjacency;
  const mask = head.scalpMask;
  const free = (t: number): boolean => mask[t] === 1 && (owner[t] === -1 || owner[t] === index);
  const first = wisp.triangles[0]!;
  const c = head.topology.centroids;
  const [sx, sy, sz] = shift;
  /** The triangle nearest where `t`'s centroid goes, `sign` 1 forward, −1 back. */
  const moved = (t: number, sign: number): number => grid.nearest(c[t * 3]! + sign * sx, c[t * 3 + 1]! + sign * sy, c[t * 3 + 2]! + sign * sz);

  const anchor = moved(first, 1);
  if (anchor === first || !free(anchor)) return null;
  const keyStrand = slidKeyStrand(head, wisp.keyStrand, anchor);
  if (!keyStrand) return null;

  // The new triangles are those whose centroid, moved back, is nearest one of
  // the old: the wisp's patch translated and laid on the mesh again. Mapping
  // each old triangle forward instead lets two land on one and loses the
  // other (a lone wisp kept a third of its area after a 3.6 cm stroke).
  // A fresh stamp marks this wisp's triangles and tests without clearing the arrays (a head's worth) each time.
  const stamp = ++support.stamp;
  wisp.triangles.forEach((t, i) => {
    inWisp[t] = stamp;
    place[t] = i;
  });
  const picked = [anchor];
  /** Per picked triangle, the place in the old list of the triangle it came from (the anchor: −1, first). */
  const from = [-1];
  tested[anchor] = stamp;
  const test = (t: number): void => {
    if (t < 0 || tested[t] === stamp) return;
    tested[t] = stamp;
    if (!free(t)) return;
    const back = moved(t, -1);
    if (inWisp[back] !== stamp) return;
    picked.push(t);
    from.push(place[back]!);
  };
  // Seeded by each old triangle's image, so a patch in pieces finds every piece; grown across edges from there.
  for (const t of wisp.triangles) test(moved(t, 1));
  for (let i = 0; i < picked.length; i++) {
    const t = picked[i]!;
    test(adjacency[t * 3]!);
    test(adjacency[t * 3 + 1]!);
    test(adjacency[t * 3 + 2]!);
  }
  // In the order of the triangles they came from: the anchor first, the rest as the wisp listed them.
  const order = picked.map((_, i) => i).sort((a, b) => from[a]! - from[b]! || picked[a]! - picked[b]!);
  const triangles = order.map((i) => picked[i]!);
  if (triangles.length > LIMITS.trianglesPerWisp) return null;
  return { ...wisp, triangles, keyStrand };
}

const _point = new Float64Array(3);

/** The key strand with its root on `anchor`'s centroid and the rest translated with it, kept out of the skin; null where it cannot be. */
function slidKeyStrand(head: HeadMesh, keyStrand: readonly Vec3[], anchor: number): Vec3[] | null {
  const c = head.topology.centroids;
  const root: Vec3 = [c[anchor * 3]!, c[anchor * 3 + 1]!, c[anchor * 3 + 2]!];
  const from = keyStrand[0]!;
  const dx = root[0] - from[0];
  const dy = root[1] - from[1];
  const dz = root[2] - from[2];
  const grid = head.distance;
  const m = LIMITS.maxCoordinate;
  const out: Vec3[] = [root];
  for (let i = 1; i < keyStrand.length; i++) {
    const p = keyStrand[i]!;
    _point[0] = p[0] + dx;
    _point[1] = p[1] + dy;
    _point[2] = p[2] + dz;
    if (distanceAt(grid, _point[0], _point[1], _point[2]) < SLIDE_CLEARANCE) {
      if (!pushOutOfHead(grid, _point, 0, SLIDE_CLEARANCE)) return null;
      if (distanceAt(grid, _point[0], _point[1], _point[2]) < SLIDE_CLEARANCE) return null;
    }
    if (Math.abs(_point[0]) > m || Math.abs(_point[1]) > m || Math.abs(_point[2]) > m) return null;
    out.push([_point[0], _point[1], _point[2]]);
  }
  try {
    requireSpacing(OP, out);
  } catch (error) {
    if (error instanceof OpError) return null; // pushed together: this wisp stays
    throw error;
  }
  return out;
}

/** Σ density · area over `triangles`: what they add to the strand count, before densityScale. */
function strandWeight(style: HairStyle, head: HeadMesh, triangles: readonly number[]): number {
  const areas = head.topology.areas;
  let total = 0;
  for (const t of triangles) total += densityAt(style.density, t) * areas[t]!;
  return total;
}

/**
 * The triangle of the head whose centroid is nearest (x, y, z). Searches
 * every triangle, not only the scalp, so that a point moved past the
 * hairline finds the face there rather than the scalp's edge.
 */
export function nearestHeadTriangle(head: HeadMesh, x: number, y: number, z: number): number {
  return slideSupport(head).grid.nearest(x, y, z);
}

/** What slideRoots keeps per head: built once, reused by every dab of every stroke. */
interface SlideSupport {
  readonly grid: CentroidGrid;
  /** Per triangle, the index of the wisp using it or −1: rewritten each dab. */
  readonly owner: Int32Array;
  /** Per triangle, the stamp of the sliding wisp that last tested it as a target… */
  readonly tested: Uint32Array;
  /** …and that last held it, at `place` in its list. */
  readonly inWisp: Uint32Array;
  readonly place: Int32Array;
  stamp: number;
}

const supports = new WeakMap<HeadMesh, SlideSupport>();

function slideSupport(head: HeadMesh): SlideSupport {
  let support = supports.get(head);
  if (!support) {
    const count = triangleCount(head);
    support = {
      grid: new CentroidGrid(head.topology.centroids, head.topology.areas),
      owner: new Int32Array(count),
      tested: new Uint32Array(count),
      inWisp: new Uint32Array(count),
      place: new Int32Array(count),
      stamp: 0,
    };
    supports.set(head, support);
  }
  // Wrapping after 4 billion wisps would let an old stamp read as this one's.
  if (support.stamp > 0xfffffff0) {
    support.tested.fill(0);
    support.inWisp.fill(0);
    support.stamp = 0;
  }
  return support;
}
