import fc from 'fast-check';
import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../../../src/geometry/head/HeadMesh';
import type { HairStyle, Vec3 } from '../../../../src/model/HairStyle';
import { cutStrands, MIN_KEY_STRAND_LENGTH } from '../../../../src/model/ops';
import { sampleStrand, strandsUnderBrush } from '../../../../src/model/ops/brushes/strandsUnderBrush';
import { keyStrandLength } from '../../../../src/model/ops/combWisps';
import { runs, scaledTimeout } from '../../../fuzzSettings';
import { arbitraryDab, dabFrom, dabOn, distanceToLine, dot, expectBrushInvariants, loadFixture, splinePoint, sub } from './brushFixtures';
import type { StrokeDab } from '../../../../src/model/ops/brushes/BrushDab';

let head: HeadMesh;
let style: HairStyle;
beforeAll(() => {
  ({ head, style } = loadFixture());
});

/** Arc length of the first sample, from MIN_KEY_STRAND_LENGTH out, inside the dab's cylinder (null: none), and the sample spacing. */
function firstInside(points: readonly Vec3[], dab: StrokeDab): { at: number | null; step: number } {
  const s = sampleStrand(points);
  const step = s.length / (s.count - 1);
  const depth = dab.depth ?? dab.radius + 0.01;
  const first = Math.ceil(MIN_KEY_STRAND_LENGTH / step);
  for (let k = first; k < s.count; k++) {
    const p: Vec3 = [s.positions[k * 3]!, s.positions[k * 3 + 1]!, s.positions[k * 3 + 2]!];
    // Inside where the search starts: cut at the least length.
    if (distanceToLine(p, dab.center, dab.axis) < dab.radius && dot(sub(p, dab.center), dab.axis) <= depth) return { at: k === first ? MIN_KEY_STRAND_LENGTH : k * step, step };
  }
  return { at: null, step };
}

describe('cutStrands', () => {
  it('ends each cut strand where its spline first enters the brush, within one sample; strands it does not cross stay as they were', () => {
    const wisp = style.wisps[40]!;
    const dab = dabOn(head, wisp, splinePoint(wisp, Math.floor(0.6 * sampleStrand(wisp.keyStrand).count)), { radius: 0.012 });
    const next = cutStrands(style, dab);
    let cut = 0;
    next.wisps.forEach((w, i) => {
      const old = style.wisps[i]!;
      const { at, step } = firstInside(old.keyStrand, dab);
      if (at === null) return expect(w).toBe(old);
      cut++;
      expect(w.keyStrand).toHaveLength(old.keyStrand.length);
      // The tip is on the cylinder's side (or its back, for a strand that enters through it) …
      const tip = w.keyStrand.at(-1)!;
      const d = distanceToLine(tip, dab.center, dab.axis);
      expect(d).toBeLessThan(dab.radius + step);
      // … and the spline ends there: as long as the old one was to the entry, within a sample (and the respline's 0.2 %).
      expect(Math.abs(keyStrandLength(w.keyStrand) - at)).toBeLessThan(step + 0.002 * at);
    });
    expect(cut).toBeGreaterThan(0);
  });

  it('cuts no closer to the root than the least length, and a second cut in the same place changes nothing', () => {
    const wisp = style.wisps[40]!;
    const dab = dabOn(head, wisp, splinePoint(wisp, 1), { radius: 0.02 });
    const once = cutStrands(style, dab);
    expect(keyStrandLength(once.wisps[40]!.keyStrand)).toBeGreaterThan(0.99 * MIN_KEY_STRAND_LENGTH);
    expect(keyStrandLength(once.wisps[40]!.keyStrand)).toBeLessThan(1.01 * MIN_KEY_STRAND_LENGTH);
    const mid = dabOn(head, wisp, splinePoint(wisp, 60), { radius: 0.01 });
    const first = cutStrands(style, mid);
    expect(cutStrands(first, mid).wisps[40]).toBe(first.wisps[40]);
  });

  it('nothing under the brush, or no strength: the same style', () => {
    const wisp = style.wisps[40]!;
    expect(cutStrands(style, dabOn(head, wisp, [0, 0, 1.5]))).toBe(style);
    expect(cutStrands(style, dabOn(head, wisp, splinePoint(wisp, 60), { strength: 0 }))).toBe(style);
  });

  it('keeps spacing, roots and the skin for random dabs, and only ever shortens', () => {
    fc.assert(
      fc.property(arbitraryDab(style), (spec) => {
        const dab = dabFrom(head, style, spec);
        const next = cutStrands(style, dab);
        expectBrushInvariants(head, style, next, dab);
        const touched = new Set(strandsUnderBrush(style, dab).map((t) => t.index));
        next.wisps.forEach((w, i) => {
          if (w === style.wisps[i]) return;
          expect(touched.has(i)).toBe(true);
          expect(keyStrandLength(w.keyStrand)).toBeLessThan(keyStrandLength(style.wisps[i]!.keyStrand));
        });
      }),
      { numRuns: runs(40) },
    );
  }, scaledTimeout(30_000));
});
