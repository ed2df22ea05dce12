import { beforeAll, describe, expect, it } from 'vitest';
import { distanceAt } from '../../../../src/geometry/head/DistanceGrid';
import type { HeadMesh } from '../../../../src/geometry/head/HeadMesh';
import type { HairStyle, Vec3 } from '../../../../src/model/HairStyle';
import { BRUSH_LIFT, keepOutOfHead, settleStrand, trimKeyStrand } from '../../../../src/model/ops/brushes/settleKeyStrand';
import { sampleStrand, segmentLengths } from '../../../../src/model/ops/brushes/strandsUnderBrush';
import { keyStrandLength } from '../../../../src/model/ops/combWisps';
import { loadFixture, norm, sub } from './brushFixtures';

let head: HeadMesh;
let style: HairStyle;
beforeAll(() => {
  ({ head, style } = loadFixture());
});

const out = (p: Vec3): number => distanceAt(head.distance, p[0], p[1], p[2]);
/** The strand with every point but the root drawn a fifth of the way toward the head's centre (the origin): through the skull. */
const sunk = (points: readonly Vec3[]): Vec3[] => points.map((p, i) => (i === 0 ? p : [0.8 * p[0], 0.8 * p[1], 0.8 * p[2]]));

describe('keepOutOfHead', () => {
  it('lifts a point pushed into the skin and leaves unmoved points alone', () => {
    const old = style.wisps[10]!.keyStrand;
    const moved = old.map((p, i) => (i === 2 ? sunk(old)[2]! : p));
    expect(out(moved[2]!)).toBeLessThan(0);
    const kept = keepOutOfHead(head, moved, old);
    expect(out(kept[2]!)).toBeGreaterThanOrEqual(Math.min(BRUSH_LIFT, out(old[2]!)) - 1e-6);
    kept.forEach((p, i) => i !== 2 && expect(p).toBe(old[i]));
  });
});

describe('settleStrand', () => {
  it('relays a strand sunk into the skull over it: every span its length, every point out', () => {
    for (const relay of ['follow', 'directions'] as const) {
      const old = style.wisps[10]!.keyStrand;
      const spans = segmentLengths(old);
      const settled = settleStrand(head, sunk(old), old, spans, relay, null);
      expect(settled[0]).toBe(old[0]);
      // A span may give up micrometres where a point could not both reach and clear the skin.
      segmentLengths(settled).forEach((l, i) => expect(Math.abs(l - spans[i]!)).toBeLessThan(1e-4));
      for (const p of settled.slice(1)) expect(out(p)).toBeGreaterThanOrEqual(0);
    }
  });

  it('with a length, brings the spline to it', () => {
    const old = style.wisps[10]!.keyStrand;
    const length = keyStrandLength(old);
    const settled = settleStrand(head, sunk(old), old, segmentLengths(old), 'follow', length);
    expect(Math.abs(keyStrandLength(settled) / length - 1)).toBeLessThan(1e-3);
    for (const p of settled.slice(1)) expect(out(p)).toBeGreaterThanOrEqual(0);
  });
});

describe('trimKeyStrand', () => {
  it('keeps the strand on its own curve and as long as asked, within a per cent', () => {
    const strand = style.wisps[7]!.keyStrand;
    const samples = sampleStrand(strand);
    const length = 0.6 * samples.length;
    const trimmed = trimKeyStrand(strand[0]!, samples, length, strand.length);
    expect(trimmed).toHaveLength(strand.length);
    expect(Math.abs(keyStrandLength(trimmed) / length - 1)).toBeLessThan(0.01);
    const offCurve = (p: Vec3): number => {
      let best = Infinity;
      for (let k = 0; k < samples.count; k++) best = Math.min(best, norm(sub(p, [samples.positions[k * 3]!, samples.positions[k * 3 + 1]!, samples.positions[k * 3 + 2]!])));
      return best;
    };
    for (const p of trimmed) expect(offCurve(p)).toBeLessThan(0.001);
  });
});
