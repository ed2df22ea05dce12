import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import { mannequinSdf } from '../../src/geometry/head/mannequinSdf';
import { expectedStrandCount } from '../../src/model/density';
import { HairGenerator } from '../../src/model/HairGenerator';
import type { HairStyle } from '../../src/model/HairStyle';
import { createWisp, moveControlPoint, setWispParams } from '../../src/model/ops';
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
});
