import { PerspectiveCamera } from 'three';
import { beforeAll, describe, expect, it } from 'vitest';
import { StyleStore } from '../../src/app/StyleStore';
import { cutPlaneGizmo } from '../../src/editor/cutPlaneGizmo';
import { EditorState } from '../../src/editor/EditorState';
import { EditSession } from '../../src/editor/EditSession';
import { ScalpPicker } from '../../src/editor/ScalpPicker';
import { ScreenSpace, type PointerInfo } from '../../src/editor/ScreenSpace';
import { CutPlaneTool, edgeOf } from '../../src/editor/tools/CutPlaneTool';
import { StyleTool } from '../../src/editor/tools/StyleTool';
import type { CutPlaneGizmo, Tool, ToolContext } from '../../src/editor/tools/Tool';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import { defaultCutPlane } from '../../src/model/cutPlane';
import { HairGenerator } from '../../src/model/HairGenerator';
import { emptyStyle, type HairStyle, type Vec3, type WispId } from '../../src/model/HairStyle';
import { defaultModifier, type CutModifier } from '../../src/model/modifiers';
import { addModifier, createWisp } from '../../src/model/ops';

/**
 * The cut-plane gizmo's drags, through their pointer events in Node: two
 * wisps on the right side of the head, each cut by the default plane, seen
 * from the right (+x) at 400 × 400 CSS pixels, so screen up is head +y.
 */
let head: HeadMesh;
let picker: ScalpPicker;
let screen: ScreenSpace;
let style: HairStyle;
let ids: WispId[];
/** m: the arrow's screen length, as the overlay would draw it (70 px here). */
let arrowLength: (at: Vec3) => number;

beforeAll(() => {
  head = buildMannequinHead();
  picker = new ScalpPicker(head);
  const camera = new PerspectiveCamera(30, 1, 0.01, 10);
  camera.position.set(0.6, 0, -0.02);
  camera.lookAt(0, 0, -0.02);
  camera.updateMatrixWorld();
  screen = new ScreenSpace(camera, { clientWidth: 400, clientHeight: 400 } as HTMLElement);
  arrowLength = (at) => ((2 * Math.hypot(at[0] - 0.6, at[1], at[2] + 0.02) * Math.tan(Math.PI / 12)) / 400) * 70;
  // Two neighbouring triangles on the right side of the head, at ear height.
  const c = head.topology.centroids;
  const side = Array.from(head.scalpTriangles)
    .filter((t) => Math.abs(c[t * 3 + 2]! + 0.01) < 0.012 && c[t * 3 + 1]! > 0.03 && c[t * 3 + 1]! < 0.05)
    .sort((a, b) => c[b * 3]! - c[a * 3]!);
  let s = createWisp(emptyStyle(head, 'cut'), { head, triangles: [side[0]!] });
  s = createWisp(s, { head, triangles: [side[6]!] });
  ids = s.wisps.map((w) => w.id);
  const modifier: CutModifier = { ...(defaultModifier('cut') as CutModifier), mode: 'plane', plane: defaultCutPlane([s.wisps[0]!]) };
  style = addModifier(s, { wispIds: ids, modifier });
});

interface Harness {
  readonly c: ToolContext;
  readonly store: StyleStore;
  readonly interacting: boolean[];
  readonly documents: HairStyle[];
}

function harness(): Harness {
  const store = new StyleStore(style);
  const state = new EditorState();
  state.selectWisps(ids);
  const documents: HairStyle[] = [];
  store.subscribe((doc) => documents.push(doc));
  const session = new EditSession(store, head, state, (m) => {
    throw new Error(m);
  });
  const interacting: boolean[] = [];
  const c: ToolContext = {
    head,
    state,
    session,
    picker,
    screen,
    rotating: () => false,
    gizmo: () => null,
    cutPlane: () => cutPlaneGizmo(session.current, state, undefined, arrowLength),
    setInteracting: (on) => interacting.push(on),
    showBrush: () => {},
    report: (m) => {
      throw new Error(m);
    },
  };
  return { c, store, interacting, documents };
}

const at = (x: number, y: number): PointerInfo => ({ x, y, shift: false, alt: false, mod: false });
const onScreen = (p: Vec3): PointerInfo => {
  const s = screen.project(p);
  return at(s.x, s.y);
};
const planeOf = (doc: HairStyle, w = 0): CutModifier['plane'] => (doc.wisps[w]!.modifiers[0] as CutModifier).plane;
/** m per CSS pixel at a point (the camera's vertical field of view is 30°). */
const metresPerPixel = (p: Vec3): number => (2 * Math.hypot(p[0] - 0.6, p[1], p[2] + 0.02) * Math.tan(Math.PI / 12)) / 400;

function drag(tool: Tool, from: PointerInfo, dx: number, dy: number, steps = 5): boolean {
  const taken = tool.down(from);
  for (let i = 1; i <= steps; i++) tool.move(at(from.x + (dx * i) / steps, from.y + (dy * i) / steps));
  if (taken) tool.up(at(from.x + dx, from.y + dy));
  return taken;
}

function gizmo(h: Harness): CutPlaneGizmo {
  const g = h.c.cutPlane();
  expect(g).not.toBeNull();
  return g!;
}

describe('the default cut plane', () => {
  it('is level, cutting away what lies below 2/3 of the way from the root down to the key strand’s lowest point', () => {
    const wisp = style.wisps[0]!;
    const plane = planeOf(style);
    expect(plane.normal).toEqual([0, -1, 0]);
    const rootY = wisp.keyStrand[0]![1];
    const lowest = Math.min(...wisp.keyStrand.map((p) => p[1]));
    // The spline dips a little below its lowest control point at most.
    expect(plane.origin[1]).toBeLessThan(rootY - 0.6 * (rootY - lowest));
    expect(plane.origin[1]).toBeGreaterThan(rootY - 0.72 * (rootY - lowest));
  });

  it('shows over the selected wisp, only in the Style tool and only for a cut in plane mode', () => {
    const h = harness();
    const g = gizmo(h);
    expect(g.index).toBe(0);
    expect(g.patch.normal).toEqual([0, -1, 0]);
    // The patch lies in the plane and spans the wisp.
    expect(g.patch.centre[1]).toBeCloseTo(planeOf(style).origin[1], 9);
    expect(g.patch.halfU).toBeGreaterThanOrEqual(0.01);
    h.c.state.tool = 'comb';
    expect(h.c.cutPlane()).toBeNull();
    h.c.state.tool = 'style';
    h.c.state.selectWisps([]);
    expect(h.c.cutPlane()).toBeNull();
  });
});

describe('dragging the cut plane', () => {
  it('moves it along its normal with the pointer, live, as one undo step over every selected wisp', () => {
    const h = harness();
    const g = gizmo(h);
    const before = planeOf(style);
    // 40 px up the screen: 40 px worth of metres up the head, the normal kept.
    expect(drag(new CutPlaneTool(h.c), onScreen(g.patch.centre), 0, -40)).toBe(true);
    const after = planeOf(h.store.current);
    expect(after.normal).toEqual(before.normal);
    expect(after.origin[1] - before.origin[1]).toBeCloseTo(40 * metresPerPixel(g.patch.centre), 4);
    expect(after.origin[0]).toBeCloseTo(before.origin[0], 5);
    // The other selected wisp's cut follows; each move regrew the wisps (a document per move).
    expect(planeOf(h.store.current, 1)).toEqual(after);
    expect(h.documents.length).toBeGreaterThanOrEqual(5);
    expect(h.c.session.history.snapshot().undo).toHaveLength(1);
    expect(h.interacting).toEqual([true, false]);
    h.c.session.undo();
    expect(planeOf(h.store.current)).toEqual(before);
  });

  it('works from the plane at pointer-down: the same drag in more steps lands in the same place', () => {
    const a = harness();
    const b = harness();
    drag(new CutPlaneTool(a.c), onScreen(gizmo(a).patch.centre), 3, 30, 2);
    drag(new CutPlaneTool(b.c), onScreen(gizmo(b).patch.centre), 3, 30, 15);
    expect(planeOf(b.store.current)).toEqual(planeOf(a.store.current));
    expect(planeOf(a.store.current).origin[1]).toBeLessThan(planeOf(style).origin[1]);
  });

  it('also takes the drag on its arrow, away from the centre', () => {
    const h = harness();
    const g = gizmo(h);
    const halfway: Vec3 = [g.patch.centre[0], g.patch.centre[1] - g.length * 0.6, g.patch.centre[2]];
    expect(drag(new CutPlaneTool(h.c), onScreen(halfway), 0, 20)).toBe(true);
    expect(planeOf(h.store.current).origin[1]).toBeLessThan(planeOf(style).origin[1]);
  });

  it('tilts about its centre by an edge handle, the normal kept a unit vector', () => {
    const h = harness();
    const g = gizmo(h);
    // Seen from the side, the edge along u (head x) points at the viewer, onto the centre: the centre is meant there.
    expect(new CutPlaneTool(h.c).gripAt(onScreen(edgeOf(g, 'tilt-u')), g)).toBe('move');
    const edge = edgeOf(g, 'tilt-v');
    expect(new CutPlaneTool(h.c).gripAt(onScreen(edge), g)).toBe('tilt-v');
    expect(drag(new CutPlaneTool(h.c), onScreen(edge), 0, -25)).toBe(true);
    const { origin, normal } = planeOf(h.store.current);
    expect(Math.hypot(...normal)).toBeCloseTo(1, 5);
    expect(normal[1]).toBeLessThan(-0.5);
    expect(Math.abs(normal[2])).toBeGreaterThan(0.1);
    // The centre stays on the plane; the dragged edge is on it too.
    const side = (p: Vec3): number => (p[0] - origin[0]) * normal[0] + (p[1] - origin[1]) * normal[1] + (p[2] - origin[2]) * normal[2];
    expect(side(g.patch.centre)).toBeCloseTo(0, 4);
    const lifted: Vec3 = [edge[0], edge[1] + 25 * metresPerPixel(edge), edge[2]];
    expect(Math.abs(side(lifted))).toBeLessThan(0.002);
    expect(h.c.session.history.snapshot().undo).toHaveLength(1);
  });

  it('is undone whole by Escape, leaving no step', () => {
    const h = harness();
    const tool = new CutPlaneTool(h.c);
    const from = onScreen(gizmo(h).patch.centre);
    tool.down(from);
    tool.move(at(from.x, from.y - 30));
    expect(planeOf(h.store.current)).not.toEqual(planeOf(style));
    tool.cancel();
    expect(h.store.current).toBe(style);
    expect(h.c.session.history.canUndo).toBe(false);
    expect(h.interacting).toEqual([true, false]);
  });

  it('leaves the document alone on a click without a drag, and does not take a press away from its handles', () => {
    const h = harness();
    const tool = new CutPlaneTool(h.c);
    const from = onScreen(gizmo(h).patch.centre);
    expect(tool.down(from)).toBe(true);
    tool.move(at(from.x + 1, from.y));
    tool.up();
    expect(h.store.current).toBe(style);
    expect(h.c.session.history.canUndo).toBe(false);
    expect(tool.down(at(5, 5))).toBe(false);
  });

  it('is what the Style tool does with a press on the handles (not a wisp selection)', () => {
    const h = harness();
    const style0 = h.store.current;
    const tool = new StyleTool(h.c);
    const g = gizmo(h);
    expect(drag(tool, onScreen(g.patch.centre), 0, -30)).toBe(true);
    expect(h.c.state.wisps).toEqual(ids);
    expect(planeOf(h.store.current).origin[1]).toBeGreaterThan(planeOf(style0).origin[1]);
    expect(h.c.session.history.snapshot().undo).toHaveLength(1);
  });

  it('shortens the strands that reach below the plane once it is raised', () => {
    const h = harness();
    drag(new CutPlaneTool(h.c), onScreen(gizmo(h).patch.centre), 0, -40);
    const generator = new HairGenerator(head);
    generator.setRootSettings({ density: style.density, densityScale: style.hair.densityScale, seed: style.hair.seed });
    const lowest = (doc: HairStyle): number => {
      const { positions } = generator.generateWisp(doc.wisps[0]!, doc.hair);
      let y = Infinity;
      for (let i = 1; i < positions.length; i += 3) y = Math.min(y, positions[i]!);
      return y;
    };
    const raised = planeOf(h.store.current).origin[1];
    expect(lowest(style)).toBeLessThan(raised - 0.005);
    // Nothing hangs below the raised plane (but the shortest stubs of strands rooted beyond it).
    expect(lowest(h.store.current)).toBeGreaterThan(raised - 0.0015);
  });
});
