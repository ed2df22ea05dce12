import { describe, expect, it } from 'vitest';
import { buildMannequinHead } from '../../../src/geometry/head/mannequin';
import { distanceAt } from '../../../src/geometry/head/DistanceGrid';
import { fitGroomToHead, guessUnit, guessUp, orientation, sameFrameAsHead, GROOM_UPS } from '../../../src/io/groom/groomPlacement';
import { detectHeadOrientation, orientationMatrix, TURNS } from '../../../src/geometry/head/headOrientation';
import { buildImportedHead } from '../../../src/geometry/head/importedHead';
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

  it('stands a groom up as it stands up a head from the same scene, for every up and turn', () => {
    // A groom set to the up and turn its head was read with must face the way that head does (−x up once faced the back).
    for (const up of GROOM_UPS) {
      for (const turn of TURNS) {
        const h = orientationMatrix({ up, turn });
        const head = [h[0]!, h[4]!, h[8]!, h[1]!, h[5]!, h[9]!, h[2]!, h[6]!, h[10]!];
        orientation(up, turn).forEach((v, i) => expect(v, `${up} turned ${turn}: entry ${i}`).toBeCloseTo(head[i]!, 9));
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

describe('a head and a groom from one scene', () => {
  // The mannequin as another tool would save it: z up, in centimetres, off the origin; and a groom made on it in that file's frame.
  const toFile = (x: number, y: number, z: number): [number, number, number] => [x * 100 + 12, -z * 100 - 3, y * 100 + 150];
  const fileMesh = new Float32Array(head.positions.length);
  for (let i = 0; i < fileMesh.length; i += 3) fileMesh.set(toFile(head.positions[i]!, head.positions[i + 1]!, head.positions[i + 2]!), i);
  const built = buildImportedHead({ positions: fileMesh, indices: head.indices }, { id: 'scene-head', orientation: detectHeadOrientation(fileMesh, head.indices) });
  const target = () => ({ scalp: bounds(built.head), distance: built.head.distance, headFrame: built.report.matrix });
  /** Strands 6 cm long from scalp triangle centres, straight out, in file units; `shift` moves them all. */
  function groom(shift: [number, number, number] = [0, 0, 0]) {
    const strands = Array.from(head.scalpTriangles).filter((_, i) => i % 7 === 0);
    const points = new Float32Array(strands.length * 2 * 3);
    strands.forEach((t, s) => {
      const c = [0, 1, 2].map((k) => head.topology.centroids[t * 3 + k]!) as [number, number, number];
      const n = [0, 1, 2].map((k) => head.normals[head.indices[t * 3]! * 3 + k]!) as [number, number, number];
      points.set(toFile(...c).map((v, k) => v + shift[k]!), s * 6);
      points.set(toFile(c[0] + 0.06 * n[0], c[1] + 0.06 * n[1], c[2] + 0.06 * n[2]).map((v, k) => v + shift[k]!), s * 6 + 3);
    });
    const firstPoint = Uint32Array.from({ length: strands.length + 1 }, (_, s) => s * 2);
    const roots = new Float32Array(strands.length * 3);
    for (let s = 0; s < strands.length; s++) roots.set(points.subarray(s * 6, s * 6 + 3), s * 3);
    const lo: [number, number, number] = [Infinity, Infinity, Infinity];
    const hi: [number, number, number] = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < points.length; i++) {
      lo[i % 3] = Math.min(lo[i % 3]!, points[i]!);
      hi[i % 3] = Math.max(hi[i % 3]!, points[i]!);
    }
    return { strandCount: strands.length, firstPoint, points, roots, bounds: { min: lo, max: hi } };
  }

  it('places the groom by the head’s own transform when its roots lie on that head: the roots land on the skin where the files put them', () => {
    const g = groom();
    const placement = fitGroomToHead(g.roots, g.bounds, [0, 0, 1], target());
    expect(placement.frame).toEqual(built.report.matrix);
    expect(placement.scale).toBeCloseTo(built.report.scale, 9);
    const placed = resampleGroom(g, placement, 2);
    let worst = 0;
    for (let s = 0; s < g.strandCount; s++) worst = Math.max(worst, Math.abs(distanceAt(built.head.distance, placed[s * 6]!, placed[s * 6 + 1]!, placed[s * 6 + 2]!)));
    expect(worst, 'metres from the skin, worst root').toBeLessThan(0.0015);
    expect(sameFrameAsHead(g.roots, target())!.median).toBeLessThan(0.0005);
  });

  it('fits by guesses instead where the roots do not lie on the head in its frame, or there is no imported head', () => {
    const off = groom([0, 0, 4]);
    expect(sameFrameAsHead(off.roots, target())).toBeNull();
    expect(fitGroomToHead(off.roots, off.bounds, [0, 0, 1], target()).frame).toBeUndefined();
    const g = groom();
    expect(fitGroomToHead(g.roots, g.bounds, [0, 0, 1], { scalp: bounds(built.head), distance: built.head.distance }).frame).toBeUndefined();
    // Chosen by hand (an up axis, a turn, a scale), the fit is what the user asked for.
    expect(fitGroomToHead(g.roots, g.bounds, [0, 0, 1], target(), { up: '+z', turn: 0 }).frame).toBeUndefined();
  });
});

function bounds(h: { scalpTriangles: Uint32Array; topology: { centroids: Float64Array } }) {
  const min: [number, number, number] = [Infinity, Infinity, Infinity];
  const max: [number, number, number] = [-Infinity, -Infinity, -Infinity];
  for (const t of h.scalpTriangles) for (let k = 0; k < 3; k++) {
    min[k] = Math.min(min[k]!, h.topology.centroids[t * 3 + k]!);
    max[k] = Math.max(max[k]!, h.topology.centroids[t * 3 + k]!);
  }
  return { min, max };
}
