import fc from 'fast-check';
import { PerspectiveCamera, Vector3 } from 'three';
import { beforeAll, beforeEach, describe, expect, it } from 'vitest';
import { focalPixels } from '../../src/editor/brushRadius';
import { ScalpMask } from '../../src/editor/ScalpMask';
import { ScalpPicker } from '../../src/editor/ScalpPicker';
import { ScreenSpace } from '../../src/editor/ScreenSpace';
import { groomBrushes } from '../../src/editor/tools/groomBrushes';
import { densityTool } from '../../src/editor/tools/DensityTool';
import { scalpPaintTool } from '../../src/editor/tools/ScalpPaintTool';
import { scalpTool } from '../../src/editor/tools/ScalpTool';
import type { ToolContext } from '../../src/editor/tools/Tool';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import { densityAt } from '../../src/model/density';
import { emptyStyle, type HairStyle } from '../../src/model/HairStyle';
import { createWisp } from '../../src/model/ops';
import { keyStrandLength } from '../../src/model/ops/combWisps';
import { runs, scaledTimeout } from '../fuzzSettings';
import { drag, pointerAt, toolHarness, type ToolHarness } from './toolHarness';

/**
 * The brushes (Comb, Scalp selection, Density, scalp paint) share one life
 * cycle: driven here through their pointer events in Node, with a camera
 * above the head looking down on the crown, 400 × 400 CSS pixels.
 */
let head: HeadMesh;
let picker: ScalpPicker;
let screen: ScreenSpace;
beforeAll(() => {
  head = buildMannequinHead();
  picker = new ScalpPicker(head);
  const camera = new PerspectiveCamera(30, 1, 0.01, 10);
  camera.position.set(0, 0.62, 0.06);
  camera.lookAt(0, 0, 0);
  camera.updateMatrixWorld();
  screen = new ScreenSpace(camera, { clientWidth: 400, clientHeight: 400 } as HTMLElement);
});

type Harness = ToolHarness;

const harness = (style: HairStyle = emptyStyle(head, 'brush')): Harness => toolHarness(head, picker, screen, style);
const at = pointerAt;
const combTool = (c: ToolContext) => {
  // The comb at full strength on the whole strand: each dab lays the wisps fully, as the tests below expect.
  c.state.brushStrength = 1;
  c.state.brushFalloff = 'none';
  return groomBrushes(c).comb;
};

/** A stroke from the middle of the view (the crown) 60 px toward the forehead, in steps of 6 px. */
const STROKE = Array.from({ length: 11 }, (_, i) => at(200, 200 + 6 * i));

/** Triangles whose density differs from the map's default. */
function painted(style: HairStyle): number[] {
  return Array.from(head.scalpTriangles).filter((t) => densityAt(style.density, t) !== style.density.default);
}

describe('a density stroke', () => {
  let h: Harness;
  beforeEach(() => {
    h = harness();
    h.c.state.brushDensity = 60;
  });

  it('paints the brush density under the whole stroke as one undo step, the ring following the pointer', () => {
    expect(drag(densityTool(h.c), STROKE)).toBe(true);
    const brushed = painted(h.store.current);
    expect(brushed.length).toBeGreaterThan(30);
    for (const t of brushed) expect(densityAt(h.store.current.density, t)).toBe(60);
    expect(h.c.session.history.snapshot().undo).toHaveLength(1);
    expect(h.rings.filter((r) => r.at !== null).length).toBeGreaterThanOrEqual(STROKE.length);
    expect(h.rings.every((r) => r.radius === h.c.state.brushRadius)).toBe(true);
    expect(h.interacting).toEqual([true, false]);
    h.c.session.undo();
    expect(painted(h.store.current)).toEqual([]);
  });

  it('paints the mirror images too in symmetry mode', () => {
    h.c.state.symmetry = true;
    drag(densityTool(h.c), STROKE.map((p) => at(p.x + 40, p.y)));
    const brushed = new Set(painted(h.store.current));
    const right = [...brushed].filter((t) => head.topology.centroids[t * 3]! > 0.005);
    expect(right.length).toBeGreaterThan(10);
    for (const t of right) expect(brushed.has(head.mirror[t]!)).toBe(true);
  });

  it('is undone whole by Escape, leaving no step', () => {
    const tool = densityTool(h.c);
    tool.down(STROKE[0]!);
    for (const p of STROKE.slice(1)) tool.move(p);
    tool.cancel();
    expect(painted(h.store.current)).toEqual([]);
    expect(h.c.session.history.canUndo).toBe(false);
  });

  it('leaves a press off the head to the camera', () => {
    expect(densityTool(h.c).down(at(5, 5))).toBe(false);
    expect(h.c.session.history.canUndo).toBe(false);
    expect(h.interacting).toEqual([]);
  });
});

describe('a selection stroke', () => {
  it('selects the scalp under it, the clicked triangle first, with no undo step; Alt takes away', () => {
    const h = harness();
    const tool = scalpTool(h.c);
    drag(tool, STROKE);
    const selected = [...h.c.state.triangles];
    expect(selected.length).toBeGreaterThan(30);
    const first = picker.pickScalp(screen.camera, 0, 0, { width: 400, height: 400 })!.triangle;
    expect(selected[0]).toBe(first);
    expect(h.c.session.history.canUndo).toBe(false);
    drag(tool, [at(200, 230, { alt: true })]);
    expect(h.c.state.triangles.size).toBeLessThan(selected.length);
    expect(h.c.state.triangles.has(first)).toBe(true);
  });
});

describe('a brush sized in screen pixels (the default)', () => {
  /** The view from `distance` of the default camera's, along the same line of sight. */
  const closer = (share: number): ScreenSpace => {
    const camera = screen.camera.clone();
    camera.position.multiplyScalar(share);
    camera.updateMatrixWorld();
    return new ScreenSpace(camera, { clientWidth: 400, clientHeight: 400 } as HTMLElement);
  };
  const click = (view: ScreenSpace) => {
    const h = toolHarness(head, picker, view, emptyStyle(head, 'brush'));
    h.c.state.brushRadiusUnit = 'view';
    h.c.state.brushPixels = 24;
    drag(scalpTool(h.c), [at(200, 200)]);
    const ring = h.rings.find((r) => r.at !== null)!;
    const distance = view.camera.position.distanceTo(new Vector3(...ring.at!));
    return { ring, distance, triangles: h.c.state.triangles.size, h };
  };

  it('spans its pixels on screen wherever the camera is: zoomed in, it covers less of the head', () => {
    const far = click(screen);
    const near = click(closer(0.75));
    for (const { ring, distance } of [far, near]) {
      // The ring's radius on the head, seen from where it is, is the brush's 24 px.
      expect((ring.radius * focalPixels(screen)) / distance).toBeCloseTo(24, 6);
    }
    expect(near.ring.radius).toBeLessThan(far.ring.radius * 0.8);
    expect(near.triangles).toBeLessThan(far.triangles);
    expect(near.triangles).toBeGreaterThan(0);
  });

  it('is drawn as a circle on the screen, facing the camera, so it is as wide as it says on a slope', () => {
    const { ring, h } = click(screen);
    const toCamera = new Vector3().subVectors(screen.camera.position, new Vector3(...ring.at!)).normalize();
    expect(new Vector3(...ring.normal!).dot(toCamera)).toBeCloseTo(1, 6);
    // Its edge, a radius out across the view, lies 24 px from its centre on screen.
    const across = new Vector3(...ring.normal!).cross(new Vector3(0, 0, 1)).normalize().multiplyScalar(ring.radius);
    const centre = screen.project(ring.at!);
    const edge = screen.project([ring.at![0] + across.x, ring.at![1] + across.y, ring.at![2] + across.z]);
    expect(Math.hypot(edge.x - centre.x, edge.y - centre.y)).toBeGreaterThan(23.5);
    expect(Math.hypot(edge.x - centre.x, edge.y - centre.y)).toBeLessThan(25);
    // In millimetres on the head it lies on the skin instead.
    h.c.state.brushRadiusUnit = 'scene';
    drag(scalpTool(h.c), [at(200, 200)]);
    const onSkin = h.rings.filter((r) => r.at !== null).at(-1)!;
    expect(new Vector3(...onSkin.normal!).dot(toCamera)).toBeLessThan(0.999);
  });

  it('keeps its size on the head in millimetres when set so, at any zoom', () => {
    const sized = (view: ScreenSpace) => {
      const h = toolHarness(head, picker, view, emptyStyle(head, 'brush'));
      h.c.state.brushRadiusUnit = 'scene';
      h.c.state.brushRadius = 0.01;
      drag(scalpTool(h.c), [at(200, 200)]);
      return h.rings.find((r) => r.at !== null)!.radius;
    };
    expect(sized(screen)).toBe(0.01);
    expect(sized(closer(0.75))).toBe(0.01);
  });
});

describe('a comb stroke', () => {
  it('lays the wisps under it the way it goes, as one undo step; Escape puts them back', () => {
    const crown = picker.brush(picker.pickScalp(screen.camera, 0, 0, { width: 400, height: 400 })!.triangle, picker.closestScalpPoint(screen.ray(200, 200).origin).point, 0.02);
    const style = createWisp(emptyStyle(head, 'comb'), { head, triangles: crown });
    const h = harness(style);
    const before = h.store.current.wisps[0]!.keyStrand;
    drag(combTool(h.c), STROKE);
    const after = h.store.current.wisps[0]!.keyStrand;
    expect(after).not.toEqual(before);
    // Toward the forehead (+z), the way the stroke went down the screen.
    expect(after[after.length - 1]![2]).toBeGreaterThan(before[before.length - 1]![2] + 0.01);
    expect(h.c.session.history.snapshot().undo).toHaveLength(1);
    const tool = combTool(h.c);
    tool.down(STROKE[0]!);
    for (const p of STROKE.slice(1)) tool.move(p);
    tool.cancel();
    expect(h.store.current.wisps[0]!.keyStrand).toEqual(after);
  });

  it('keeps every key strand\'s length over a hundred random strokes, each combing on every pointer move', () => {
    // Four wisps around the crown, a 3 cm brush: most strokes touch several of them.
    let style = emptyStyle(head, 'comb');
    for (const [x, y] of [[170, 170], [230, 170], [170, 230], [230, 230]] as const) {
      const hit = picker.pickScalp(screen.camera, (x - 200) / 200, (200 - y) / 200, { width: 400, height: 400 })!;
      const taken = new Set(style.wisps.flatMap((w) => w.triangles));
      const triangles = picker.brush(hit.triangle, hit.point, 0.012).filter((t) => !taken.has(t));
      style = createWisp(style, { head, triangles });
    }
    const h = harness(style);
    h.c.state.brushRadius = 0.03;
    const lengths = () => h.store.current.wisps.map((w) => keyStrandLength(w.keyStrand));
    const before = lengths();
    const point = fc.tuple(fc.integer({ min: 120, max: 280 }), fc.integer({ min: 120, max: 280 }));
    fc.assert(
      fc.property(fc.array(fc.tuple(point, point), { minLength: 100, maxLength: 100 }), (strokes) => {
        for (const [[x0, y0], [x1, y1]] of strokes) {
          drag(combTool(h.c), Array.from({ length: 9 }, (_, i) => at(x0 + ((x1 - x0) * i) / 8, y0 + ((y1 - y0) * i) / 8)));
        }
        lengths().forEach((l, i) => expect(Math.abs(l / before[i]! - 1)).toBeLessThan(0.01));
      }),
      { numRuns: runs(1) },
    );
    expect(h.c.session.history.snapshot().undo.length).toBeGreaterThan(50);
  }, scaledTimeout(120_000));
});

describe('a scalp paint stroke', () => {
  it('paints the mask anywhere on the head, erases with Erase, and makes no undo step', () => {
    const h = harness();
    const mask = new ScalpMask(head);
    const told: number[] = [];
    mask.subscribe(() => told.push(mask.scalpTriangles()));
    mask.erase = true;
    drag(scalpPaintTool(h.c, mask), STROKE);
    expect(mask.changed).toBe(true);
    expect(mask.scalpTriangles()).toBeLessThan(head.scalpTriangles.length);
    expect(told.length).toBe(STROKE.length);
    expect(h.rings.some((r) => r.radius === mask.radius)).toBe(true);
    expect(h.c.session.history.canUndo).toBe(false);
    mask.discard();
    expect(mask.changed).toBe(false);
  });
});
