import fc from 'fast-check';
import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../../../src/geometry/head/HeadMesh';
import type { HairStyle, Vec3 } from '../../../../src/model/HairStyle';
import { combKeyStrand, combStrands } from '../../../../src/model/ops';
import { keyStrandLength } from '../../../../src/model/ops/combWisps';
import { runs, scaledTimeout } from '../../../fuzzSettings';
import { arbitraryDab, dabFrom, dabOn, expectBrushInvariants, loadFixture, norm, sub } from './brushFixtures';

let head: HeadMesh;
let style: HairStyle;
beforeAll(() => {
  ({ head, style } = loadFixture());
});

/** Summed distance every control point moved. */
const travel = (a: readonly Vec3[], b: readonly Vec3[]): number => a.reduce((sum, p, i) => sum + norm(sub(p, b[i]!)), 0);

describe('combStrands', () => {
  it('at full strength, no falloff, on the strand under the centre: exactly combKeyStrand', () => {
    for (const index of [5, 70]) {
      const wisp = style.wisps[index]!;
      const root = wisp.keyStrand[0]!;
      // The brush centred on the root (weight 1), stepping to the side.
      const dab = dabOn(head, wisp, root, { previous: [root[0] - 0.004, root[1], root[2]], radius: 0.004 });
      const after = combStrands(style, dab).wisps[index]!.keyStrand;
      const target = combKeyStrand(head, wisp, [1, 0, 0]);
      after.forEach((p, i) => p.forEach((v, c) => expect(v).toBeCloseTo(target[i]![c]!, 9)));
    }
  });

  it('moves less at lower strength and keeps the length within 1 %', () => {
    const wisp = style.wisps[70]!;
    const root = wisp.keyStrand[0]!;
    const dab = dabOn(head, wisp, root, { previous: [root[0], root[1] + 0.004, root[2]], radius: 0.004 });
    const full = combStrands(style, dab).wisps[70]!.keyStrand;
    const light = combStrands(style, { ...dab, strength: 0.3 }).wisps[70]!.keyStrand;
    expect(travel(light, wisp.keyStrand)).toBeGreaterThan(0);
    expect(travel(light, wisp.keyStrand)).toBeLessThan(0.6 * travel(full, wisp.keyStrand));
    expect(Math.abs(keyStrandLength(light) / keyStrandLength(wisp.keyStrand) - 1)).toBeLessThan(0.01);
    // The smooth falloff holds the root end.
    const held = combStrands(style, { ...dab, falloff: 'smooth' }).wisps[70]!.keyStrand;
    expect(norm(sub(held[1]!, wisp.keyStrand[1]!))).toBeLessThan(norm(sub(full[1]!, wisp.keyStrand[1]!)));
  });

  it('no step, no strength, or nothing under the brush: the same style', () => {
    const wisp = style.wisps[5]!;
    const root = wisp.keyStrand[0]!;
    expect(combStrands(style, dabOn(head, wisp, root, { previous: [root[0] + 1e-7, root[1], root[2]] }))).toBe(style);
    expect(combStrands(style, dabOn(head, wisp, root, { previous: [root[0] + 0.01, root[1], root[2]], strength: 0 }))).toBe(style);
    expect(combStrands(style, dabOn(head, wisp, [0, 0, 1.5], { previous: [0.01, 0, 1.5] }))).toBe(style);
  });

  it('keeps spacing, roots, lengths (1 %) and the skin for random strokes; shares every wisp it does not touch', () => {
    fc.assert(
      fc.property(arbitraryDab(style), (spec) => {
        const dab = dabFrom(head, style, spec);
        const next = combStrands(style, dab);
        expectBrushInvariants(head, style, next, dab);
        next.wisps.forEach((w, i) => w !== style.wisps[i] && expect(Math.abs(keyStrandLength(w.keyStrand) / keyStrandLength(style.wisps[i]!.keyStrand) - 1)).toBeLessThan(0.01));
      }),
      { numRuns: runs(30) },
    );
  }, scaledTimeout(60_000));
});
