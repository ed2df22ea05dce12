import { Random } from '../../../src/geometry/random';
import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../../src/geometry/head/mannequin';
import { emptyStyle, type HairStyle, type Vec3 } from '../../../src/model/HairStyle';
import {
  copyKeyStrand,
  createWisp,
  deleteWisp,
  duplicateWisp,
  insertControlPoint,
  mirrorWisp,
  moveControlPoint,
  OpError,
  pasteKeyStrand,
  reflectOntoTwin,
  removeControlPoint,
  setDensity,
  setHairParams,
  setWispParams,
  setWispTriangles,
} from '../../../src/model/ops';
import { validateStyle } from '../../../src/model/validateStyle';
import { scalpRun } from '../styleFixtures';

let head: HeadMesh;
beforeAll(() => {
  head = buildMannequinHead();
});

/** The model's own seeded generator as a function, so a failure replays exactly. */
function random(seed: number): () => number {
  const generator = new Random(seed);
  return () => generator.next();
}

describe('ops', () => {
  it('only ever make styles the validator accepts, or throw OpError (400 random edits)', () => {
    const rand = random(20070101);
    const pick = <T>(xs: readonly T[]): T => xs[Math.floor(rand() * xs.length)]!;
    const scalp = head.scalpTriangles.length;
    const nudge = (p: Vec3, size: number): Vec3 => [p[0] + (rand() - 0.5) * size, p[1] + (rand() - 0.5) * size, p[2] + (rand() - 0.5) * size];
    let style: HairStyle = emptyStyle(head, 'Random');
    let refused = 0;
    const grow = (s: HairStyle): HairStyle => createWisp(s, { head, triangles: scalpRun(head, Math.floor(rand() * scalp), 1 + Math.floor(rand() * 6)) });
    // Growing is listed three times so the style fills up while the other edits work on it.
    const edits: Array<(s: HairStyle) => HairStyle> = [
      grow,
      grow,
      grow,
      (s) => deleteWisp(s, { wispId: pick(s.wisps).id }),
      (s) => setWispTriangles(s, { head, wispId: pick(s.wisps).id, triangles: scalpRun(head, Math.floor(rand() * scalp), 1 + Math.floor(rand() * 6)) }),
      (s) => {
        const w = pick(s.wisps);
        const index = Math.floor(rand() * w.keyStrand.length);
        return moveControlPoint(s, { wispId: w.id, index, position: nudge(w.keyStrand[index]!, 0.02) });
      },
      (s) => {
        const w = pick(s.wisps);
        const index = 1 + Math.floor(rand() * w.keyStrand.length);
        return insertControlPoint(s, { wispId: w.id, index, position: nudge(w.keyStrand[index - 1]!, 0.01) });
      },
      (s) => {
        const w = pick(s.wisps);
        return removeControlPoint(s, { wispId: w.id, index: Math.floor(rand() * w.keyStrand.length) });
      },
      (s) => setWispParams(s, { wispId: pick(s.wisps).id, params: { maxOffset: rand() * 0.06, lengthVariation: rand() } }),
      (s) => setHairParams(s, { params: { densityScale: rand() * 4.5, seed: Math.floor(rand() * 2 ** 32) } }),
      (s) => setDensity(s, { head, triangles: scalpRun(head, Math.floor(rand() * scalp), 20), density: pick([0, 150, 400, 1200]) }),
      // One target, so at most one wisp changes per edit (checked below).
      (s) => pasteKeyStrand(s, { head, shape: copyKeyStrand(s, head, pick(s.wisps).id), targets: [pick(s.wisps).id] }),
      (s) => duplicateWisp(s, { head, wispId: pick(s.wisps).id, triangles: scalpRun(head, Math.floor(rand() * scalp), 1 + Math.floor(rand() * 6)) }),
      (s) => mirrorWisp(s, { head, wispId: pick(s.wisps).id }),
      (s) => reflectOntoTwin(s, { head, wispId: pick(s.wisps).id }),
      // Shaped like its neighbours, however the walk has bent them.
      (s) => createWisp(s, { head, triangles: scalpRun(head, Math.floor(rand() * scalp), 1 + Math.floor(rand() * 6)), shape: 'neighbours' }),
    ];
    for (let step = 0; step < 400; step++) {
      const before = style;
      const edit = style.wisps.length === 0 ? grow : pick(edits);
      // Anything but an OpError (a TypeError from a wrong index, say) is a bug and fails the test.
      try {
        style = edit(style);
      } catch (error) {
        if (!(error instanceof OpError)) throw error;
        refused++;
        continue;
      }
      const result = validateStyle(JSON.parse(JSON.stringify(style)), head);
      if (!result.ok) throw new Error(`step ${step}: ${result.error.message}`);
      expect(result.style).toEqual(style);
      // Wisps the edit did not touch are the same objects.
      const kept = new Set(before.wisps);
      const changed = style.wisps.filter((w) => !kept.has(w)).length;
      expect(changed).toBeLessThanOrEqual(1);
    }
    // The walk exercised both outcomes.
    expect(refused).toBeGreaterThan(20);
    expect(refused).toBeLessThan(200);
    expect(style.wisps.length).toBeGreaterThan(10);
  });
});
