import fc from 'fast-check';
import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../../../src/geometry/head/HeadMesh';
import type { HairStyle, Vec3 } from '../../../../src/model/HairStyle';
import { pinchStrands } from '../../../../src/model/ops';
import type { StrokeDab } from '../../../../src/model/ops/brushes/BrushDab';
import { strandsUnderBrush } from '../../../../src/model/ops/brushes/strandsUnderBrush';
import { keyStrandLength } from '../../../../src/model/ops/combWisps';
import { rootFrame } from '../../../../src/model/rootFrame';
import { runs, scaledTimeout } from '../../../fuzzSettings';
import { arbitraryDab, dabFrom, dabOn, distanceToLine, expectBrushInvariants, loadFixture, splinePoint } from './brushFixtures';

let head: HeadMesh;
let style: HairStyle;
beforeAll(() => {
  ({ head, style } = loadFixture());
});

/** Mean distance of a strand's control points (the root aside) from the dab's line. */
function meanDistance(points: readonly Vec3[], dab: StrokeDab): number {
  return points.slice(1).reduce((sum, p) => sum + distanceToLine(p, dab.center, dab.axis), 0) / (points.length - 1);
}

describe('pinchStrands', () => {
  it('draws the strands under the brush toward its line and keeps their lengths within 1 %', () => {
    const wisp = style.wisps[50]!;
    const f = rootFrame(head, wisp.triangles[0]!);
    // Beside the strand's tip half, a centimetre across it.
    const p = splinePoint(wisp, -40);
    const dab = dabOn(head, wisp, [p[0] + 0.01 * f.across[0], p[1] + 0.01 * f.across[1], p[2] + 0.01 * f.across[2]], { radius: 0.03, strength: 1, falloff: 'linear' });
    const next = pinchStrands(style, dab);
    const touched = strandsUnderBrush(style, dab);
    expect(touched.length).toBeGreaterThan(1);
    for (const { index } of touched) {
      const before = style.wisps[index]!.keyStrand;
      const after = next.wisps[index]!.keyStrand;
      if (after === before) continue;
      expect(meanDistance(after, dab)).toBeLessThan(meanDistance(before, dab));
      expect(Math.abs(keyStrandLength(after) / keyStrandLength(before) - 1)).toBeLessThan(0.01);
    }
    expect(next.wisps[50]).not.toBe(style.wisps[50]);
  });

  it('pinches less at lower strength; nothing under the brush or no strength: the same style', () => {
    const wisp = style.wisps[50]!;
    const dab = dabOn(head, wisp, splinePoint(wisp, -40), { radius: 0.03, strength: 1 });
    const gain = (strength: number): number => meanDistance(wisp.keyStrand, dab) - meanDistance(pinchStrands(style, { ...dab, strength }).wisps[50]!.keyStrand, dab);
    expect(gain(0.3)).toBeGreaterThan(0);
    expect(gain(0.3)).toBeLessThan(gain(1));
    expect(pinchStrands(style, { ...dab, strength: 0 })).toBe(style);
    expect(pinchStrands(style, { ...dab, center: [0, 0, 1.5] })).toBe(style);
  });

  // Lengths within 5 %, not 1: a full-strength pinch seen edge-on can fold a hanging tip back up
  // against the skull, and the spline through a fold is not as long as the spans that make it.
  it('keeps spacing, roots, lengths (5 %) and the skin for random dabs; shares every wisp it does not touch', () => {
    fc.assert(
      fc.property(arbitraryDab(style), (spec) => {
        const dab = dabFrom(head, style, spec);
        const next = pinchStrands(style, dab);
        expectBrushInvariants(head, style, next, dab);
        next.wisps.forEach((w, i) => w !== style.wisps[i] && expect(Math.abs(keyStrandLength(w.keyStrand) / keyStrandLength(style.wisps[i]!.keyStrand) - 1)).toBeLessThan(0.05));
      }),
      { numRuns: runs(40) },
    );
  }, scaledTimeout(30_000));
});
