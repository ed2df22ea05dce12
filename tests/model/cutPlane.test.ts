import { describe, expect, it } from 'vitest';
import { defaultCutPlane, planeCutIndex, planePatch, snapPlane } from '../../src/model/cutPlane';
import type { Vec3, Wisp, WispId } from '../../src/model/HairStyle';
import { DEFAULT_WISP_PARAMS } from '../../src/model/HairStyle';
import { defaultModifier, drawnTaper, type CutModifier, type Modifier } from '../../src/model/modifiers';

const wisp = (keyStrand: Vec3[], id = 'w'): Wisp => ({ id: id as WispId, triangles: [0], keyStrand, params: DEFAULT_WISP_PARAMS, modifiers: [] });
const cut = (mode: 'length' | 'plane'): Modifier => ({ ...(defaultModifier('cut') as CutModifier), mode });

describe('the default cut plane', () => {
  it('is level at 2/3 of the way from the root down to the lowest point, where the key strand crosses that height', () => {
    // Straight down 9 cm from y = 0.03.
    const plane = defaultCutPlane([
      wisp([
        [0.1, 0.03, 0],
        [0.1, 0, 0],
        [0.1, -0.03, 0],
        [0.1, -0.06, 0],
      ]),
    ]);
    expect(plane.normal).toEqual([0, -1, 0]);
    expect(plane.origin[0]).toBeCloseTo(0.1, 5);
    expect(plane.origin[1]).toBeCloseTo(0.03 - (2 / 3) * 0.09, 5);
  });

  it('is one plane for several wisps: from their mean root height to the lowest of them', () => {
    const plane = defaultCutPlane([
      wisp([
        [0.1, 0.04, 0],
        [0.1, -0.02, 0],
      ]),
      wisp(
        [
          [-0.1, 0.02, 0],
          [-0.1, -0.08, 0],
        ],
        'v',
      ),
    ]);
    expect(plane.origin[1]).toBeCloseTo(0.03 - (2 / 3) * 0.11, 5);
    // Placed on the first wisp's key strand.
    expect(plane.origin[0]).toBeCloseTo(0.1, 5);
  });

  it('cuts a wisp that stands up square across its strand, at 2/3 of its length', () => {
    const plane = defaultCutPlane([
      wisp([
        [0, 0.1, 0],
        [0, 0.13, 0],
        [0, 0.16, 0],
      ]),
    ]);
    expect(plane.normal[1]).toBeCloseTo(1, 4);
    expect(plane.origin[1]).toBeCloseTo(0.14, 3);
  });

  it('keeps planes small and exact: the origin on the 10 µm grid, the normal unit', () => {
    const plane = snapPlane({ origin: [0.123456789, -0.0000049, 1 / 3], normal: [0, -2, 0.0000001] });
    expect(plane.origin).toEqual([0.12346, 0, 0.33333]);
    expect(plane.normal).toEqual([0, -1, 0]);
  });
});

describe('the cut a gizmo edits', () => {
  it('is the preferred place when that is a cut in plane mode, else the last such cut, else none', () => {
    const stack = [cut('plane'), defaultModifier('curl'), cut('length'), cut('plane')];
    expect(planeCutIndex(stack, 0)).toBe(0);
    expect(planeCutIndex(stack, 2)).toBe(3);
    expect(planeCutIndex(stack)).toBe(3);
    expect(planeCutIndex([cut('length')])).toBeNull();
  });
});

describe('the patch of a plane over a wisp', () => {
  it('lies in the plane, about where the box’s middle meets it, and covers the box’s outline', () => {
    const patch = planePatch({ origin: [0, -0.05, 0], normal: [0, -1, 0] }, { min: [0.08, -0.2, -0.02], max: [0.12, 0.04, 0.04] });
    expect(patch.centre[0]).toBeCloseTo(0.1, 9);
    expect(patch.centre[1]).toBeCloseTo(-0.05, 9);
    expect(patch.centre[2]).toBeCloseTo(0.01, 9);
    expect(patch.u).toEqual([1, 0, 0]);
    expect(patch.halfU).toBeGreaterThanOrEqual(0.02);
    expect(patch.halfV).toBeGreaterThanOrEqual(0.03);
    for (const axis of [patch.u, patch.v]) expect(Math.abs(axis[0] * patch.normal[0] + axis[1] * patch.normal[1] + axis[2] * patch.normal[2])).toBeLessThan(1e-12);
  });
});

describe('the taper a stack draws', () => {
  it('is the last taper’s profile (a later one wins), or none', () => {
    const first: Modifier = { type: 'taper', profile: [[0, 1], [1, 0.5]] };
    const last: Modifier = { type: 'taper', profile: [[0, 1], [1, 0.05]] };
    expect(drawnTaper([first, cut('length'), last, defaultModifier('curl')])).toBe(last.profile);
    expect(drawnTaper([cut('length')])).toBeNull();
  });
});
