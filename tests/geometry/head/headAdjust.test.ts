import { beforeAll, describe, expect, it } from 'vitest';
import { checkedAdjust, HEAD_ADJUST_LIMITS } from '../../../src/geometry/head/headAdjust';
import { buildImportedHead } from '../../../src/geometry/head/importedHead';
import { buildMannequinHead } from '../../../src/geometry/head/mannequin';
import type { RawMesh } from '../../../src/geometry/mesh/rawMesh';

let raw: RawMesh;
beforeAll(() => {
  // The mannequin as a file would hold it: a head to import.
  const m = buildMannequinHead();
  raw = { positions: Float32Array.from(m.positions), indices: Uint32Array.from(m.indices) };
});

describe('checkedAdjust', () => {
  it('holds a size and shift within the limits, on steps of 0.1 % and 0.1 mm, and refuses what is not a number', () => {
    expect(checkedAdjust({ size: 1.23456, raise: 0.012345, forward: -0.2 })).toEqual({ size: 1.235, raise: 0.0123, forward: -HEAD_ADJUST_LIMITS.maxShift });
    expect(checkedAdjust({ size: 9, raise: 0, forward: 0 })!.size).toBe(HEAD_ADJUST_LIMITS.maxSize);
    expect(checkedAdjust({ size: 0.1, raise: 0, forward: 0 })!.size).toBe(HEAD_ADJUST_LIMITS.minSize);
    expect(checkedAdjust({ size: Number.NaN, raise: 0, forward: 0 })).toBeNull();
    expect(checkedAdjust({ size: 1, raise: '2', forward: 0 })).toBeNull();
  });
});

describe('an imported head sized and shifted', () => {
  it('is the fitted head scaled about its cranium and moved, its triangles numbered as before (a painted scalp keeps its place)', () => {
    const fitted = buildImportedHead(raw, { id: 'imported-test' });
    const adjust = { size: 1.2, raise: 0.01, forward: -0.005 };
    const moved = buildImportedHead(raw, { id: 'imported-test-a', adjust });
    expect(Array.from(moved.head.indices)).toEqual(Array.from(fitted.head.indices));
    // The scalp guessed where the head was fitted: the same triangles.
    expect(Array.from(moved.head.scalpTriangles)).toEqual(Array.from(fitted.head.scalpTriangles));
    expect(moved.report.scale).toBeCloseTo(fitted.report.scale * 1.2, 9);
    // Every vertex: centre + 1.2 (fitted − centre) + shift, for one centre shared by all.
    const a = fitted.head.positions;
    const b = moved.head.positions;
    const centre = [0, 1, 2].map((c) => (b[c]! - adjust.size * a[c]! - (c === 1 ? adjust.raise : c === 2 ? adjust.forward : 0)) / (1 - adjust.size));
    let worst = 0;
    for (let i = 0; i < a.length; i += 3) {
      for (let c = 0; c < 3; c++) {
        const shift = c === 1 ? adjust.raise : c === 2 ? adjust.forward : 0;
        worst = Math.max(worst, Math.abs(b[i + c]! - (centre[c]! + adjust.size * (a[i + c]! - centre[c]!) + shift)));
      }
    }
    expect(worst).toBeLessThan(1e-6);
    // Not sideways: the mirror plane stays on x = 0, and with it the mirror map.
    expect(centre[0]).toBeCloseTo(0, 6);
    expect(Array.from(moved.head.mirror)).toEqual(Array.from(fitted.head.mirror));
    // The file-to-head matrix says where the file's points went.
    const m = moved.report.matrix;
    let off = 0;
    for (let v = 0; v < raw.positions.length / 3; v += 97) {
      const [x, y, z] = [raw.positions[v * 3]!, raw.positions[v * 3 + 1]!, raw.positions[v * 3 + 2]!];
      const p = [m[0]! * x + m[4]! * y + m[8]! * z + m[12]!, m[1]! * x + m[5]! * y + m[9]! * z + m[13]!, m[2]! * x + m[6]! * y + m[10]! * z + m[14]!];
      // The nearest vertex of the built head (vertices are renumbered) is that point.
      let best = Infinity;
      for (let i = 0; i < b.length; i += 3) best = Math.min(best, Math.hypot(b[i]! - p[0]!, b[i + 1]! - p[1]!, b[i + 2]! - p[2]!));
      off = Math.max(off, best);
    }
    expect(off).toBeLessThan(1e-5);
  });
});
