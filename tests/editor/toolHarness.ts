import { PerspectiveCamera } from 'three';
import { StyleStore } from '../../src/app/StyleStore';
import { EditorState } from '../../src/editor/EditorState';
import { EditSession } from '../../src/editor/EditSession';
import { ScalpPicker } from '../../src/editor/ScalpPicker';
import { ScreenSpace, type PointerInfo } from '../../src/editor/ScreenSpace';
import type { Tool, ToolContext } from '../../src/editor/tools/Tool';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import { deepFreeze } from '../../src/model/deepFreeze';
import { PRESETS } from '../../src/model/presets/presetStyles';
import type { HairStyle, Vec3 } from '../../src/model/HairStyle';

/** A tool's whole world in Node: a store holding `style`, an edit session over it, and what the tool showed. */
export interface ToolHarness {
  readonly c: ToolContext;
  readonly store: StyleStore;
  /** Every brush ring the tool asked for, in order. */
  readonly rings: Array<{ at: Vec3 | null; normal: Vec3 | null; radius: number }>;
  /** Every preview-quality switch, in order. */
  readonly interacting: boolean[];
}

/** A context for driving tools by pointer events; a refused edit or a report fails the test, unless `reports` collects them. */
export function toolHarness(head: HeadMesh, picker: ScalpPicker, screen: ScreenSpace, style: HairStyle, reports?: string[]): ToolHarness {
  const store = new StyleStore(style);
  const state = new EditorState();
  // Brush radii on the head, as these tests give them (the studio's default, screen pixels, has tests of its own).
  state.brushRadiusUnit = 'scene';
  const report = (m: string): void => {
    if (!reports) throw new Error(m);
    reports.push(m);
  };
  const session = new EditSession(store, head, state, report);
  const rings: ToolHarness['rings'] = [];
  const interacting: boolean[] = [];
  const c: ToolContext = {
    head,
    state,
    session,
    picker,
    screen,
    rotating: () => false,
    gizmo: () => null,
    cutPlane: () => null,
    setInteracting: (on) => interacting.push(on),
    showBrush: (at, normal, radius) => rings.push({ at, normal, radius }),
    report,
  };
  return { c, store, rings, interacting };
}

/** A pointer at (x, y) CSS pixels with no key held (or those given). */
export const pointerAt = (x: number, y: number, keys: Partial<PointerInfo> = {}): PointerInfo => ({ x, y, shift: false, alt: false, mod: false, ...keys });

/** Presses at the first point, moves through the rest, releases at the last: whether the tool took the gesture. */
export function drag(tool: Tool, points: readonly PointerInfo[]): boolean {
  const taken = tool.down(points[0]!);
  for (const p of points.slice(1)) tool.move(p);
  if (taken) tool.up(points[points.length - 1]!);
  return taken;
}

/** `steps` + 1 pointers evenly from (x0, y0) to (x1, y1). */
export function line(x0: number, y0: number, x1: number, y1: number, steps: number, keys: Partial<PointerInfo> = {}): PointerInfo[] {
  return Array.from({ length: steps + 1 }, (_, i) => pointerAt(x0 + ((x1 - x0) * i) / steps, y0 + ((y1 - y0) * i) / steps, keys));
}

/** The mannequin with the smooth medium preset, seen from the head's left side (+x) at 400 × 400 CSS pixels: where the brush tests stroke. */
export function smoothMediumFromTheLeft(): { head: HeadMesh; picker: ScalpPicker; screen: ScreenSpace; preset: HairStyle } {
  const head = buildMannequinHead();
  const camera = new PerspectiveCamera(30, 1, 0.01, 10);
  camera.position.set(0.75, 0.05, 0);
  camera.lookAt(0, 0.05, 0);
  camera.updateMatrixWorld();
  return {
    head,
    picker: new ScalpPicker(head),
    screen: new ScreenSpace(camera, { clientWidth: 400, clientHeight: 400 } as HTMLElement),
    preset: deepFreeze(PRESETS['smooth-medium'].build(head)),
  };
}
