import fc from 'fast-check';
import { beforeAll, describe, expect, it } from 'vitest';
import { distanceAt } from '../../../../src/geometry/head/DistanceGrid';
import type { HeadMesh } from '../../../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../../../src/geometry/head/mannequin';
import { Random } from '../../../../src/geometry/random';
import { emptyStyle, type HairStyle, type Vec3 } from '../../../../src/model/HairStyle';
import type { StrokeDab } from '../../../../src/model/ops/brushes/BrushDab';
import { createWisp } from '../../../../src/model/ops/createWisp';
import { nearestHeadTriangle, SLIDE_CLEARANCE, slideRoots } from '../../../../src/model/ops/brushes/slideRoots';
import { PRESETS } from '../../../../src/model/presets/presetStyles';
import { rootFrame } from '../../../../src/model/rootFrame';
import { validateStyle } from '../../../../src/model/validateStyle';
import { runs, scaledTimeout } from '../../../fuzzSettings';
import { centroid, freezeAll, isFrozenAll, STRAIGHT_OUT, styleWithWisps, withLocalKeyStrand } from '../../styleFixtures';

let head: HeadMesh;
/** Three small wisps far apart, the middle one's key strand standing clear of the head. */
let sparse: HairStyle;
/** A whole scalp of wisps. */
let preset: HairStyle;
/** m: about a scalp triangle across. */
let triangleSize: number;
beforeAll(() => {
  head = buildMannequinHead();
  sparse = withLocalKeyStrand(head, freezeAll(styleWithWisps(head, 3)), 1, STRAIGHT_OUT);
  preset = freezeAll(PRESETS['smooth-medium'].build(head));
  let area = 0;
  for (const t of head.scalpTriangles) area += head.topology.areas[t]!;
  triangleSize = Math.sqrt((2 * area) / head.scalpTriangles.length);
});

const add = (a: Vec3, b: Vec3, s = 1): Vec3 => [a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]];
const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const length = (a: Vec3): number => Math.sqrt(dot(a, a));

/** A dab looking straight down at `previous` along the scalp normal there, moving by `step`. */
function dabAt(previous: Vec3, normal: Vec3, step: Vec3, radius: number, strength = 1): StrokeDab {
  return { head, previous, center: add(previous, step), axis: [-normal[0], -normal[1], -normal[2]], radius, strength, falloff: 'none' };
}

/** A dab over the root of wisps[index], `offset` from it across the stroke, stepping `along` metres the way hair is combed there. */
function dabOver(style: HairStyle, index: number, along: number, radius: number, offset = 0): { dab: StrokeDab; step: Vec3 } {
  const wisp = style.wisps[index]!;
  const frame = rootFrame(head, wisp.triangles[0]!);
  const step: Vec3 = [frame.along[0] * along, frame.along[1] * along, frame.along[2] * along];
  return { dab: dabAt(add(wisp.keyStrand[0]!, frame.across, offset), frame.normal, step, radius), step };
}

function expectValid(style: HairStyle): void {
  const result = validateStyle(JSON.parse(JSON.stringify(style)), head);
  if (!result.ok) throw new Error(result.error.message);
}

/** Every triangle is used by one wisp at most. */
function sharedTriangles(style: HairStyle): number {
  const owners = new Set<number>();
  let shared = 0;
  for (const wisp of style.wisps) for (const t of wisp.triangles) (owners.has(t) ? shared++ : owners.add(t));
  return shared;
}

describe('slideRoots', () => {
  it('moves a wisp under the brush by the step along the scalp, its root on the new anchor and its key strand translated', () => {
    const { dab, step } = dabOver(sparse, 1, 0.012, 0.02);
    const next = slideRoots(sparse, dab);
    const old = sparse.wisps[1]!;
    const wisp = next.wisps[1]!;
    const moved = sub(centroid(head, wisp.triangles[0]!), centroid(head, old.triangles[0]!));
    expect(length(sub(moved, step))).toBeLessThan(triangleSize);
    expect(dot(moved, step) / dot(step, step)).toBeGreaterThan(0.75);
    expect(wisp.keyStrand[0]).toEqual(centroid(head, wisp.triangles[0]!));
    // Standing clear of the head, the strand is translated exactly.
    const shift = sub(wisp.keyStrand[0]!, old.keyStrand[0]!);
    expect(wisp.keyStrand).toHaveLength(old.keyStrand.length);
    for (let k = 1; k < old.keyStrand.length; k++) for (let c = 0; c < 3; c++) expect(wisp.keyStrand[k]![c]).toBeCloseTo(old.keyStrand[k]![c]! + shift[c]!, 12);
    // The other triangles went with it, the anchor first.
    expect(wisp.triangles.length).toBeGreaterThan(old.triangles.length / 2);
    for (const t of wisp.triangles) expect(head.scalpMask[t]).toBe(1);
    expect(new Set(wisp.triangles).size).toBe(wisp.triangles.length);
    expect(wisp.params).toBe(old.params);
    expect(next.wisps[0]).toBe(sparse.wisps[0]);
    expect(next.wisps[2]).toBe(sparse.wisps[2]);
    expect(isFrozenAll(next)).toBe(true);
    expectValid(next);
  });

  it('moves a root off the brush line less, by the falloff (1 − (d/r)²)²', () => {
    const radius = 0.02;
    const { dab, step } = dabOver(sparse, 1, 0.02, radius, radius / 2);
    const next = slideRoots(sparse, dab);
    const moved = sub(centroid(head, next.wisps[1]!.triangles[0]!), centroid(head, sparse.wisps[1]!.triangles[0]!));
    const weight = (1 - 0.25) ** 2;
    expect(length(sub(moved, [step[0] * weight, step[1] * weight, step[2] * weight]))).toBeLessThan(triangleSize);
  });

  it('keeps a key strand lying along the skin in shape: translated, then held out of the head', () => {
    // A wisp on the crown of the preset, its strand combed down along the skin.
    const index = preset.wisps.reduce((best, w, i) => (w.keyStrand[0]![1] > preset.wisps[best]!.keyStrand[0]![1] ? i : best), 0);
    const { dab } = dabOver(preset, index, 0.006, 0.008);
    const next = slideRoots(preset, dab);
    const old = preset.wisps[index]!;
    const wisp = next.wisps[index]!;
    expect(wisp).not.toBe(old);
    const shift = sub(wisp.keyStrand[0]!, old.keyStrand[0]!);
    for (let k = 1; k < old.keyStrand.length; k++) {
      const p = wisp.keyStrand[k]!;
      expect(length(sub(p, add(old.keyStrand[k]!, shift)))).toBeLessThan(0.003);
      expect(distanceAt(head.distance, p[0], p[1], p[2])).toBeGreaterThanOrEqual(SLIDE_CLEARANCE);
    }
    // In a full head the wisp can only move into its own ground: what it pushes into its neighbours is dropped.
    expect(wisp.triangles.length).toBeLessThan(old.triangles.length);
    const untouched = preset.wisps.filter((w, i) => next.wisps[i] === w).length;
    expect(untouched).toBeGreaterThanOrEqual(preset.wisps.length - 3);
    expect(sharedTriangles(next)).toBe(0);
    expectValid(next);
  });

  it('keeps a wisp about its size over a long stroke across bare scalp, and puts it back when the stroke comes back', () => {
    // A disc of scalp 2 cm across high on the back of the head, its root at the centre, alone on the head.
    const anchor = head.scalpTriangles[Math.floor((5.5 / 12) * head.scalpTriangles.length)]!;
    const root = centroid(head, anchor);
    const disc = [anchor, ...Array.from(head.scalpTriangles).filter((t) => t !== anchor && length(sub(centroid(head, t), root)) < 0.01)];
    const lone = createWisp(emptyStyle(head, 'Lone'), { head, triangles: disc });
    const area = (s: HairStyle): number => s.wisps[0]!.triangles.reduce((sum, t) => sum + head.topology.areas[t]!, 0);
    let style = lone;
    // 3.6 cm in 3 mm steps, the way hair is combed at the root each time (a stroke over the scalp).
    for (let k = 0; k < 12; k++) style = slideRoots(style, dabOver(style, 0, 0.003, 0.03).dab);
    expect(length(sub(style.wisps[0]!.keyStrand[0]!, root))).toBeGreaterThan(0.025);
    // Each old triangle mapped forward on its own would leave this wisp a third of its size.
    expect(area(style) / area(lone)).toBeGreaterThan(0.85);
    expect(area(style) / area(lone)).toBeLessThan(1.15);
    expectValid(style);
    // One step and the same step back: the same anchor, and nearly the same patch (the way back is laid along the skin at the new root).
    const { dab, step } = dabOver(lone, 0, 0.004, 0.03);
    const there = slideRoots(lone, dab);
    const from = there.wisps[0]!.keyStrand[0]!;
    const home = slideRoots(there, { ...dab, previous: from, center: sub(from, step) }).wisps[0]!.triangles;
    expect(home[0]).toBe(anchor);
    const before = new Set(disc);
    expect(home.filter((t) => before.has(t)).length).toBeGreaterThan(0.9 * disc.length);
    expect(home.length).toBeLessThan(1.1 * disc.length);
  });

  it('returns the same style for a dab away from every root, a step of nothing, or no strength', () => {
    const crown = dabOver(sparse, 1, 0.01, 0.01);
    const away = { ...crown.dab, previous: [0, -0.4, 0] as Vec3, center: [0.01, -0.4, 0] as Vec3 };
    expect(slideRoots(sparse, away)).toBe(sparse);
    expect(slideRoots(sparse, { ...crown.dab, center: crown.dab.previous })).toBe(sparse);
    expect(slideRoots(sparse, { ...crown.dab, strength: 0 })).toBe(sparse);
    // A root more than the depth behind the brush (seen through the head) is not under it.
    const behind = { ...crown.dab, previous: add(crown.dab.previous, crown.dab.axis, -0.05), center: add(crown.dab.center, crown.dab.axis, -0.05), depth: 0.01 };
    expect(slideRoots(sparse, behind)).toBe(sparse);
  });

  it('leaves a wisp whose anchor would land on another wisp, or whose step is shorter than a triangle, where it was', () => {
    const { dab, step } = dabOver(sparse, 1, 0.01, 0.004);
    const anchor = centroid(head, sparse.wisps[1]!.triangles[0]!);
    const target = nearestHeadTriangle(head, ...add(anchor, step));
    // Give the triangle ahead to wisp w1, whose root stays outside the brush.
    const w1 = sparse.wisps[0]!;
    const blocked = freezeAll({ ...sparse, wisps: [{ ...w1, triangles: [...w1.triangles, target] }, ...sparse.wisps.slice(1)] });
    expectValid(blocked);
    expect(slideRoots(blocked, dab)).toBe(blocked);
    const tiny = dabOver(sparse, 1, triangleSize * 0.05, 0.004).dab;
    expect(slideRoots(sparse, tiny)).toBe(sparse);
  });

  it('finds the nearest centroid of the head as a search of every triangle does', () => {
    const random = new Random(7);
    const c = head.topology.centroids;
    const count = c.length / 3;
    for (let n = 0; n < 300; n++) {
      // Points on, near and well off the head, and some beyond its bounds.
      const t = Math.floor(random.next() * count);
      const spread = [0.002, 0.02, 0.3][n % 3]!;
      const p: Vec3 = [c[t * 3]! + (random.next() - 0.5) * spread, c[t * 3 + 1]! + (random.next() - 0.5) * spread, c[t * 3 + 2]! + (random.next() - 0.5) * spread];
      let best = Infinity;
      for (let u = 0; u < count; u++) best = Math.min(best, (c[u * 3]! - p[0]) ** 2 + (c[u * 3 + 1]! - p[1]) ** 2 + (c[u * 3 + 2]! - p[2]) ** 2);
      const found = nearestHeadTriangle(head, ...p);
      expect((c[found * 3]! - p[0]) ** 2 + (c[found * 3 + 1]! - p[1]) ** 2 + (c[found * 3 + 2]! - p[2]) ** 2).toBe(best);
    }
  });

  it(
    'never lets two wisps share a triangle and always makes a valid style, over strokes of random dabs',
    () => {
      // A dab: which wisp's root it starts near, how far off it (a share of the radius) and which way, the step along the scalp, size and strength.
      const angle = fc.double({ min: 0, max: 2 * Math.PI, noNaN: true });
      const dab = fc.record({
        wisp: fc.nat(),
        off: fc.double({ min: 0, max: 1.2, noNaN: true }),
        offAngle: angle,
        step: fc.double({ min: 0.001, max: 0.012, noNaN: true }),
        stepAngle: angle,
        radius: fc.double({ min: 0.003, max: 0.04, noNaN: true }),
        strength: fc.double({ min: 0.1, max: 1, noNaN: true }),
      });
      /** `length` along the scalp at `frame`'s root, `angle` from the way hair is combed there. */
      const tangent = ({ along, across }: { along: Vec3; across: Vec3 }, length: number, angle: number): Vec3 =>
        add([along[0] * length * Math.cos(angle), along[1] * length * Math.cos(angle), along[2] * length * Math.cos(angle)], across, length * Math.sin(angle));
      let moves = 0;
      fc.assert(
        fc.property(fc.boolean(), fc.array(dab, { minLength: 20, maxLength: 20 }), (full, dabs) => {
          let style = full ? preset : freezeAll(styleWithWisps(head, 12));
          for (const d of dabs) {
            const wisp = style.wisps[d.wisp % style.wisps.length]!;
            const frame = rootFrame(head, wisp.triangles[0]!);
            const previous = add(wisp.keyStrand[0]!, tangent(frame, d.off * d.radius, d.offAngle));
            const step = tangent(frame, d.step, d.stepAngle);
            const before = style;
            style = slideRoots(style, dabAt(previous, frame.normal, step, d.radius, d.strength));
            expect(sharedTriangles(style)).toBe(0);
            if (style !== before) {
              moves++;
              expectValid(style);
            }
          }
        }),
        { numRuns: runs(12) },
      );
      // The strokes did move wisps, in the full head and the sparse one.
      expect(moves).toBeGreaterThan(runs(12) * 4);
    },
    scaledTimeout(60_000),
  );
});
