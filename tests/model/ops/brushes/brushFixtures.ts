import fc from 'fast-check';
import { expect } from 'vitest';
import { distanceAt } from '../../../../src/geometry/head/DistanceGrid';
import type { HeadMesh } from '../../../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../../../src/geometry/head/mannequin';
import type { HairStyle, Vec3, Wisp } from '../../../../src/model/HairStyle';
import type { RootFalloff, StrokeDab } from '../../../../src/model/ops/brushes/BrushDab';
import { ROOT_FALLOFFS } from '../../../../src/model/ops/brushes/BrushDab';
import { sampleStrand, strandsUnderBrush } from '../../../../src/model/ops/brushes/strandsUnderBrush';
import { requireSpacing } from '../../../../src/model/ops/opChecks';
import { PRESETS } from '../../../../src/model/presets/presetStyles';
import { anchorNormal } from '../../../../src/model/scalpAnchor';
import { isFrozenAll } from '../../styleFixtures';

/** The mannequin and the smooth-medium preset, built once per test file. */
export function loadFixture(): { head: HeadMesh; style: HairStyle } {
  const head = buildMannequinHead();
  return { head, style: PRESETS['smooth-medium'].build(head) };
}

export const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
export const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const norm = (a: Vec3): number => Math.hypot(a[0], a[1], a[2]);

/** Point k of a wisp's sampled spline (k < 0 counts from the tip). */
export function splinePoint(wisp: Wisp, k: number): Vec3 {
  const s = sampleStrand(wisp.keyStrand);
  const j = k < 0 ? s.count + k : k;
  return [s.positions[j * 3]!, s.positions[j * 3 + 1]!, s.positions[j * 3 + 2]!];
}

/** Looking at `at` straight down the scalp normal of the wisp's root, as a camera above that spot would. */
export function dabOn(head: HeadMesh, wisp: Wisp, at: Vec3, extra: Partial<StrokeDab> = {}): StrokeDab {
  const n = anchorNormal(head, wisp.triangles[0]!);
  return { head, center: at, axis: [-n[0], -n[1], -n[2]], radius: 0.01, strength: 1, falloff: 'none', previous: at, ...extra };
}

/** Distance from p to the line through c along the unit axis a. */
export function distanceToLine(p: Vec3, c: Vec3, a: Vec3): number {
  const d = sub(p, c);
  const along = dot(d, a);
  return Math.sqrt(Math.max(0, dot(d, d) - along * along));
}

/** Summed turning angle of a polyline, radians. */
export function turning(points: readonly Vec3[]): number {
  let total = 0;
  for (let i = 1; i < points.length - 1; i++) {
    const a = sub(points[i]!, points[i - 1]!);
    const b = sub(points[i + 1]!, points[i]!);
    total += Math.acos(Math.min(1, Math.max(-1, dot(a, b) / (norm(a) * norm(b)))));
  }
  return total;
}

/**
 * A number from min to max in `steps` even steps. fc.double leans hard on
 * its edge cases (0, subnormals), which would make most dabs weightless
 * and most strokes standing still.
 */
const evenly = (min: number, max: number, steps = 1000): fc.Arbitrary<number> => fc.integer({ min: 0, max: steps }).map((n) => min + ((max - min) * n) / steps);

const unit = fc
  .tuple(evenly(-1, 1), evenly(-1, 1), evenly(-1, 1))
  .filter((v) => norm(v) > 0.1)
  .map((v): Vec3 => [v[0] / norm(v), v[1] / norm(v), v[2] / norm(v)]);

/** A dab's makings, as plain numbers (what a failing property prints). */
export interface DabSpec {
  readonly wisp: number;
  /** Arc fraction of the wisp's spline the brush is centred on. */
  readonly along: number;
  /** The view direction, before it is turned to face the head (see dabFrom). */
  readonly axis: Vec3;
  readonly radius: number;
  readonly strength: number;
  readonly falloff: RootFalloff;
  /** Direction (before it is laid in the screen's plane) and length (m) from the previous dab to this one. */
  readonly step: Vec3;
  readonly stepLength: number;
}

/**
 * A dab on the hair: centred on a spline sample of a random wisp (so
 * something is under it), with a random size, strength and falloff.
 */
export function arbitraryDab(style: HairStyle): fc.Arbitrary<DabSpec> {
  return fc.record({
    wisp: fc.integer({ min: 0, max: style.wisps.length - 1 }),
    along: evenly(0, 1),
    axis: unit,
    radius: evenly(0.003, 0.04),
    strength: evenly(0, 1, 100),
    falloff: fc.constantFrom(...ROOT_FALLOFFS),
    step: unit,
    stepLength: evenly(0, 0.01, 100),
  });
}

/**
 * The dab a tool would make of `spec`: seen from outside the head (the
 * axis turned, if need be, to point in toward the head's middle, as a
 * camera's does), the previous dab a step away across the screen (in the
 * plane square to the axis), as a pointer moves.
 */
export function dabFrom(head: HeadMesh, style: HairStyle, { wisp, along, axis, radius, strength, falloff, step, stepLength }: DabSpec): StrokeDab {
  const s = sampleStrand(style.wisps[wisp]!.keyStrand);
  const k = Math.round(along * (s.count - 1));
  const center: Vec3 = [s.positions[k * 3]!, s.positions[k * 3 + 1]!, s.positions[k * 3 + 2]!];
  const a: Vec3 = dot(axis, center) > 0 ? [-axis[0], -axis[1], -axis[2]] : axis;
  const across = sub(step, [a[0] * dot(step, a), a[1] * dot(step, a), a[2] * dot(step, a)]);
  const l = norm(across) || 1;
  const previous: Vec3 = [center[0] - (across[0] / l) * stepLength, center[1] - (across[1] / l) * stepLength, center[2] - (across[2] / l) * stepLength];
  return { head, center, axis: a, radius, strength, falloff, previous };
}

/**
 * What every brush op keeps: a frozen document whose key strands pass
 * requireSpacing, roots where they were, every wisp not under the brush
 * (at `touchedAt`) shared, and every changed strand's points out of the head.
 */
export function expectBrushInvariants(head: HeadMesh, before: HairStyle, after: HairStyle, dab: StrokeDab, touchedAt: Vec3 = dab.center): void {
  if (after === before) return;
  expect(isFrozenAll(after)).toBe(true);
  const touched = new Set(strandsUnderBrush(before, { ...dab, center: touchedAt }).map((t) => t.index));
  after.wisps.forEach((wisp, i) => {
    const old = before.wisps[i]!;
    expect(wisp.keyStrand[0]).toBe(old.keyStrand[0]);
    expect(() => requireSpacing('brush', wisp.keyStrand)).not.toThrow();
    if (!touched.has(i)) expect(wisp).toBe(old);
    if (wisp === old) return;
    for (const p of wisp.keyStrand.slice(1)) expect(distanceAt(head.distance, p[0], p[1], p[2])).toBeGreaterThanOrEqual(0);
  });
}
