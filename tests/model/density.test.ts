import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import { densityAt, expectedStrandCount } from '../../src/model/density';
import { DEFAULT_DENSITY, DEFAULT_HAIR, type Wisp } from '../../src/model/HairStyle';

let head: HeadMesh;
beforeAll(() => {
  head = buildMannequinHead();
});

const map = { default: 150, overrides: [[3, 10], [8, 20], [40, 0]] as const };

describe('density', () => {
  it('reads overrides, else the default', () => {
    expect([0, 3, 5, 8, 39, 40, 41].map((t) => densityAt(map, t))).toEqual([150, 10, 150, 20, 150, 0, 150]);
    expect(densityAt({ default: 7, overrides: [] }, 3)).toBe(7);
  });

  it('counts strands as density × densityScale × area in cm², summed over wisp triangles', () => {
    const triangles = Array.from(head.scalpTriangles.subarray(0, 10));
    const wisps = [{ triangles: triangles.slice(0, 4) }, { triangles: triangles.slice(4) }] as unknown as Wisp[];
    const overrides = [[triangles[1]!, 300]] as [number, number][];
    overrides.sort((a, b) => a[0] - b[0]);
    let expected = 0;
    for (const t of triangles) expected += (t === triangles[1] ? 300 : 150) * head.topology.areas[t]! * 1e4 * 2;
    const count = expectedStrandCount({ wisps, density: { default: 150, overrides }, hair: { ...DEFAULT_HAIR, densityScale: 2 } }, head);
    expect(count).toBeCloseTo(expected, 9);
  });

  it('gives a realistic head of hair at the default density: 80k–120k strands over the mannequin scalp', () => {
    const wisps = [{ triangles: Array.from(head.scalpTriangles) }] as unknown as Wisp[];
    const count = expectedStrandCount({ wisps, density: { default: DEFAULT_DENSITY, overrides: [] }, hair: DEFAULT_HAIR }, head);
    expect(count).toBeGreaterThan(80_000);
    expect(count).toBeLessThan(120_000);
  });
});
