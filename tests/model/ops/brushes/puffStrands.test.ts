import fc from 'fast-check';
import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../../../src/geometry/head/HeadMesh';
import type { HairStyle, Vec3 } from '../../../../src/model/HairStyle';
import { puffStrands } from '../../../../src/model/ops';
import { BRUSH_LIFT } from '../../../../src/model/ops/brushes/settleKeyStrand';
import { arcFractions, sampleStrand, segmentLengths, strandsUnderBrush } from '../../../../src/model/ops/brushes/strandsUnderBrush';
import { anchorNormal } from '../../../../src/model/scalpAnchor';
import { runs, scaledTimeout } from '../../../fuzzSettings';
import { arbitraryDab, dabFrom, dabOn, dot, expectBrushInvariants, loadFixture, norm, splinePoint, sub } from './brushFixtures';

let head: HeadMesh;
let style: HairStyle;
beforeAll(() => {
  ({ head, style } = loadFixture());
});

/** Radians the first span rises out of the scalp's tangent plane at the root. */
function elevation(points: readonly Vec3[], n: Vec3): number {
  const d = sub(points[1]!, points[0]!);
  return Math.asin(dot(d, n) / norm(d));
}

/**
 * How far Puff may move the tip: a span turned by f toward the normal moves
 * its end by at most 2f|n − d| ≤ 4f, so the tip by Σ 4·Lᵢ·fᵢ, plus a lift
 * out of the skin.
 */
function tipBound(points: readonly Vec3[], strength: number, weight: number): number {
  const s = arcFractions(sampleStrand(points));
  const lengths = segmentLengths(points);
  return lengths.reduce((sum, l, i) => (i === 0 ? sum : sum + 4 * l * strength * weight * (1 - s[i - 1]!) ** 2), 0) + 1.05 * BRUSH_LIFT;
}

describe('puffStrands', () => {
  it('stands a strand up at the root and moves its tip no more than the bound', () => {
    for (const index of [2, 30, 77, 120]) {
      const wisp = style.wisps[index]!;
      const n = anchorNormal(head, wisp.triangles[0]!);
      const dab = dabOn(head, wisp, splinePoint(wisp, 5), { radius: 0.015, strength: 0.5 });
      const weight = strandsUnderBrush(style, dab).find((t) => t.index === index)!.weight;
      const after = puffStrands(style, dab).wisps[index]!.keyStrand;
      expect(elevation(after, n)).toBeGreaterThan(elevation(wisp.keyStrand, n) + 0.05);
      expect(norm(sub(after.at(-1)!, wisp.keyStrand.at(-1)!))).toBeLessThanOrEqual(tipBound(wisp.keyStrand, 0.5, weight));
      expect(after[0]).toBe(wisp.keyStrand[0]);
    }
  });

  it('keeps every span its length', () => {
    const wisp = style.wisps[30]!;
    const after = puffStrands(style, dabOn(head, wisp, splinePoint(wisp, 5), { radius: 0.015, strength: 1 })).wisps[30]!.keyStrand;
    const before = segmentLengths(wisp.keyStrand);
    expect(after).not.toBe(wisp.keyStrand);
    segmentLengths(after).forEach((l, i) => expect(l).toBeCloseTo(before[i]!, 9));
  });

  it('keeps spacing, roots and the skin for random dabs; shares every wisp it does not touch', () => {
    fc.assert(
      fc.property(arbitraryDab(style), (spec) => {
        const dab = dabFrom(head, style, spec);
        expectBrushInvariants(head, style, puffStrands(style, dab), dab);
      }),
      { numRuns: runs(40) },
    );
  }, scaledTimeout(30_000));

  it('nothing under the brush, or no strength: the same style', () => {
    const wisp = style.wisps[2]!;
    expect(puffStrands(style, dabOn(head, wisp, [0, 0, 1.5]))).toBe(style);
    expect(puffStrands(style, dabOn(head, wisp, splinePoint(wisp, 5), { strength: 0 }))).toBe(style);
  });
});
