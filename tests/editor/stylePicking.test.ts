import { PerspectiveCamera } from 'three';
import { beforeAll, describe, expect, it } from 'vitest';
import { StyleStore } from '../../src/app/StyleStore';
import { EditorState } from '../../src/editor/EditorState';
import { EditSession } from '../../src/editor/EditSession';
import { keyStrandSamples } from '../../src/editor/ownership';
import { ScalpPicker } from '../../src/editor/ScalpPicker';
import { ScreenSpace, type PointerInfo } from '../../src/editor/ScreenSpace';
import { StyleTool } from '../../src/editor/tools/StyleTool';
import type { ToolContext } from '../../src/editor/tools/Tool';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import { emptyStyle, type HairStyle, type Vec3 } from '../../src/model/HairStyle';
import { createWisp, mirrorWisp } from '../../src/model/ops';

/**
 * Picking with the Style tool, through its pointer events in Node: a wisp
 * on each side of the head at ear height, seen from the front right, so the
 * left one's key strand lies behind the head, at 400 × 400 CSS pixels.
 */
let head: HeadMesh;
let picker: ScalpPicker;
let screen: ScreenSpace;
let style: HairStyle;

beforeAll(() => {
  head = buildMannequinHead();
  picker = new ScalpPicker(head);
  const camera = new PerspectiveCamera(30, 1, 0.01, 10);
  // From the front right, a little above: the left side of the head (−x) is out of sight behind it.
  camera.position.set(0.45, 0.05, 0.4);
  camera.lookAt(0, 0.02, -0.02);
  camera.updateMatrixWorld();
  screen = new ScreenSpace(camera, { clientWidth: 400, clientHeight: 400 } as HTMLElement);
  const c = head.topology.centroids;
  const side = Array.from(head.scalpTriangles)
    .filter((t) => Math.abs(c[t * 3 + 2]! + 0.01) < 0.012 && c[t * 3 + 1]! > 0.03 && c[t * 3 + 1]! < 0.05)
    .sort((a, b) => c[b * 3]! - c[a * 3]!);
  const right = createWisp(emptyStyle(head, 'pick'), { head, triangles: [side[0]!] });
  style = mirrorWisp(right, { head, wispId: right.wisps[0]!.id });
});

function tool(): { tool: StyleTool; state: EditorState } {
  const store = new StyleStore(style);
  const state = new EditorState();
  const session = new EditSession(store, head, state, (m) => {
    throw new Error(m);
  });
  const c: ToolContext = {
    head,
    state,
    session,
    picker,
    screen,
    rotating: () => false,
    gizmo: () => null,
    cutPlane: () => null,
    setInteracting: () => {},
    showBrush: () => {},
    report: (m) => {
      throw new Error(m);
    },
  };
  return { tool: new StyleTool(c), state };
}

const click = (t: StyleTool, p: PointerInfo): void => {
  if (t.down(p)) t.up();
};
const onScreen = (p: Vec3): PointerInfo => {
  const s = screen.project(p);
  return { x: s.x, y: s.y, shift: false, alt: false, mod: false };
};

describe('the Style tool picks what is in sight', () => {
  it('a click on the near wisp\'s key strand selects it', () => {
    const { tool: t, state } = tool();
    const near = style.wisps[0]!;
    expect(near.keyStrand[0]![0]).toBeGreaterThan(0);
    click(t, onScreen(keyStrandSamples(near)[12]!));
    expect(state.wisps).toEqual([near.id]);
  });

  it('a click where the far wisp\'s key strand lies behind the head does not select it', () => {
    const { tool: t, state } = tool();
    const far = style.wisps[1]!;
    expect(far.keyStrand[0]![0]).toBeLessThan(0);
    // Its strand near the root, behind the skull from this side; nothing of the near wisp is drawn there.
    const behind = keyStrandSamples(far)[3]!;
    const at = onScreen(behind);
    const nearOnScreen = keyStrandSamples(style.wisps[0]!).map((q) => screen.project(q));
    expect(Math.min(...nearOnScreen.map((s) => Math.hypot(s.x - at.x, s.y - at.y)))).toBeGreaterThan(12);
    click(t, at);
    expect(state.wisps).not.toContain(far.id);
  });
});
