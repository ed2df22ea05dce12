import fc from 'fast-check';
import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../../../src/geometry/head/HeadMesh';
import type { HairStyle } from '../../../../src/model/HairStyle';
import { smoothStrands } from '../../../../src/model/ops';
import { keyStrandLength } from '../../../../src/model/ops/combWisps';
import { runs, scaledTimeout } from '../../../fuzzSettings';
import { arbitraryDab, dabFrom, dabOn, expectBrushInvariants, loadFixture, splinePoint, turning } from './brushFixtures';

let head: HeadMesh;
let style: HairStyle;
beforeAll(() => {
  ({ head, style } = loadFixture());
});

describe('smoothStrands', () => {
  it('straightens the bends of a strand under the brush and keeps its length within 1 %', () => {
    // The most bent of the first twenty wisps, brushed over its middle.
    const index = [...style.wisps.keys()].slice(0, 20).reduce((a, b) => (turning(style.wisps[b]!.keyStrand) > turning(style.wisps[a]!.keyStrand) ? b : a));
    const wisp = style.wisps[index]!;
    const center = splinePoint(wisp, Math.floor(keyStrandLength(wisp.keyStrand) / 0.002));
    const next = smoothStrands(style, dabOn(head, wisp, center, { radius: 0.03, strength: 0.8 }));
    const after = next.wisps[index]!.keyStrand;
    expect(turning(after)).toBeLessThan(0.9 * turning(wisp.keyStrand));
    expect(Math.abs(keyStrandLength(after) / keyStrandLength(wisp.keyStrand) - 1)).toBeLessThan(0.01);
    expect(after[0]).toBe(wisp.keyStrand[0]);
  });

  it('smooths less at lower strength, and not at all at strength 0 or with nothing under the brush', () => {
    const wisp = style.wisps[4]!;
    const center = splinePoint(wisp, -1);
    const soft = smoothStrands(style, dabOn(head, wisp, center, { radius: 0.05, strength: 0.2 })).wisps[4]!.keyStrand;
    const hard = smoothStrands(style, dabOn(head, wisp, center, { radius: 0.05, strength: 1 })).wisps[4]!.keyStrand;
    expect(turning(hard)).toBeLessThan(turning(soft));
    expect(turning(soft)).toBeLessThan(turning(wisp.keyStrand));
    expect(smoothStrands(style, dabOn(head, wisp, center, { strength: 0 }))).toBe(style);
    expect(smoothStrands(style, dabOn(head, wisp, [0, 0, 1.5]))).toBe(style);
  });

  it('keeps spacing, roots, lengths (1 %) and the skin for random dabs; shares every wisp it does not touch', () => {
    fc.assert(
      fc.property(arbitraryDab(style), (spec) => {
        const dab = dabFrom(head, style, spec);
        const next = smoothStrands(style, dab);
        expectBrushInvariants(head, style, next, dab);
        next.wisps.forEach((w, i) => w !== style.wisps[i] && expect(Math.abs(keyStrandLength(w.keyStrand) / keyStrandLength(style.wisps[i]!.keyStrand) - 1)).toBeLessThan(0.01));
      }),
      { numRuns: runs(40) },
    );
  }, scaledTimeout(30_000));
});
