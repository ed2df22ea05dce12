import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import { mannequinSdf } from '../../src/geometry/head/mannequinSdf';
import { rootCount, rootDither } from '../../src/geometry/roots/rootCount';
import { densityAt, densityChanges, expectedStrandCount } from '../../src/model/density';
import { rootId } from '../../src/geometry/roots/orderedRootField';
import { densityPerSquareMetre, HairGenerator, isPreviewRoot, PREVIEW_FRACTION, recountedTriangles, type WispStrands } from '../../src/model/HairGenerator';
import type { HairStyle, Wisp } from '../../src/model/HairStyle';
import { createWisp, moveControlPoint, setDensity, setHairParams, setWispParams } from '../../src/model/ops';
import { emptyStyle } from '../../src/model/HairStyle';
import { validateStyle } from '../../src/model/validateStyle';

let head: HeadMesh;
let style: HairStyle;

beforeAll(() => {
  head = buildMannequinHead();
  style = emptyStyle(head, 'three wisps');
  const scalp = head.scalpTriangles;
  for (const start of [100, 6000, 15000]) style = createWisp(style, { head, triangles: Array.from(scalp.subarray(start, start + 60)) });
});

function generator(s: HairStyle): HairGenerator {
  const g = new HairGenerator(head);
  g.setRootSettings({ density: s.density, densityScale: s.hair.densityScale, seed: s.hair.seed });
  return g;
}

function same(a: Float32Array, b: Float32Array): boolean {
  return Buffer.from(a.buffer, a.byteOffset, a.byteLength).equals(Buffer.from(b.buffer, b.byteOffset, b.byteLength));
}

/** The wisp's roots as `triangle:index`, in the order its strands come: the preview roots first, then the others, each in triangle order. */
function rootOrder(s: HairStyle, wisp: Wisp): string[] {
  const density = densityPerSquareMetre(head, s.density, s.hair.densityScale);
  const order: string[][] = [[], []];
  for (const t of wisp.triangles) {
    const n = rootCount(density[t]!, head.topology.areas[t]!, rootDither(t));
    for (let j = 0; j < n; j++) order[isPreviewRoot(rootId(t, j)) ? 0 : 1]!.push(`${t}:${j}`);
  }
  return [...order[0]!, ...order[1]!];
}

/** Each strand's bytes, keyed by the triangle it grows on and its index there. */
function strandsByRoot(s: HairStyle, wisp: Wisp, strands: WispStrands): Map<string, Float32Array> {
  const out = new Map<string, Float32Array>();
  const size = strands.pointsPerStrand * 3;
  const order = rootOrder(s, wisp);
  order.forEach((root, m) => out.set(root, strands.positions.subarray(m * size, (m + 1) * size)));
  expect(order.length).toBe(strands.strandCount);
  return out;
}

function preset(file: string): HairStyle {
  const result = validateStyle(JSON.parse(readFileSync(`public/styles/${file}`, 'utf8')), head);
  if (!result.ok) throw new Error(result.error.message);
  return result.style;
}

describe('hair generation', () => {
  it('grows density × area strands per wisp, pointsPerStrand points each', () => {
    const g = generator(style);
    let total = 0;
    for (const wisp of style.wisps) {
      const strands = g.generateWisp(wisp, style.hair);
      expect(strands.positions.length).toBe(strands.strandCount * style.hair.pointsPerStrand * 3);
      total += strands.strandCount;
    }
    expect(Math.abs(total - expectedStrandCount(style, head))).toBeLessThanOrEqual(3);
  });

  it('is byte-identical for the same style and seed', () => {
    const a = generator(style).generateWisp(style.wisps[1]!, style.hair);
    const b = generator(style).generateWisp(style.wisps[1]!, style.hair);
    expect(Buffer.from(a.positions.buffer).equals(Buffer.from(b.positions.buffer))).toBe(true);
  });

  it('editing one wisp leaves every other wisp’s bytes unchanged', () => {
    const g = generator(style);
    const before = style.wisps.map((w) => g.generateWisp(w, style.hair).positions);
    const moved = style.wisps[0]!;
    const tip = moved.keyStrand[moved.keyStrand.length - 1]!;
    let edited = moveControlPoint(style, { wispId: moved.id, index: moved.keyStrand.length - 1, position: [tip[0] + 0.01, tip[1], tip[2] - 0.01] });
    edited = setWispParams(edited, { wispId: moved.id, params: { maxOffset: 0.008 } });
    const after = edited.wisps.map((w) => g.generateWisp(w, edited.hair).positions);
    expect(Buffer.from(after[0]!.buffer).equals(Buffer.from(before[0]!.buffer))).toBe(false);
    for (let w = 1; w < style.wisps.length; w++) {
      expect(edited.wisps[w]).toBe(style.wisps[w]);
      expect(Buffer.from(after[w]!.buffer).equals(Buffer.from(before[w]!.buffer))).toBe(true);
    }
  });

  it('changes the roots when the seed changes, keeping the counts', () => {
    const other: HairStyle = { ...style, hair: { ...style.hair, seed: 99 } };
    const a = generator(style).generateWisp(style.wisps[2]!, style.hair);
    const b = generator(other).generateWisp(style.wisps[2]!, other.hair);
    expect(b.strandCount).toBe(a.strandCount);
    expect(Buffer.from(a.positions.buffer).equals(Buffer.from(b.positions.buffer))).toBe(false);
  });

  it.each(['smooth-medium.json', 'curly-short.json'])('puts no point of the %s preset inside the head', (file) => {
    const s = preset(file);
    const g = generator(s);
    let worst = Infinity;
    let strands = 0;
    for (const wisp of s.wisps) {
      const { positions, strandCount } = g.generateWisp(wisp, s.hair);
      strands += strandCount;
      for (let i = 0; i < positions.length; i += 3) {
        const d = mannequinSdf(positions[i]!, positions[i + 1]!, positions[i + 2]!);
        if (d < worst) worst = d;
      }
    }
    // Roots sit on the mesh (within its 0.1 mm of the true surface); everything else outside.
    expect(worst).toBeGreaterThan(-1e-4);
    expect(strands).toBeGreaterThan(90_000);
    // Presets cover the whole scalp, each triangle in one wisp.
    const covered = new Set(s.wisps.flatMap((w) => w.triangles));
    expect(covered.size).toBe(head.scalpTriangles.length);
  });

  it.each([
    ['lowers the density', 60],
    ['raises the density, within the field’s headroom', 165],
    ['raises the density above anything sampled so far', 260],
  ])('a density dab that %s (to %d/cm²) regrows only the wisp under it, and there only the painted triangles’ strands', (_, painted) => {
    const g = generator(style);
    const before = style.wisps.map((w) => g.generateWisp(w, style.hair));
    const held = g.rootField().positions; // sampled for 150/cm², with headroom to 170
    const dabbed = style.wisps[0]!;
    const triangles = dabbed.triangles.slice(10, 30); // an 8 mm dab: about 20 triangles
    const edited = setDensity(style, { head, triangles, density: painted });
    expect(edited.wisps).toEqual(style.wisps);

    // The generator that grew the old hair, told the new map in full …
    g.setRootSettings({ density: edited.density, densityScale: edited.hair.densityScale, seed: edited.hair.seed });
    // … one told only what changed (as the worker is) …
    const changes = densityChanges(head, style.density, edited.density);
    expect(Array.from(changes.triangles)).toEqual([...triangles].sort((a, b) => a - b));
    const incremental = generator(style);
    incremental.generateWisp(style.wisps[1]!, style.hair); // sampled before the edit
    const recounted = incremental.applyDensity({ triangles: changes.triangles, densities: changes.after });
    expect(recounted).toEqual(recountedTriangles(head, edited.hair.densityScale, changes));
    const count = (t: number, d: number) => rootCount(d * 1e4, head.topology.areas[t]!, rootDither(t));
    const differ = triangles.filter((t) => count(t, painted) !== count(t, densityAt(style.density, t)));
    expect(Array.from(recounted)).toEqual(differ.sort((a, b) => a - b));
    expect(differ.length).toBeGreaterThan(0);
    // … and a new one: all three grow the same bytes.
    const fresh = generator(edited);
    const after = edited.wisps.map((w) => g.generateWisp(w, edited.hair));
    edited.wisps.forEach((w, i) => {
      expect(same(incremental.generateWisp(w, edited.hair).positions, after[i]!.positions)).toBe(true);
      expect(same(fresh.generateWisp(w, edited.hair).positions, after[i]!.positions)).toBe(true);
    });

    // Within the headroom nothing was sampled; beyond it the field grew.
    expect(g.rootField().positions === held).toBe(painted <= 170);
    // The other wisps own no painted triangle: their hair is bit-identical.
    for (let w = 1; w < style.wisps.length; w++) expect(same(after[w]!.positions, before[w]!.positions)).toBe(true);
    // In the dabbed wisp, every strand on an unpainted triangle is too; the painted ones grow their new count.
    const old = strandsByRoot(style, dabbed, before[0]!);
    const now = strandsByRoot(edited, dabbed, after[0]!);
    let kept = 0;
    for (const [root, strand] of now) {
      const t = Number(root.split(':')[0]);
      if (triangles.includes(t) && !old.has(root)) continue; // a new root on a painted triangle
      expect(same(strand, old.get(root)!)).toBe(true);
      kept++;
    }
    expect(kept).toBeGreaterThan(0);
    const grown = triangles.reduce((n, t) => n + count(t, painted) - count(t, densityAt(style.density, t)), 0);
    expect(after[0]!.strandCount - before[0]!.strandCount).toBe(grown);
  });

  it('grows a wisp’s preview strands first, and grown alone they are those strands to the bit', () => {
    const g = generator(style);
    for (const wisp of style.wisps) {
      const all = g.generateWisp(wisp, style.hair);
      const preview = g.generateWisp(wisp, style.hair, 'preview');
      expect(preview.part).toBe('preview');
      expect(preview.strandCount).toBe(all.previewCount);
      expect(preview.previewCount).toBe(all.previewCount);
      expect(same(preview.positions, all.positions.subarray(0, all.previewCount * all.pointsPerStrand * 3))).toBe(true);
      // The roots in front are the preview roots.
      expect(rootOrder(style, wisp).slice(0, all.previewCount).every((root) => isPreviewRoot(rootId(...(root.split(':').map(Number) as [number, number]))))).toBe(true);
    }
  });

  it('makes the preview an even quarter of a wisp: its share of the strands, and spread over its triangles', () => {
    const g = generator(style);
    for (const wisp of style.wisps) {
      const all = g.generateWisp(wisp, style.hair);
      expect(Math.abs(all.previewCount / all.strandCount - PREVIEW_FRACTION)).toBeLessThan(0.05);
      // The preview's roots sit around the same middle as all the roots, within a tenth of the wisp's extent.
      const rootsOf = (from: number, to: number) => {
        const c = [0, 0, 0];
        for (let m = from; m < to; m++) for (let k = 0; k < 3; k++) c[k]! += all.positions[m * all.pointsPerStrand * 3 + k]! / (to - from);
        return c;
      };
      const middle = rootsOf(0, all.strandCount);
      const previewMiddle = rootsOf(0, all.previewCount);
      let extent = 0;
      for (let m = 0; m < all.strandCount; m++) {
        const o = m * all.pointsPerStrand * 3;
        extent = Math.max(extent, Math.hypot(all.positions[o]! - middle[0]!, all.positions[o + 1]! - middle[1]!, all.positions[o + 2]! - middle[2]!));
      }
      expect(Math.hypot(previewMiddle[0]! - middle[0]!, previewMiddle[1]! - middle[1]!, previewMiddle[2]! - middle[2]!)).toBeLessThan(0.1 * extent);
    }
  });

  it('recounts every triangle when the density scale changes, without sampling the roots again', () => {
    const g = generator(style);
    const points = g.rootField().positions;
    const halved = setHairParams(style, { params: { densityScale: 0.5 } });
    g.setRootSettings({ density: halved.density, densityScale: 0.5, seed: halved.hair.seed });
    expect(g.rootField().positions).toBe(points);
    const fresh = generator(halved);
    for (const wisp of halved.wisps) {
      const strands = g.generateWisp(wisp, halved.hair);
      expect(strands.strandCount).toBeLessThan(0.6 * generator(style).generateWisp(wisp, style.hair).strandCount);
      expect(same(strands.positions, fresh.generateWisp(wisp, halved.hair).positions)).toBe(true);
    }
  });

  it('names every triangle whose density a new map changes, whether it changes the overrides or the default', () => {
    const scalp = head.scalpTriangles;
    const painted = setDensity(style, { head, triangles: [scalp[5]!, scalp[9]!], density: 80 });
    const repainted = setDensity(painted, { head, triangles: [scalp[9]!, scalp[12]!], density: 80 });
    const c = densityChanges(head, painted.density, repainted.density);
    expect(Array.from(c.triangles)).toEqual([scalp[12]]);
    expect([Array.from(c.before), Array.from(c.after)]).toEqual([[150], [80]]);
    // Back to the default removes the override: a change from 80 to 150.
    const cleared = setDensity(repainted, { head, triangles: [scalp[5]!], density: 150 });
    expect(Array.from(densityChanges(head, repainted.density, cleared.density).after)).toEqual([150]);
    // A new default changes every triangle that has no override of the same value.
    const newDefault = { default: 80, overrides: repainted.density.overrides };
    const all = densityChanges(head, repainted.density, newDefault);
    expect(all.triangles.length).toBe(scalp.length - 3);
    expect(densityChanges(head, style.density, style.density).triangles.length).toBe(0);
  });
});
