import fc from 'fast-check';
import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../../../src/geometry/head/HeadMesh';
import { centripetalCatmullRom } from '../../../../src/geometry/spline/catmullRom';
import type { HairStyle } from '../../../../src/model/HairStyle';
import { rootsMayReach, splineMayReach } from '../../../../src/model/ops/brushes/brushReach';
import { brushCylinder, radialWeight, sampleStrand } from '../../../../src/model/ops/brushes/strandsUnderBrush';
import { runs } from '../../../fuzzSettings';
import { arbitraryDab, dabFrom, loadFixture } from './brushFixtures';

let head: HeadMesh;
let style: HairStyle;
beforeAll(() => {
  ({ head, style } = loadFixture());
});

/**
 * The tests strandsUnderBrush runs before it samples a strand or weighs a
 * wisp's triangles may only ever skip what has nothing under the brush:
 * checked against the samples and centroids themselves, for every wisp of
 * the smooth-medium preset under random dabs.
 */
describe('brush reach tests', () => {
  it('never rule out a strand with a sample under the brush, nor a wisp with a triangle there', () => {
    const centroids = head.topology.centroids;
    let skipped = 0;
    fc.assert(
      fc.property(arbitraryDab(style), (spec) => {
        const c = brushCylinder(dabFrom(head, style, spec));
        for (const wisp of style.wisps) {
          const s = sampleStrand(wisp.keyStrand);
          let under = false;
          for (let k = 0; k < s.count && !under; k++) under = radialWeight(c, s.positions[k * 3]!, s.positions[k * 3 + 1]!, s.positions[k * 3 + 2]!) > 0;
          const reach = splineMayReach(c, centripetalCatmullRom(wisp.keyStrand.flat()));
          if (under) expect(reach).toBe(true);
          if (!reach) skipped++;
          const rooted = wisp.triangles.some((t) => radialWeight(c, centroids[t * 3]!, centroids[t * 3 + 1]!, centroids[t * 3 + 2]!) > 0);
          if (rooted) expect(rootsMayReach(c, wisp.triangles, centroids)).toBe(true);
        }
      }),
      { numRuns: runs(40) },
    );
    // And they do rule things out: most of a head's strands are nowhere near one dab.
    expect(skipped).toBeGreaterThan(runs(40) * style.wisps.length * 0.5);
  });
});
