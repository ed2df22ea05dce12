import fc from 'fast-check';
import { beforeAll, describe, expect, it } from 'vitest';
import { distanceAt } from '../../../src/geometry/head/DistanceGrid';
import type { HeadMesh } from '../../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../../src/geometry/head/mannequin';
import { emptyStyle, type HairStyle, type Vec3 } from '../../../src/model/HairStyle';
import { combWisps, createWisp, OpError } from '../../../src/model/ops';
import { keyStrandLength } from '../../../src/model/ops/combWisps';
import { PRESETS } from '../../../src/model/presets/presetStyles';
import { runs, scaledTimeout } from '../../fuzzSettings';
import { validateStyle } from '../../../src/model/validateStyle';
import { extremeScalpTriangle, id, isFrozenAll } from '../styleFixtures';

let head: HeadMesh;
let style: HairStyle;
let crown: number;
let side: number;
beforeAll(() => {
  head = buildMannequinHead();
  crown = extremeScalpTriangle(head, (c) => c[1]);
  // High on the left side, above the ear.
  side = extremeScalpTriangle(head, (c) => c[0] + 0.5 * c[1]);
  style = createWisp(createWisp(emptyStyle(head, 'Comb'), { head, triangles: [crown] }), { head, triangles: [side] });
});

const length = (points: readonly Vec3[]): number => points.slice(1).reduce((l, p, i) => l + Math.hypot(p[0] - points[i]![0], p[1] - points[i]![1], p[2] - points[i]![2]), 0);

describe('combWisps', () => {
  it('lays a crown wisp back along the skin when combed backward, keeping its root, length and control points', () => {
    const before = style.wisps[0]!;
    const next = combWisps(style, { head, wispIds: [before.id], direction: [0, 0, -1] });
    const after = next.wisps[0]!.keyStrand;
    expect(after[0]).toBe(before.keyStrand[0]);
    expect(after).toHaveLength(before.keyStrand.length);
    expect(length(after)).toBeGreaterThan(0.85 * length(before.keyStrand));
    expect(length(after)).toBeLessThan(1.15 * length(before.keyStrand));
    // Back of the root, and close to the head (resting on it, not standing up).
    expect(after.at(-1)![2]).toBeLessThan(after[0]![2] - 0.03);
    for (const p of after.slice(1)) expect(distanceAt(head.distance, p[0], p[1], p[2])).toBeLessThan(0.03);
    for (const p of after.slice(1)) expect(distanceAt(head.distance, p[0], p[1], p[2])).toBeGreaterThan(0.001);
  });

  it('a side wisp combed down falls below its root; the other wisp keeps its identity', () => {
    const next = combWisps(style, { head, wispIds: [style.wisps[1]!.id], direction: [0, -1, 0] });
    const after = next.wisps[1]!.keyStrand;
    expect(after.at(-1)![1]).toBeLessThan(after[0]![1] - 0.05);
    expect(next.wisps[0]).toBe(style.wisps[0]);
    expect(isFrozenAll(next)).toBe(true);
    expect(validateStyle(JSON.parse(JSON.stringify(next)), head).ok).toBe(true);
  });

  it('refuses a zero direction and a wisp that is not there', () => {
    expect(() => combWisps(style, { head, wispIds: [style.wisps[0]!.id], direction: [0, 0, 0] })).toThrow(OpError);
    expect(() => combWisps(style, { head, wispIds: [id('nope')], direction: [0, -1, 0] })).toThrow(/no wisp nope/);
  });

  it('keeps every key strand\'s length, along its spline, within 1 % over a hundred random strokes', () => {
    const direction = fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true })).filter(([x, y, z]) => Math.hypot(x, y, z) > 0.1);
    const stroke = fc.record({ direction, wisps: fc.subarray([0, 1], { minLength: 1 }) });
    const before = style.wisps.map((w) => keyStrandLength(w.keyStrand));
    fc.assert(
      fc.property(fc.array(stroke, { minLength: 100, maxLength: 100 }), (strokes) => {
        let doc = style;
        for (const { direction: [x, y, z], wisps } of strokes) doc = combWisps(doc, { head, wispIds: wisps.map((i) => doc.wisps[i]!.id), direction: [x, y, z] });
        doc.wisps.forEach((w, i) => expect(Math.abs(keyStrandLength(w.keyStrand) / before[i]! - 1)).toBeLessThan(0.01));
      }),
      { numRuns: runs(3) },
    );
  }, scaledTimeout(60_000));

  it('keeps long hair its length where the comb can take it no further along the skin (up over the crown, back into the head, forward into the face): it stands up where combed upward and hangs otherwise', () => {
    // Resting on the skin there, a strand wandered to and fro and the fitted key strand came out up to 88 % short.
    const long = PRESETS['long-straight'].build(head);
    const wisps = long.wisps.filter((_, i) => i % 6 === 0);
    for (const direction of [[0, 1, 0], [0, 0.2, -1], [0, 0, 1]] as Vec3[]) {
      const next = combWisps(long, { head, wispIds: wisps.map((w) => w.id), direction });
      for (const wisp of wisps) {
        const combed = next.wisps.find((w) => w.id === wisp.id)!;
        expect(Math.abs(keyStrandLength(combed.keyStrand) / keyStrandLength(wisp.keyStrand) - 1), `${wisp.id} combed ${direction.join(',')}`).toBeLessThan(0.01);
      }
    }
    // Combed up, hair on the crown stands up the way it is combed; combed back over the back of the head, it hangs down it.
    const top = wisps.reduce((a, b) => (b.keyStrand[0]![1] > a.keyStrand[0]![1] ? b : a));
    const up = combWisps(long, { head, wispIds: [top.id], direction: [0, 1, 0] }).wisps.find((w) => w.id === top.id)!;
    expect(up.keyStrand.at(-1)![1]).toBeGreaterThan(top.keyStrand[0]![1] + 0.1);
    const back = combWisps(long, { head, wispIds: [top.id], direction: [0, 0.2, -1] }).wisps.find((w) => w.id === top.id)!;
    expect(back.keyStrand.at(-1)![1]).toBeLessThan(top.keyStrand[0]![1] - 0.1);
  }, scaledTimeout(60_000));

  it('keeps long hair its length within 1 % over a hundred random strokes, each combing some of six wisps from crown to nape', () => {
    // Long strands reach the places short ones never do: over the crown, round the back, into the face and shoulders.
    const long = PRESETS['long-straight'].build(head);
    const byHeight = [...long.wisps].sort((a, b) => b.keyStrand[0]![1] - a.keyStrand[0]![1]);
    const picked = [0, 1, 2, 3, 4, 5].map((k) => byHeight[Math.floor((k * (byHeight.length - 1)) / 5)]!);
    const doc0: HairStyle = { ...long, wisps: picked };
    const before = picked.map((w) => keyStrandLength(w.keyStrand));
    const direction = fc.tuple(fc.integer({ min: -100, max: 100 }), fc.integer({ min: -100, max: 100 }), fc.integer({ min: -100, max: 100 })).filter(([x, y, z]) => Math.hypot(x, y, z) > 10);
    const stroke = fc.record({ direction, wisps: fc.subarray([0, 1, 2, 3, 4, 5], { minLength: 1 }) });
    fc.assert(
      fc.property(fc.array(stroke, { minLength: 100, maxLength: 100 }), (strokes) => {
        let doc = doc0;
        for (const { direction: [x, y, z], wisps } of strokes) doc = combWisps(doc, { head, wispIds: wisps.map((i) => doc.wisps[i]!.id), direction: [x, y, z] });
        doc.wisps.forEach((w, i) => expect(Math.abs(keyStrandLength(w.keyStrand) / before[i]! - 1), `${w.id}`).toBeLessThan(0.01));
      }),
      { numRuns: runs(1) },
    );
  }, scaledTimeout(120_000));

  it('no wisps named: the same document', () => {
    expect(combWisps(style, { head, wispIds: [], direction: [0, -1, 0] })).toBe(style);
  });
});
