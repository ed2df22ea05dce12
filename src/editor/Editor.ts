import { Vector3 } from 'three';
import type { HeadMesh } from '../geometry/head/HeadMesh';
import type { HairStyle } from '../model/HairStyle';
import { EditorOverlay, GIZMO_PIXELS } from '../render/EditorOverlay';
import { TRIANGLE_MARK, type HeadModel } from '../render/HeadModel';
import type { EditorState, ToolName } from './EditorState';
import type { EditSession } from './EditSession';
import { triangleOwners } from './ownership';
import { ScalpPicker } from './ScalpPicker';
import { ScreenSpace, type PointerInfo } from './ScreenSpace';
import { curveTangentAt, stylingFrame } from './stylingFrame';
import { DensityTool, ScalpTool } from './tools/ScalpTool';
import { CombTool } from './tools/CombTool';
import { StyleTool } from './tools/StyleTool';
import type { GizmoPose, Tool, ToolContext } from './tools/Tool';

export interface EditorView {
  readonly container: HTMLElement;
  readonly canvas: HTMLElement;
  readonly camera: ConstructorParameters<typeof ScreenSpace>[0];
  readonly headModel: HeadModel;
  readonly overlay: EditorOverlay;
  readonly redraw: () => void;
  readonly setInteracting: (on: boolean) => void;
}

/**
 * Pointer and key events on the view, routed to the active tool. A tool
 * that takes a pointer-down owns the gesture; otherwise the camera orbits.
 * Keeps the overlay (key strands, gizmo, brush) and the triangle marks in
 * step with the document and the selection.
 */
export class Editor {
  readonly picker: ScalpPicker;
  readonly screen: ScreenSpace;
  private readonly tools: Record<ToolName, Tool>;
  private active: Tool | null = null;
  private pointerId: number | null = null;
  private rotateHeld = false;
  private marksFor: { triangles: ReadonlyArray<readonly number[]>; version: number; tool: ToolName } | null = null;
  private version = 0;

  constructor(
    readonly head: HeadMesh,
    readonly state: EditorState,
    readonly session: EditSession,
    private readonly view: EditorView,
    report: (message: string) => void,
  ) {
    this.picker = new ScalpPicker(head);
    this.screen = new ScreenSpace(view.camera, view.canvas);
    const context: ToolContext = {
      head,
      state,
      session,
      picker: this.picker,
      screen: this.screen,
      rotating: () => this.rotateHeld,
      gizmo: () => this.gizmo(),
      setInteracting: view.setInteracting,
      report,
    };
    const cursor = (at: [number, number, number] | null, normal: [number, number, number] | null): void => {
      view.overlay.showBrush(at, normal, state.brushRadius);
      view.redraw();
    };
    this.tools = { style: new StyleTool(context), comb: new CombTool(context, cursor), scalp: new ScalpTool(context, cursor), density: new DensityTool(context, cursor) };
    // Capture phase on the container: the tool sees the pointer before the orbit controls on the canvas do.
    view.container.addEventListener('pointerdown', this.onDown, { capture: true });
    view.container.addEventListener('pointermove', this.onMove, { capture: true });
    view.container.addEventListener('pointerup', this.onUp, { capture: true });
    view.container.addEventListener('pointercancel', this.onCancel, { capture: true });
    view.container.addEventListener('pointerleave', () => this.tools[this.state.tool].hover(null));
    window.addEventListener('keydown', this.onKeyDown);
    window.addEventListener('keyup', this.onKeyUp);
    window.addEventListener('blur', () => (this.rotateHeld = false));
    state.subscribe(() => {
      this.version++;
      this.refresh();
    });
  }

  /** Switches the pointer's tool (ending any gesture). */
  setTool(tool: ToolName): void {
    if (this.state.tool === tool) return;
    this.cancelGesture();
    this.tools[this.state.tool].hover(null);
    this.state.tool = tool;
    this.state.changed();
  }

  /** Escape: a gesture under way is undone; otherwise the selection is cleared. */
  escape(): void {
    if (this.active) {
      this.cancelGesture();
      return;
    }
    if (this.state.point !== null) this.state.selectPoint(null);
    else if (this.state.wisps.length > 0) this.state.selectWisps([]);
    else if (this.state.triangles.size > 0) this.state.setTriangles([]);
  }

  /** The gizmo at the selected control point, in the current document. */
  gizmo(): GizmoPose | null {
    const { state } = this;
    const wisp = state.wisp ? this.session.current.wisps.find((w) => w.id === state.wisp) : undefined;
    if (!wisp || state.point === null || state.point >= wisp.keyStrand.length) return null;
    const at = wisp.keyStrand[state.point]!;
    const tangent = curveTangentAt(wisp.keyStrand, state.point);
    const scalp = this.picker.closestScalpPoint(new Vector3(...at));
    const { axes } = stylingFrame(tangent, [scalp.normal.x, scalp.normal.y, scalp.normal.z], state.rotation(wisp.id));
    const length = EditorOverlay.metresPerPixel(this.view.camera, new Vector3(...at), this.screen.height) * GIZMO_PIXELS;
    return { at, axes, length };
  }

  /** Brings the overlay and the triangle marks up to date (after a document, selection or camera change). */
  refresh(): void {
    const doc = this.session.current;
    const { state, view } = this;
    const selected = state.wisps.map((id) => doc.wisps.find((w) => w.id === id)).filter((w) => w !== undefined);
    view.overlay.showKeyStrands(
      selected.map((w) => w.keyStrand),
      state.point,
    );
    const gizmo = this.gizmo();
    view.overlay.showGizmo(gizmo?.at ?? null, gizmo?.axes ?? null, state.axis);
    // Repainting the head's 44k triangles is the costly part: only when ownership or the selection changed, not while a key strand moves.
    const triangles = doc.wisps.map((w) => w.triangles);
    const m = this.marksFor;
    const same = m && m.version === this.version && m.tool === state.tool && m.triangles.length === triangles.length && m.triangles.every((t, i) => t === triangles[i]);
    if (!same) {
      view.headModel.setMarks(this.marks(doc));
      this.marksFor = { triangles, version: this.version, tool: state.tool };
    }
    view.redraw();
  }

  private marks(doc: HairStyle): Uint8Array | null {
    const { state } = this;
    const showOwners = state.tool === 'scalp' || state.tool === 'density';
    if (!showOwners && state.wisps.length === 0 && state.triangles.size === 0) return null;
    const owner = triangleOwners(doc, this.head);
    const marks = new Uint8Array(owner.length);
    const selectedIndex = new Set(state.wisps.map((id) => doc.wisps.findIndex((w) => w.id === id)));
    for (let t = 0; t < owner.length; t++) {
      const o = owner[t]!;
      if (o < 0) continue;
      if (selectedIndex.has(o)) marks[t] = TRIANGLE_MARK.ownedBySelected;
      else if (showOwners) marks[t] = TRIANGLE_MARK.owned;
    }
    for (const t of state.triangles) marks[t] = TRIANGLE_MARK.selected;
    return marks;
  }

  private info(e: PointerEvent): PointerInfo {
    const rect = this.view.canvas.getBoundingClientRect();
    return { x: e.clientX - rect.left, y: e.clientY - rect.top, shift: e.shiftKey, alt: e.altKey, mod: e.ctrlKey || e.metaKey };
  }

  private readonly onDown = (e: PointerEvent): void => {
    if (e.button !== 0 || this.active || e.target !== this.view.canvas) return;
    const tool = this.tools[this.state.tool];
    if (!tool.down(this.info(e))) return;
    // Ours: the orbit controls never see this gesture.
    e.stopPropagation();
    e.preventDefault();
    this.active = tool;
    this.pointerId = e.pointerId;
    try {
      this.view.canvas.setPointerCapture?.(e.pointerId);
    } catch {
      // A pointer the browser does not know (a synthetic event): the container still routes its moves.
    }
  };

  private readonly onMove = (e: PointerEvent): void => {
    if (this.active && e.pointerId === this.pointerId) {
      e.stopPropagation();
      this.active.move(this.info(e));
    } else if (!this.active && e.buttons === 0 && e.target === this.view.canvas) {
      this.tools[this.state.tool].hover(this.info(e));
    }
  };

  private readonly onUp = (e: PointerEvent): void => {
    if (!this.active || e.pointerId !== this.pointerId) return;
    e.stopPropagation();
    const tool = this.active;
    this.active = null;
    this.pointerId = null;
    tool.up(this.info(e));
  };

  private readonly onCancel = (e: PointerEvent): void => {
    if (this.active && e.pointerId === this.pointerId) this.cancelGesture();
  };

  private cancelGesture(): void {
    const tool = this.active;
    this.active = null;
    this.pointerId = null;
    tool?.cancel();
  }

  private readonly onKeyDown = (e: KeyboardEvent): void => {
    if (e.key === 'r' || e.key === 'R') this.rotateHeld = true;
    if (e.key === 'Escape') this.escape();
  };

  private readonly onKeyUp = (e: KeyboardEvent): void => {
    if (e.key === 'r' || e.key === 'R') this.rotateHeld = false;
  };
}
