import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import type { Vec3 } from '../../src/model/HairStyle';
import { StrandTracer, traceStrandPath } from '../../src/model/presets/traceStrandPath';
import { anchorNormal } from '../../src/model/scalpAnchor';
import { runs } from '../fuzzSettings';

const head = buildMannequinHead();

describe('StrandTracer', () => {
  it('traces on in pieces exactly the path traced at once, to the bit', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 0, max: head.scalpTriangles.length - 1 }),
        fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true })),
        fc.array(fc.double({ min: 0.001, max: 0.12, noNaN: true }), { minLength: 1, maxLength: 5 }),
        fc.boolean(),
        fc.boolean(),
        (index, comb, pieces, hem, leaveAtSinks) => {
          const t = head.scalpTriangles[index]!;
          const c = head.topology.centroids;
          const root: Vec3 = [c[t * 3]!, c[t * 3 + 1]!, c[t * 3 + 2]!];
          const options = { lift: 0.004, comb: () => comb as Vec3, hemY: hem ? root[1] - 0.05 : undefined, leaveAtSinks };
          const total = pieces.reduce((a, b) => a + b, 0);
          const tracer = new StrandTracer(head.distance, root, anchorNormal(head, t), options);
          let length = 0;
          for (const piece of pieces) tracer.extend((length += piece));
          expect(tracer.points).toEqual(traceStrandPath(head.distance, root, anchorNormal(head, t), { ...options, length: total }));
          expect(tracer.reached(total)).toBe(true);
        },
      ),
      { numRuns: runs(40) },
    );
  });
});
