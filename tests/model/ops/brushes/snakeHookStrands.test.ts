import fc from 'fast-check';
import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../../../src/geometry/head/HeadMesh';
import type { HairStyle, Vec3 } from '../../../../src/model/HairStyle';
import { snakeHookStrands } from '../../../../src/model/ops';
import { keyStrandLength } from '../../../../src/model/ops/combWisps';
import { rootFrame } from '../../../../src/model/rootFrame';
import { runs, scaledTimeout } from '../../../fuzzSettings';
import { arbitraryDab, dabFrom, dabOn, dot, expectBrushInvariants, loadFixture, sub } from './brushFixtures';

let head: HeadMesh;
let style: HairStyle;
beforeAll(() => {
  ({ head, style } = loadFixture());
});

describe('snakeHookStrands', () => {
  it('drags a strand held at its tip along the stroke and keeps its length within 1 %', () => {
    for (const index of [3, 60, 100]) {
      const wisp = style.wisps[index]!;
      const f = rootFrame(head, wisp.triangles[0]!);
      const previous = wisp.keyStrand.at(-1)!;
      const delta: Vec3 = [0.01 * f.across[0], 0.01 * f.across[1], 0.01 * f.across[2]];
      const center: Vec3 = [previous[0] + delta[0], previous[1] + delta[1], previous[2] + delta[2]];
      const after = snakeHookStrands(style, dabOn(head, wisp, center, { previous, radius: 0.01 })).wisps[index]!.keyStrand;
      const moved = sub(after.at(-1)!, previous);
      expect(dot(moved, delta)).toBeGreaterThan(0.5 * dot(delta, delta));
      expect(Math.abs(keyStrandLength(after) / keyStrandLength(wisp.keyStrand) - 1)).toBeLessThan(0.01);
      expect(after[0]).toBe(wisp.keyStrand[0]);
    }
  });

  it('keeps its length over a long stroke', () => {
    const index = 60;
    let doc = style;
    const f = rootFrame(head, style.wisps[index]!.triangles[0]!);
    for (let k = 0; k < 30; k++) {
      const wisp = doc.wisps[index]!;
      const previous = wisp.keyStrand.at(-1)!;
      const center: Vec3 = [previous[0] + 0.003 * f.across[0], previous[1] + 0.003 * f.across[1], previous[2] + 0.003 * f.across[2]];
      doc = snakeHookStrands(doc, dabOn(head, wisp, center, { previous, radius: 0.01 }));
    }
    expect(Math.abs(keyStrandLength(doc.wisps[index]!.keyStrand) / keyStrandLength(style.wisps[index]!.keyStrand) - 1)).toBeLessThan(0.01);
  });

  it('no step, no strength, or nothing where the brush was: the same style', () => {
    const wisp = style.wisps[3]!;
    const tip = wisp.keyStrand.at(-1)!;
    expect(snakeHookStrands(style, dabOn(head, wisp, tip))).toBe(style);
    expect(snakeHookStrands(style, dabOn(head, wisp, [tip[0], tip[1] + 0.01, tip[2]], { previous: tip, strength: 0 }))).toBe(style);
    expect(snakeHookStrands(style, dabOn(head, wisp, tip, { previous: [0, 0, 1.5] }))).toBe(style);
  });

  it('keeps spacing, roots, lengths (1 %) and the skin for random strokes; shares every wisp not under the previous dab', () => {
    fc.assert(
      fc.property(arbitraryDab(style), (spec) => {
        const dab = dabFrom(head, style, spec);
        const next = snakeHookStrands(style, dab);
        expectBrushInvariants(head, style, next, dab, dab.previous);
        next.wisps.forEach((w, i) => w !== style.wisps[i] && expect(Math.abs(keyStrandLength(w.keyStrand) / keyStrandLength(style.wisps[i]!.keyStrand) - 1)).toBeLessThan(0.01));
      }),
      { numRuns: runs(40) },
    );
  }, scaledTimeout(30_000));
});
