import { triangleCount, type HeadMesh } from '../../geometry/head/HeadMesh';
import { expectedStrandCount } from '../density';
import type { HairStyle, Vec3, Wisp, WispId } from '../HairStyle';
import { LIMITS } from '../limits';
import { OpError } from './OpError';

/**
 * The light argument checks ops share: enough that an op never makes a
 * document the validator would refuse, without the validator's care for
 * hostile input (op arguments come from our own tools).
 */

export function requireNumber(op: string, label: string, x: unknown, min: number, max: number): number {
  if (typeof x !== 'number' || !Number.isFinite(x)) throw new OpError(op, `${label} must be a finite number (got ${String(x)})`);
  if (x < min || x > max) throw new OpError(op, `${label} must be from ${min} to ${max} (got ${x})`);
  return x;
}

export function requireInteger(op: string, label: string, x: unknown, min: number, max: number): number {
  if (typeof x !== 'number' || !Number.isInteger(x) || x < min || x > max) {
    throw new OpError(op, `${label} must be a whole number from ${min} to ${max} (got ${String(x)})`);
  }
  return x;
}

export function requirePoint(op: string, label: string, p: unknown): Vec3 {
  if (!Array.isArray(p) || p.length !== 3) throw new OpError(op, `${label} must be a point [x, y, z]`);
  const m = LIMITS.maxCoordinate;
  return [requireNumber(op, `${label}[0]`, p[0], -m, m), requireNumber(op, `${label}[1]`, p[1], -m, m), requireNumber(op, `${label}[2]`, p[2], -m, m)];
}

/** The index of the wisp with this id. */
export function requireWisp(op: string, style: HairStyle, wispId: WispId): number {
  const index = style.wisps.findIndex((w) => w.id === wispId);
  if (index < 0) throw new OpError(op, `the style has no wisp "${String(wispId)}"`);
  return index;
}

export function requireHead(op: string, style: HairStyle, head: HeadMesh): void {
  if (style.head.id !== head.id || style.head.version !== head.version) {
    throw new OpError(op, `the style is made on head "${style.head.id}" version ${style.head.version}, not on "${head.id}" version ${head.version}`);
  }
}

/** Consecutive control points must stay apart, so the spline's knots are well defined. */
export function requireSpacing(op: string, keyStrand: readonly Vec3[]): void {
  for (let i = 1; i < keyStrand.length; i++) {
    const a = keyStrand[i - 1]!;
    const b = keyStrand[i]!;
    if (!(Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]) >= LIMITS.minControlPointSpacing)) {
      throw new OpError(op, `control points ${i - 1} and ${i} would be closer than ${LIMITS.minControlPointSpacing * 1000} mm`);
    }
  }
}

/**
 * Triangles for wisp `self` (null for a new wisp): 1..30,000 distinct scalp
 * triangles that no other wisp uses. Returns a plain-array copy in the given
 * order (a selection tool may hold a typed array).
 */
export function requireWispTriangles(op: string, style: HairStyle, head: HeadMesh, triangles: ArrayLike<number>, self: WispId | null): number[] {
  if (typeof triangles !== 'object' || triangles === null || typeof triangles.length !== 'number') throw new OpError(op, 'triangles must be an array of triangle indices');
  if (triangles.length < 1 || triangles.length > LIMITS.trianglesPerWisp) {
    throw new OpError(op, `a wisp needs 1 to ${LIMITS.trianglesPerWisp} triangles`);
  }
  const count = triangleCount(head);
  // owner[t]: 1 + index of the other wisp using t, 0 if free. Typed and sized by the head: cheaper than a Map of ~20k entries.
  const owner = new Int32Array(count);
  style.wisps.forEach((wisp, w) => {
    if (wisp.id !== self) for (const t of wisp.triangles) owner[t] = w + 1;
  });
  const own = Array.from(triangles);
  const seen = new Set<number>();
  for (const t of own) {
    requireInteger(op, 'triangle', t, 0, count - 1);
    if (head.scalpMask[t] !== 1) throw new OpError(op, `triangle ${t} is not on the scalp`);
    if (owner[t]! > 0) throw new OpError(op, `triangle ${t} already belongs to wisp "${style.wisps[owner[t]! - 1]!.id}"`);
    if (seen.has(t)) throw new OpError(op, `triangle ${t} is listed twice`);
    seen.add(t);
  }
  return own;
}

/** The style must not grow more strands than the renderer is sized for. */
export function requireStrandBudget(op: string, style: HairStyle, head: HeadMesh): void {
  const count = expectedStrandCount(style, head);
  if (count > LIMITS.totalStrands) {
    throw new OpError(op, `the style would grow about ${Math.round(count)} strands, more than the ${LIMITS.totalStrands} allowed`);
  }
}

/** The style with wisps[index] replaced; every other wisp object is shared. */
export function withWisp(style: HairStyle, index: number, wisp: Wisp): HairStyle {
  const wisps = style.wisps.slice();
  wisps[index] = wisp;
  return { ...style, wisps };
}
