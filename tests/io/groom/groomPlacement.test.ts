import { describe, expect, it } from 'vitest';
import { buildMannequinHead } from '../../../src/geometry/head/mannequin';
import { distanceAt } from '../../../src/geometry/head/DistanceGrid';
import { fitGroomToHead, guessUnit, guessUp, orientation, GROOM_UPS } from '../../../src/io/groom/groomPlacement';
import { resampleGroom } from '../../../src/io/groom/resampleGroom';

const head = buildMannequinHead();
function scalpBounds() {
  const min: [number, number, number] = [Infinity, Infinity, Infinity];
  const max: [number, number, number] = [-Infinity, -Infinity, -Infinity];
  for (const t of head.scalpTriangles) for (let k = 0; k < 3; k++) {
    min[k] = Math.min(min[k]!, head.topology.centroids[t * 3 + k]!);
    max[k] = Math.max(max[k]!, head.topology.centroids[t * 3 + k]!);
  }
  return { min, max };
}

describe('groom placement', () => {
  it('reads a groom’s unit from its size', () => {
    expect(guessUnit(236)).toEqual({ unit: 'mm', scale: 0.001 });
    expect(guessUnit(0.9)).toEqual({ unit: 'm', scale: 1 });
    expect(guessUnit(25)).toEqual({ unit: 'cm', scale: 0.01 });
    expect(guessUnit(1e7).unit).toBe('fitted');
    expect(guessUnit(1e7).scale * 1e7).toBeCloseTo(0.3, 6);
  });

  it('keeps y up unless the hair would all run sideways', () => {
    expect(guessUp([0, -1, 0])).toBe('+y');
    expect(guessUp([-68, 0.6, -0.3])).toBe('+x');
    expect(guessUp([0.001, 0.008, -0.088])).toBe('+y');
  });

  it('turns every up axis to +y with a proper rotation', () => {
    const axis = { '+x': [1, 0, 0], '-x': [-1, 0, 0], '+y': [0, 1, 0], '-y': [0, -1, 0], '+z': [0, 0, 1], '-z': [0, 0, -1] } as const;
    for (const up of GROOM_UPS) {
      for (const turn of [0, 90, 180, 270]) {
        const m = orientation(up, turn);
        const v = axis[up];
        const y = [0, 1, 2].map((i) => m[i * 3]! * v[0] + m[i * 3 + 1]! * v[1] + m[i * 3 + 2]! * v[2]);
        expect(y[0]).toBeCloseTo(0, 9);
        expect(y[1]).toBeCloseTo(1, 9);
        expect(y[2]).toBeCloseTo(0, 9);
        const det = m[0]! * (m[4]! * m[8]! - m[5]! * m[7]!) - m[1]! * (m[3]! * m[8]! - m[5]! * m[6]!) + m[2]! * (m[3]! * m[7]! - m[4]! * m[6]!);
        expect(det).toBeCloseTo(1, 9);
      }
    }
  });

  it('puts the roots of a groom in millimetres, in its own frame, on the scalp', () => {
    // A cap of roots 8 cm across, in mm, far from the origin, hanging down its own −y.
    const roots: number[] = [];
    for (let i = 0; i < 200; i++) {
      const a = (i / 200) * Math.PI * 2;
      const r = 40 * Math.sqrt((i % 10) / 10);
      roots.push(500 + r * Math.cos(a), 800 - (r * r) / 100, 300 + r * Math.sin(a));
    }
    // The whole groom: roots and the 25 cm the hair hangs below them.
    const bounds = { min: [460, 550, 260] as [number, number, number], max: [540, 800, 340] as [number, number, number] };
    const placement = fitGroomToHead(Float32Array.from(roots), bounds, [0, -150, 0], { scalp: scalpBounds(), distance: head.distance });
    expect(placement.unit).toBe('mm');
    expect(placement.up).toBe('+y');
    let worst = 0;
    for (let i = 0; i < roots.length; i += 3) {
      const d = distanceAt(head.distance, roots[i]! * 0.001 + placement.offset[0], roots[i + 1]! * 0.001 + placement.offset[1], roots[i + 2]! * 0.001 + placement.offset[2]);
      worst = Math.max(worst, Math.abs(d));
    }
    expect(worst, 'every root within 2 cm of the skin').toBeLessThan(0.02);
  });
});

describe('resampleGroom', () => {
  it('spaces points evenly along each strand and places them', () => {
    // Strand 0: a bent line of 3 points, lengths 1 and 3; strand 1: a single point.
    const groom = { strandCount: 2, firstPoint: Uint32Array.from([0, 3, 4]), points: Float32Array.from([0, 0, 0, 1, 0, 0, 1, 3, 0, 5, 5, 5]) };
    const out = resampleGroom(groom, { scale: 2, offset: [10, 0, 0], up: '+y', turn: 0 }, 5);
    const p = (s: number, k: number) => Array.from(out.subarray((s * 5 + k) * 3, (s * 5 + k) * 3 + 3));
    expect(p(0, 0)).toEqual([10, 0, 0]);
    expect(p(0, 1)).toEqual([12, 0, 0]); // 1 of 4 units along, doubled
    expect(p(0, 2)[0]).toBeCloseTo(12, 6);
    expect(p(0, 2)[1]).toBeCloseTo(2, 6);
    expect(p(0, 4)).toEqual([12, 6, 0]);
    for (let k = 0; k < 5; k++) expect(p(1, k)).toEqual([20, 10, 10]);
  });
});
