import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import { mannequinSdf } from '../../src/geometry/head/mannequinSdf';
import { defaultKeyStrand, KEY_STRAND_CLEARANCE } from '../../src/model/defaultKeyStrand';
import type { Vec3 } from '../../src/model/HairStyle';
import { anchorNormal } from '../../src/model/scalpAnchor';
import { centroid, extremeScalpTriangle } from './styleFixtures';

let head: HeadMesh;
let sample: number[];
let strands: Vec3[][];
beforeAll(() => {
  head = buildMannequinHead();
  // Every 25th scalp triangle: about 900 roots all over the scalp.
  sample = Array.from(head.scalpTriangles).filter((_, i) => i % 25 === 0);
  strands = sample.map((t) => defaultKeyStrand(head, t));
});

const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const length = (a: Vec3): number => Math.hypot(a[0], a[1], a[2]);

/** Distance from p to the nearest mesh vertex: an upper bound on its distance to the mesh. */
function nearestVertexDistance(p: Vec3): number {
  let best = Infinity;
  const P = head.positions;
  for (let v = 0; v < P.length / 3; v++) best = Math.min(best, Math.hypot(p[0] - P[v * 3]!, p[1] - P[v * 3 + 1]!, p[2] - P[v * 3 + 2]!));
  return best;
}

describe('the default key strand', () => {
  it('has five control points, the root on the anchor centroid, about 0.12 m long', () => {
    for (let i = 0; i < sample.length; i++) {
      const s = strands[i]!;
      expect(s).toHaveLength(5);
      expect(s[0]).toEqual(centroid(head, sample[i]!));
      let total = 0;
      for (let k = 1; k < s.length; k++) total += length(sub(s[k]!, s[k - 1]!));
      expect(total).toBeGreaterThan(0.1);
      expect(total).toBeLessThanOrEqual(0.1200001);
    }
  });

  it('leaves along the scalp normal', () => {
    for (let i = 0; i < sample.length; i++) {
      const s = strands[i]!;
      const first = sub(s[1]!, s[0]!);
      const n = anchorNormal(head, sample[i]!);
      const cos = (first[0] * n[0] + first[1] * n[1] + first[2] * n[2]) / length(first);
      expect(cos).toBeGreaterThan(0.95);
    }
  });

  it('keeps every control point after the root at least 5 mm outside the head', () => {
    let closestSdf = Infinity;
    for (const s of strands) {
      for (let k = 1; k < s.length; k++) {
        const p = s[k]!;
        closestSdf = Math.min(closestSdf, mannequinSdf(p[0], p[1], p[2]));
      }
    }
    // The sculpt's own distance field is the truth the mesh approximates.
    expect(closestSdf).toBeGreaterThanOrEqual(KEY_STRAND_CLEARANCE);
    // And against the mesh itself, on a smaller sample (brute force).
    for (const s of strands.filter((_, i) => i % 10 === 0)) {
      for (let k = 1; k < s.length; k++) expect(nearestVertexDistance(s[k]!)).toBeGreaterThanOrEqual(KEY_STRAND_CLEARANCE);
    }
  });

  it('never hangs in front of the face: hair on the front half goes back, none crosses to the other side', () => {
    for (const s of strands) {
      const root = s[0]!;
      const tip = s[4]!;
      // From the front half of the head, back by 1 cm at least; from the nape, it may follow the neck forward a little.
      if (root[2] > 0) expect(tip[2]).toBeLessThan(root[2] - 0.01);
      else expect(tip[2]).toBeLessThan(root[2] + 0.02);
      if (Math.abs(root[0]) > 0.02) expect(Math.sign(tip[0])).toBe(Math.sign(root[0]));
      // Nothing below the brow (y < 0.06) comes further forward than the cheeks.
      for (const p of s) if (p[1] < 0.06) expect(p[2]).toBeLessThan(0.07);
    }
  });

  it('falls down the back from the crown, down the side from the side, down from the nape', () => {
    const crown = defaultKeyStrand(head, extremeScalpTriangle(head, (c) => c[1]));
    expect(crown[4]![1]).toBeLessThan(crown[0]![1] - 0.01);
    expect(crown[4]![2]).toBeLessThan(crown[0]![2] - 0.05);

    const side = defaultKeyStrand(head, extremeScalpTriangle(head, (c) => c[0] - Math.abs(c[1] - 0.05) - Math.abs(c[2])));
    expect(side[0]![0]).toBeGreaterThan(0.05);
    expect(side[4]![1]).toBeLessThan(side[0]![1] - 0.07);
    expect(side[4]![0]).toBeGreaterThan(side[0]![0]);

    const nape = defaultKeyStrand(head, extremeScalpTriangle(head, (c) => -c[1] - Math.abs(c[0])));
    expect(nape[4]![1]).toBeLessThan(nape[0]![1] - 0.08);
  });

  it('sweeps hairline hair up and back over the head', () => {
    const front = extremeScalpTriangle(head, (c) => c[2] - Math.abs(c[0]));
    const s = defaultKeyStrand(head, front);
    expect(s[4]![2]).toBeLessThan(s[0]![2] - 0.03);
    expect(s[4]![1]).toBeGreaterThan(s[0]![1]);
  });

  it('is symmetric: the mirror triangle grows the mirror strand', () => {
    for (const t of sample.slice(0, 100)) {
      const a = defaultKeyStrand(head, t);
      const b = defaultKeyStrand(head, head.mirror[t]!);
      for (let k = 0; k < 5; k++) {
        expect(b[k]![0]).toBeCloseTo(-a[k]![0], 5);
        expect(b[k]![1]).toBeCloseTo(a[k]![1], 5);
        expect(b[k]![2]).toBeCloseTo(a[k]![2], 5);
      }
    }
  });
});
