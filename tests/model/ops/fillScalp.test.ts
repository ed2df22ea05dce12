import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../../src/geometry/head/mannequin';
import { defaultKeyStrand } from '../../../src/model/defaultKeyStrand';
import { emptyStyle, DEFAULT_WISP_PARAMS, type HairStyle, type Vec3 } from '../../../src/model/HairStyle';
import { defaultModifier, mirrorModifiers, type WaveModifier } from '../../../src/model/modifiers';
import { createWisp, fillScalp, moveControlPoint, OpError, setDefaultModifiers } from '../../../src/model/ops';
import { reflectKeyStrand } from '../../../src/model/ops/mirrorWisp';
import { snapChangedWisps } from '../../../src/model/precision';
import { validateStyle } from '../../../src/model/validateStyle';
import { LIE_AT, median, neighbourLieAngles } from '../keyStrandLie';
import { extremeScalpTriangle, isFrozenAll } from '../styleFixtures';

let head: HeadMesh;
let bald: HairStyle;
beforeAll(() => {
  head = buildMannequinHead();
  bald = emptyStyle(head, 'Fill');
});

const nearestTriangle = (p: Vec3): number => extremeScalpTriangle(head, (c) => -Math.hypot(c[0] - p[0], c[1] - p[1], c[2] - p[2]));

function patchAround(t: number, count: number): number[] {
  const out = [t];
  const seen = new Set(out);
  for (let i = 0; i < out.length && out.length < count; i++) {
    for (let e = 0; e < 3; e++) {
      const n = head.topology.adjacency[out[i]! * 3 + e]!;
      if (n >= 0 && head.scalpMask[n] === 1 && !seen.has(n)) {
        seen.add(n);
        out.push(n);
      }
    }
  }
  return out.slice(0, count);
}

/** What the test does by hand: three wisps grown on the right of the crown, one of them shaped (its tip pulled 8 cm down and back). */
function threeWispsOneShaped(): HairStyle {
  let style = bald;
  for (const p of [[0.03, 0.12, -0.01], [0.05, 0.11, 0.02], [0.06, 0.1, -0.04]] as Vec3[]) {
    style = snapChangedWisps(style, createWisp(style, { head, triangles: patchAround(nearestTriangle(p), 40), shape: 'neighbours' }));
  }
  const wisp = style.wisps[1]!;
  const tip = wisp.keyStrand.at(-1)!;
  return moveControlPoint(style, { wispId: wisp.id, index: wisp.keyStrand.length - 1, position: [tip[0] + 0.01, tip[1] - 0.08, tip[2] - 0.03] });
}

/** Scalp triangles with a wisp, as a fraction of the scalp. */
const coverage = (style: HairStyle): number => new Set(style.wisps.flatMap((w) => w.triangles)).size / head.scalpTriangles.length;

/** Each triangle in at most one wisp. */
const disjoint = (style: HairStyle): boolean => style.wisps.reduce((n, w) => n + w.triangles.length, 0) === new Set(style.wisps.flatMap((w) => w.triangles)).size;

describe('fillScalp', () => {
  it('covers a bald head with wisps of about the chosen size, mirrored across the head, each shaped as the combed default', () => {
    const filled = fillScalp(bald, { head, wispArea: 4 });
    expect(coverage(filled)).toBe(1);
    expect(disjoint(filled)).toBe(true);
    // 715 cm² of scalp in wisps of about 4 cm².
    expect(filled.wisps.length).toBeGreaterThan(150);
    expect(filled.wisps.length).toBeLessThan(210);
    expect(filled.wisps.map((w) => w.id)).toEqual(filled.wisps.map((_, i) => `w${i + 1}`));
    for (let i = 0; i < filled.wisps.length; i += 2) {
      const [right, left] = [filled.wisps[i]!, filled.wisps[i + 1]!];
      expect(left.triangles[0]).toBe(head.mirror[right.triangles[0]!]);
      expect([...left.triangles].sort((a, b) => a - b)).toEqual(right.triangles.map((t) => head.mirror[t]!).sort((a, b) => a - b));
      expect(left.keyStrand).toEqual(reflectKeyStrand(right.keyStrand));
      expect(right.keyStrand).toEqual(defaultKeyStrand(head, right.triangles[0]!));
      expect(right.params).toBe(DEFAULT_WISP_PARAMS);
    }
    expect(validateStyle(JSON.parse(JSON.stringify(filled)), head)).toEqual({ ok: true, style: filled });
    expect(isFrozenAll(filled)).toBe(true);
  });

  it('after three wisps grown and one shaped: ≥ 99 % of the scalp covered, the new key strands lying like their neighbours', () => {
    const style = threeWispsOneShaped();
    const filled = fillScalp(style, { head, wispArea: 4 });
    expect(coverage(filled)).toBeGreaterThanOrEqual(0.99);
    expect(disjoint(filled)).toBe(true);
    for (let i = 0; i < 3; i++) expect(filled.wisps[i]).toBe(style.wisps[i]);
    const made = new Set(filled.wisps.slice(3).map((w) => w.id));
    const angles = neighbourLieAngles(filled, made);
    expect(angles).toHaveLength(made.size);
    // Degrees between each new key strand's tangent 2 cm from the root and its nearest neighbour's.
    expect(LIE_AT).toBe(0.02);
    expect(median(angles)).toBeLessThan(20);
    // The shaped wisp's neighbours took its length: longer than the combed default.
    const shaped = style.wisps[1]!;
    const nextTo = filled.wisps.slice(3).filter((w) => Math.hypot(...(w.keyStrand[0]!.map((x, k) => x - shaped.keyStrand[0]![k]!) as [number, number, number])) < 0.03);
    expect(nextTo.length).toBeGreaterThan(0);
    const tipDrop = (w: { keyStrand: readonly Vec3[] }): number => w.keyStrand[0]![1] - w.keyStrand.at(-1)![1];
    for (const w of nextTo) expect(tipDrop(w)).toBeGreaterThan(tipDrop({ keyStrand: defaultKeyStrand(head, w.triangles[0]!) }));
    expect(validateStyle(JSON.parse(JSON.stringify(filled)), head).ok).toBe(true);
  });

  it('is the same every time', () => {
    const style = threeWispsOneShaped();
    expect(JSON.stringify(fillScalp(style, { head, wispArea: 3 }))).toBe(JSON.stringify(fillScalp(style, { head, wispArea: 3 })));
  });

  it('mirrors the default modifiers onto the mirror half', () => {
    const wave: WaveModifier = { ...(defaultModifier('wave') as WaveModifier), direction: 30 };
    const style = setDefaultModifiers(bald, { modifiers: [wave] });
    const filled = fillScalp(style, { head, wispArea: 16 });
    expect(filled.wisps[0]!.modifiers).toBe(style.defaultModifiers);
    expect(filled.wisps[1]!.modifiers).toEqual(mirrorModifiers(style.defaultModifiers));
    expect((filled.wisps[1]!.modifiers[0] as WaveModifier).direction).toBe(-30);
  });

  it('covers only the free triangles of the ones given, leaving the rest of the scalp and every wisp as they were', () => {
    const style = threeWispsOneShaped();
    const region = patchAround(style.wisps[0]!.triangles[0]!, 900);
    const owned = new Set(style.wisps.flatMap((w) => w.triangles));
    const free = region.filter((t) => !owned.has(t));
    const filled = fillScalp(style, { head, wispArea: 2, triangles: region });
    const made = filled.wisps.slice(3);
    expect(new Set(made.flatMap((w) => w.triangles))).toEqual(new Set(free));
    expect(disjoint(filled)).toBe(true);
    for (let i = 0; i < 3; i++) expect(filled.wisps[i]).toBe(style.wisps[i]);
    // One side of the head only: no mirror images, every wisp with the style's own stack.
    for (const w of made) expect(w.modifiers).toBe(style.defaultModifiers);
    expect(made.map((w) => w.id)).toEqual(made.map((_, i) => `w${i + 4}`));
  });

  it('makes one wisp per separate piece at least, so every free triangle is covered', () => {
    // Two far-apart single triangles and a patch: three pieces, however large the wisps.
    const a = nearestTriangle([0.08, 0.1, 0]);
    const b = nearestTriangle([-0.02, 0.06, -0.09]);
    const patch = patchAround(nearestTriangle([0.03, 0.12, 0.04]), 30);
    const filled = fillScalp(bald, { head, wispArea: 100, triangles: [a, b, ...patch, a] });
    expect(filled.wisps).toHaveLength(3);
    expect(new Set(filled.wisps.flatMap((w) => w.triangles))).toEqual(new Set([a, b, ...patch]));
  });

  it('covers a head without a mirror map all the same, unmirrored', () => {
    const unmirrored: HeadMesh = { ...head, mirror: new Int32Array(head.mirror.length).fill(-1) };
    const filled = fillScalp(bald, { head: unmirrored, wispArea: 8 });
    expect(coverage(filled)).toBe(1);
    expect(disjoint(filled)).toBe(true);
    const straddling = filled.wisps.filter((w) => {
      const sides = new Set(w.triangles.map((t) => Math.sign(head.topology.centroids[t * 3]!)));
      return sides.size > 1;
    });
    // Patches are grown from seeds anywhere now, so some cross the midline.
    expect(straddling.length).toBeGreaterThan(0);
  });

  it('returns the same style when there is nothing free to cover', () => {
    const full = fillScalp(bald, { head, wispArea: 8 });
    expect(fillScalp(full, { head, wispArea: 8 })).toBe(full);
    expect(fillScalp(full, { head, wispArea: 8, triangles: full.wisps[0]!.triangles })).toBe(full);
  });

  it.each<[string, () => HairStyle, RegExp]>([
    ['a wisp size out of range', () => fillScalp(bald, { head, wispArea: 0 }), /^fillScalp: the wisp size \(cm²\) must be from 0.1 to 100/],
    ['a triangle off the scalp', () => fillScalp(bald, { head, wispArea: 4, triangles: [offScalp()] }), /is not on the scalp$/],
    ['more wisps than a style holds', () => fillScalp(bald, { head, wispArea: 0.1 }), /takes about \d+ wisps; a style holds at most 2000/],
    [
      'more strands than the budget',
      () => fillScalp({ ...bald, hair: { ...bald.hair, densityScale: 4 }, density: { default: 1000, overrides: [] } }, { head, wispArea: 8 }),
      /more than the 300000 allowed$/,
    ],
  ])('refuses %s with an OpError', (_, call, message) => {
    expect(call).toThrow(OpError);
    expect(call).toThrow(message);
  });
});

/** A triangle of the head that is not scalp (the face). */
function offScalp(): number {
  for (let t = 0; t < head.scalpMask.length; t++) if (head.scalpMask[t] === 0) return t;
  throw new Error('the head is all scalp');
}
