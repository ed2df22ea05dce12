import { beforeAll, describe, expect, it } from 'vitest';
import type { BrushName } from '../../src/editor/EditorState';
import type { ScalpPicker } from '../../src/editor/ScalpPicker';
import type { ScreenSpace } from '../../src/editor/ScreenSpace';
import { groomBrushes, stepOnSurface } from '../../src/editor/tools/groomBrushes';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { emptyStyle, type HairStyle, type Vec3, type Wisp, type WispId } from '../../src/model/HairStyle';
import { keyStrandLength } from '../../src/model/ops/combWisps';
import { fillScalp, mirrorTwin } from '../../src/model/ops';
import { reflectKeyStrand } from '../../src/model/ops/mirrorWisp';
import { drag, line, pointerAt, smoothMediumFromTheLeft, toolHarness, type ToolHarness } from './toolHarness';

/**
 * The groom brushes driven by pointer events in Node, over the smooth
 * medium preset seen from the head's left side (+x), 400 × 400 CSS pixels:
 * each stroke is one undo step, changes the wisps under it the way the
 * brush says, and leaves the rest alone.
 */
let head: HeadMesh;
let picker: ScalpPicker;
let screen: ScreenSpace;
let preset: HairStyle;
beforeAll(() => {
  ({ head, picker, screen, preset } = smoothMediumFromTheLeft());
});

function harness(style: HairStyle = preset): ToolHarness {
  const h = toolHarness(head, picker, screen, style);
  h.c.state.brushRadius = 0.015;
  h.c.state.brushStrength = 0.8;
  return h;
}

/** Over the side of the head, above the ear, from the back toward the face. */
const ACROSS_SIDE = line(230, 150, 170, 150, 12);

function brush(h: ToolHarness, name: Exclude<BrushName, 'density'>) {
  return groomBrushes(h.c)[name];
}

/** Wisps the stroke replaced, as [before, after] pairs. */
function changed(before: HairStyle, after: HairStyle): Array<[Wisp, Wisp]> {
  const was = new Map(before.wisps.map((w) => [w.id, w]));
  return after.wisps.filter((w) => was.get(w.id) !== undefined && was.get(w.id) !== w).map((w) => [was.get(w.id)!, w]);
}

const tip = (w: Wisp): Vec3 => w.keyStrand[w.keyStrand.length - 1]!;

describe('a key-strand brush stroke', () => {
  for (const name of ['comb', 'smooth', 'puff', 'pinch', 'snake-hook', 'grow', 'cut'] as const) {
    it(`${name}: changes some wisps under it, not all, keeps their roots, and is one undo step that Escape takes back`, () => {
      const h = harness();
      expect(drag(brush(h, name), ACROSS_SIDE)).toBe(true);
      const pairs = changed(preset, h.store.current);
      expect(pairs.length).toBeGreaterThan(0);
      expect(pairs.length).toBeLessThan(preset.wisps.length / 3);
      for (const [a, b] of pairs) expect(b.keyStrand[0]).toEqual(a.keyStrand[0]);
      expect(h.c.session.history.snapshot().undo).toHaveLength(1);
      expect(h.interacting).toEqual([true, false]);
      h.c.session.undo();
      expect(h.store.current.wisps).toEqual(preset.wisps);

      const again = harness();
      const tool = brush(again, name);
      tool.down(ACROSS_SIDE[0]!);
      for (const p of ACROSS_SIDE.slice(1)) tool.move(p);
      tool.cancel();
      expect(again.store.current).toBe(preset);
      expect(again.c.session.history.canUndo).toBe(false);
    });
  }

  it('comb: the tips go the way the stroke went (toward the face, +z)', () => {
    const h = harness();
    drag(brush(h, 'comb'), ACROSS_SIDE);
    const pairs = changed(preset, h.store.current);
    const moved = pairs.reduce((sum, [a, b]) => sum + tip(b)[2] - tip(a)[2], 0) / pairs.length;
    expect(moved).toBeGreaterThan(0.005);
  });

  it('grow lengthens, and with Shift held as the stroke starts, shrinks', () => {
    const grown = harness();
    drag(brush(grown, 'grow'), ACROSS_SIDE);
    for (const [a, b] of changed(preset, grown.store.current)) expect(keyStrandLength(b.keyStrand)).toBeGreaterThan(keyStrandLength(a.keyStrand));
    const shrunk = harness();
    drag(brush(shrunk, 'grow'), line(230, 150, 170, 150, 12, { shift: true }));
    const pairs = changed(preset, shrunk.store.current);
    expect(pairs.length).toBeGreaterThan(0);
    for (const [a, b] of pairs) expect(keyStrandLength(b.keyStrand)).toBeLessThan(keyStrandLength(a.keyStrand));
  });

  it('cut shortens every strand it crosses', () => {
    const h = harness();
    // Across the hair hanging below the ear.
    drag(brush(h, 'cut'), line(240, 250, 160, 250, 16));
    const pairs = changed(preset, h.store.current);
    expect(pairs.length).toBeGreaterThan(0);
    for (const [a, b] of pairs) expect(keyStrandLength(b.keyStrand)).toBeLessThan(keyStrandLength(a.keyStrand) - 0.005);
  });

  it('a pen pressing lightly moves hair less than one pressing hard', () => {
    const travel = (pressure: number): number => {
      const h = harness();
      drag(brush(h, 'snake-hook'), line(230, 250, 170, 250, 12, { pressure }));
      return changed(preset, h.store.current).reduce((sum, [a, b]) => sum + Math.hypot(tip(b)[0] - tip(a)[0], tip(b)[1] - tip(a)[1], tip(b)[2] - tip(a)[2]), 0);
    };
    const light = travel(0.2);
    const hard = travel(1);
    expect(hard).toBeGreaterThan(0);
    expect(light).toBeLessThan(hard * 0.6);
  });

  it('in symmetry mode the stroke runs mirrored too: on a symmetric style the twins of what it changed become their reflections', () => {
    const h = harness();
    h.c.state.symmetry = true;
    drag(brush(h, 'puff'), ACROSS_SIDE);
    const doc = h.store.current;
    const pairs = changed(preset, doc);
    expect(pairs.length).toBeGreaterThan(1);
    const left = pairs.filter(([, b]) => b.keyStrand[0]![0] > 0.01);
    expect(left.length).toBeGreaterThan(0);
    for (const [, b] of left) {
      const twin = doc.wisps.find((w) => w.id === mirrorTwin(doc, head, b.id))!;
      const reflected = reflectKeyStrand(b.keyStrand);
      twin.keyStrand.forEach((p, i) => p.forEach((v, k) => expect(Math.abs(v - reflected[i]![k]!)).toBeLessThan(2e-5)));
    }
  });

  it('in symmetry mode each side keeps its own shape: a right side cut shorter stays shorter as Grow lengthens both', () => {
    const lengths = (doc: HairStyle) => new Map(doc.wisps.map((w) => [w.id, keyStrandLength(w.keyStrand)]));
    // The right side (x < 0) at 70 % of its length, its shape kept (scaled about the root), as a cut there leaves it.
    const scaled = (w: Wisp): Wisp => {
      const r = w.keyStrand[0]!;
      return { ...w, keyStrand: w.keyStrand.map((p) => [r[0] + (p[0] - r[0]) * 0.7, r[1] + (p[1] - r[1]) * 0.7, r[2] + (p[2] - r[2]) * 0.7] as Vec3) };
    };
    const shortened: HairStyle = { ...preset, wisps: preset.wisps.map((w) => (w.keyStrand[0]![0] < -0.01 ? scaled(w) : w)) };
    const h = harness(shortened);
    h.c.state.symmetry = true;
    const before = lengths(shortened);
    drag(brush(h, 'grow'), ACROSS_SIDE);
    const doc = h.store.current;
    const after = lengths(doc);
    const grew = (id: WispId) => after.get(id)! > before.get(id)! * 1.001;
    // Right wisps that grew with their twins under the stroke on the left.
    const pairs = doc.wisps.filter((w) => w.keyStrand[0]![0] < -0.01 && grew(w.id) && grew(mirrorTwin(doc, head, w.id)!));
    expect(pairs.length, 'the mirrored stroke grows the right side too').toBeGreaterThan(0);
    for (const w of pairs) {
      // Each grew from its own length: the right stays well short of its twin (copying the left's result made them equal).
      expect(after.get(w.id)! / after.get(mirrorTwin(doc, head, w.id)!)!).toBeLessThan(0.8);
    }
  });
});

describe('brushes that add, delete and select wisps', () => {
  it('add: a stroke over bald scalp grows wisps there in one undo step', () => {
    const h = harness(emptyStyle(head, 'bald'));
    expect(drag(brush(h, 'add'), ACROSS_SIDE)).toBe(true);
    const made = h.store.current.wisps;
    expect(made.length).toBeGreaterThan(0);
    // On the left side of the head, where the stroke went.
    for (const w of made) expect(w.keyStrand[0]![0]).toBeGreaterThan(0);
    expect(h.c.session.history.snapshot().undo).toHaveLength(1);
  });

  it('delete on the scalp: the hair growing under the ring goes, about the ring\'s width along the stroke, however large the wisps', () => {
    // Fill's 4 cm² wisps are far larger than the 8 mm ring: deleting them whole would bare many times the stroke.
    const filled = fillScalp(emptyStyle(head, 'filled'), { head, triangles: Array.from(head.scalpTriangles), wispArea: 4 });
    const h = harness(filled);
    h.c.state.brushRadius = 0.008;
    const stroke = line(230, 150, 190, 150, 8);
    drag(brush(h, 'erase'), stroke);
    expect(h.c.session.history.snapshot().undo).toHaveLength(1);
    const owned = (style: HairStyle) => new Set(style.wisps.flatMap((w) => w.triangles));
    const before = owned(filled);
    const after = owned(h.store.current);
    const freed = [...before].filter((t) => !after.has(t));
    expect(freed.length).toBeGreaterThan(10);
    // The ring looks down the line of sight: every freed triangle lies within its radius of a dab's sight line, across it.
    const sights = stroke.map((p) => screen.ray(p.x, p.y));
    const c = head.topology.centroids;
    for (const t of freed) {
      const d = Math.min(
        ...sights.map(({ origin: o, direction: a }) => {
          const v = [c[t * 3]! - o.x, c[t * 3 + 1]! - o.y, c[t * 3 + 2]! - o.z];
          const along = v[0]! * a.x + v[1]! * a.y + v[2]! * a.z;
          return Math.sqrt(Math.max(0, v[0]! ** 2 + v[1]! ** 2 + v[2]! ** 2 - along * along));
        }),
      );
      expect(d, `triangle ${t} freed ${(d * 1000).toFixed(1)} mm from the stroke`).toBeLessThan(0.008);
    }
    // Every wisp kept the triangles the ring did not reach.
    for (const w of h.store.current.wisps) expect(w.triangles.length).toBeGreaterThan(0);
    expect(h.store.current.wisps.length).toBeGreaterThan(filled.wisps.length - 4);
  });

  it('delete on hair off the skin: the wisps whose hair is there go', () => {
    const h = harness();
    // Beyond the back of the head's outline, where long hair hangs with no skin behind it.
    const outside = line(330, 260, 330, 300, 4);
    const ray = screen.ray(outside[0]!.x, outside[0]!.y);
    expect(picker.pick(ray.origin, ray.direction), 'no skin under the start of the stroke').toBeNull();
    if (drag(brush(h, 'erase'), outside)) expect(h.store.current.wisps.length).toBeLessThan(preset.wisps.length);
  });

  it('select: paints wisps into the selection with no undo step; Alt takes them out', () => {
    const h = harness();
    drag(brush(h, 'select'), ACROSS_SIDE);
    const selected = h.c.state.wisps.length;
    expect(selected).toBeGreaterThan(0);
    expect(h.c.session.history.canUndo).toBe(false);
    drag(brush(h, 'select'), line(230, 150, 200, 150, 6, { alt: true }));
    expect(h.c.state.wisps.length).toBeLessThan(selected);
  });

  it('slide: a stroke over the scalp moves the roots under it along the stroke', () => {
    const h = toolHarness(head, picker, screen, preset, []);
    h.c.state.brushRadius = 0.015;
    h.c.state.brushStrength = 0.8;
    drag(brush(h, 'slide'), ACROSS_SIDE);
    const pairs = changed(preset, h.store.current);
    expect(pairs.length).toBeGreaterThan(0);
    const moved = pairs.reduce((sum, [a, b]) => sum + b.keyStrand[0]![2] - a.keyStrand[0]![2], 0) / pairs.length;
    expect(moved).toBeGreaterThan(0.001);
  });

  it('slide: a stroke that leaves scalp bare says how many triangles, and how to cover them', () => {
    const reports: string[] = [];
    const h = toolHarness(head, picker, screen, preset, reports);
    h.c.state.brushRadius = 0.015;
    h.c.state.brushStrength = 1;
    const covered = (style: HairStyle): number => new Set(style.wisps.flatMap((w) => w.triangles)).size;
    drag(brush(h, 'slide'), line(260, 150, 140, 150, 24));
    const bared = covered(preset) - covered(h.store.current);
    expect(bared).toBeGreaterThan(0);
    expect(reports).toEqual([`Slide left ${bared} scalp triangles bare behind the wisps it moved: the Add brush (A) or Fill (F) covers them.`]);
    // A press on the hair with no slide to speak of moves nothing, and says why.
    reports.length = 0;
    const still = toolHarness(head, picker, screen, preset, reports);
    drag(brush(still, 'slide'), line(230, 150, 230, 150.5, 2));
    expect(still.store.current).toBe(preset);
    expect(reports).toEqual(['Slide moved no roots: a wisp slides only over the scalp, onto scalp no other wisp holds. Drag along the scalp, toward bare scalp or with the wisps ahead under the ring too.']);
    // Escape takes the stroke back, and says nothing.
    reports.length = 0;
    const again = toolHarness(head, picker, screen, preset, reports);
    const tool = brush(again, 'slide');
    tool.down(pointerAt(260, 150));
    for (const p of line(260, 150, 140, 150, 24).slice(1)) tool.move(p);
    tool.cancel();
    expect(reports).toEqual([]);
  });
});

describe('where a hair brush lands', () => {
  it('on hair hanging off the outline of the head, where no skin is under the pointer', () => {
    const h = harness();
    // Behind the nape, hair hangs with nothing behind it.
    const off = [pointerAt(300, 300), pointerAt(310, 280), pointerAt(290, 320), pointerAt(320, 260)].find((p) => {
      const ray = screen.ray(p.x, p.y);
      return picker.pick(ray.origin, ray.direction) === null;
    });
    expect(off).toBeDefined();
    expect(brush(h, 'cut').down(off!)).toBe(true);
  });
});

describe("the comb's step", () => {
  const dab = (previous: Vec3, center: Vec3, axis: Vec3) => ({ head, center, previous, axis, radius: 0.02, strength: 1, falloff: 'none' as const, depth: 0.03 });
  it('is the pointer move across the view, not the hop from hair in front to the skin behind it', () => {
    // Seen from +x: the previous dab landed on hair 1.5 cm in front of the skin, this one on the skin 1 cm lower.
    const step = stepOnSurface(dab([0.095, 0.05, 0], [0.08, 0.04, 0], [-1, 0, 0]), [1, 0, 0]);
    const d = [step.center[0] - step.previous[0], step.center[1] - step.previous[1], step.center[2] - step.previous[2]];
    expect(d[0]).toBeCloseTo(0, 9);
    expect(d[1]).toBeCloseTo(-0.01, 9);
    expect(d[2]).toBeCloseTo(0, 9);
  });
  it('on a slope keeps the slope: the move across the view lies in the plane of the skin', () => {
    const n: Vec3 = [Math.SQRT1_2, Math.SQRT1_2, 0];
    const step = stepOnSurface(dab([0.05, 0.1, 0], [0.05, 0.09, 0], [-1, 0, 0]), n);
    const d = [step.center[0] - step.previous[0], step.center[1] - step.previous[1], step.center[2] - step.previous[2]];
    expect(d[0] * n[0] + d[1] * n[1] + d[2] * n[2]).toBeCloseTo(0, 9);
    expect(d[1]).toBeCloseTo(-0.01, 9);
  });
});
