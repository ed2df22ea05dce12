import { Vector3, type PerspectiveCamera } from 'three';
import type { HeadMesh } from '../geometry/head/HeadMesh';
import type { CutPlanePatch } from '../model/cutPlane';
import type { HairStyle, Vec3 } from '../model/HairStyle';
import { cutPlaneGizmo, type WispBounds } from './cutPlaneGizmo';
import type { EditorState, ToolName } from './EditorState';
import type { EditSession } from './EditSession';
import { triangleOwners } from './ownership';
import { ScalpMask } from './ScalpMask';
import { ScalpPicker } from './ScalpPicker';
import { ScreenSpace, type PointerInfo } from './ScreenSpace';
import { curveTangentAt, stylingFrame } from './stylingFrame';
import { densityTool } from './tools/DensityTool';
import { groomBrushes } from './tools/groomBrushes';
import { scalpPaintTool } from './tools/ScalpPaintTool';
import { scalpTool } from './tools/ScalpTool';
import { StyleTool } from './tools/StyleTool';
import type { CutPlaneGizmo, GizmoPose, Tool, ToolContext } from './tools/Tool';

/** What the editor draws over the head: handles that keep their size on screen. */
export interface HandlesView {
  showKeyStrands(strands: readonly (readonly Vec3[])[], selected: number | null): void;
  showGizmo(at: Vec3 | null, axes: readonly [Vec3, Vec3, Vec3] | null, active: number): void;
  /** The selected wisp's cut plane with its handles (null hides it). */
  showCutPlane(patch: CutPlanePatch | null): void;
  /** The brush ring, lying on the skin at `at` (null hides it); radius m. */
  showBrush(at: Vec3 | null, normal: Vec3 | null, radius: number): void;
  /** m: how long the gizmo's arrows are drawn at a point now. */
  gizmoLength(at: Vec3): number;
}

/** How the head shows the editor's triangles: selection and ownership marks, and a scalp being painted. */
export interface HeadMarksView {
  /** The codes `setMarks` takes. */
  readonly codes: { readonly owned: number; readonly ownedBySelected: number; readonly selected: number };
  /** One code per head triangle (0: unmarked), or null for none. */
  setMarks(marks: Uint8Array | null): void;
  /** A scalp being painted (1 per scalp triangle), tinted instead of the head's own, or null. */
  setScalpPreview(mask: Uint8Array | null): void;
  /** Whether the scalp is tinted (Tint): the wisps' triangles are then marked too, so the bare scalp stands out. */
  readonly showsScalp: boolean;
}

export interface EditorView {
  readonly container: HTMLElement;
  readonly canvas: HTMLElement;
  readonly camera: PerspectiveCamera;
  readonly handles: HandlesView;
  readonly marks: HeadMarksView;
  readonly redraw: () => void;
  readonly setInteracting: (on: boolean) => void;
  /** Bounds of a wisp's strands as drawn (m), or null: what its cut plane is sized to. */
  readonly wispBounds?: WispBounds;
  /** Ends the editor's listeners on the view and the window (the studio moving to another head). */
  readonly signal?: AbortSignal;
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
  /** The scalp being painted on an imported head (the Scalp paint tool's). */
  readonly scalpMask: ScalpMask;
  private readonly tools: Record<ToolName, Tool>;
  private active: Tool | null = null;
  private pointerId: number | null = null;
  private rotateHeld = false;
  private marksFor: { triangles: ReadonlyArray<readonly number[]>; version: number; tool: ToolName; tinted: boolean } | null = null;
  private version = 0;
  private previewFor: { mask: Uint8Array | null } | null = null;

  constructor(
    readonly head: HeadMesh,
    readonly state: EditorState,
    readonly session: EditSession,
    private readonly view: EditorView,
    report: (message: string) => void,
  ) {
    this.picker = new ScalpPicker(head);
    this.screen = new ScreenSpace(view.camera, view.canvas);
    this.scalpMask = new ScalpMask(head);
    const context: ToolContext = {
      head,
      state,
      session,
      picker: this.picker,
      screen: this.screen,
      rotating: () => this.rotateHeld,
      gizmo: () => this.gizmo(),
      cutPlane: () => this.cutPlane(),
      setInteracting: view.setInteracting,
      showBrush: (at, normal, radius) => {
        view.handles.showBrush(at, normal, radius);
        view.redraw();
      },
      report,
    };
    this.tools = {
      style: new StyleTool(context),
      ...groomBrushes(context),
      scalp: scalpTool(context),
      density: densityTool(context),
      'paint-scalp': scalpPaintTool(context, this.scalpMask),
    };
    this.scalpMask.subscribe(() => this.refresh());
    // Capture phase on the container: the tool sees the pointer before the orbit controls on the canvas do.
    const signal = view.signal;
    view.container.addEventListener('pointerdown', this.onDown, { capture: true, signal });
    view.container.addEventListener('pointermove', this.onMove, { capture: true, signal });
    view.container.addEventListener('pointerup', this.onUp, { capture: true, signal });
    view.container.addEventListener('pointercancel', this.onCancel, { capture: true, signal });
    view.container.addEventListener('pointerleave', () => this.tools[this.state.tool].hover(null), { signal });
    // Capture, as the toolbars do: the panels keep keys from bubbling out of them.
    window.addEventListener('keydown', this.onKeyDown, { capture: true, signal });
    window.addEventListener('keyup', this.onKeyUp, { capture: true, signal });
    window.addEventListener('blur', () => (this.rotateHeld = false), { signal });
    state.subscribe(() => {
      this.version++;
      this.refresh();
    });
    session.subscribe(() => this.refresh());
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
    return { at, axes, length: this.view.handles.gizmoLength(at) };
  }

  /** The cut-plane gizmo over the first selected wisp, if it has a cut in plane mode (see cutPlaneGizmo). */
  cutPlane(): CutPlaneGizmo | null {
    return cutPlaneGizmo(this.session.current, this.state, this.view.wispBounds, (at) => this.view.handles.gizmoLength(at));
  }

  /** Brings the overlay and the triangle marks up to date (after a document, selection or camera change). */
  refresh(): void {
    const doc = this.session.current;
    const { state, view } = this;
    const selected = state.wisps.map((id) => doc.wisps.find((w) => w.id === id)).filter((w) => w !== undefined);
    view.handles.showKeyStrands(
      selected.map((w) => w.keyStrand),
      state.point,
    );
    const gizmo = this.gizmo();
    view.handles.showGizmo(gizmo?.at ?? null, gizmo?.axes ?? null, state.axis);
    view.handles.showCutPlane(this.cutPlane()?.patch ?? null);
    // Repainting the head's 44k triangles is the costly part: only when ownership or the selection changed, not while a key strand moves.
    const triangles = doc.wisps.map((w) => w.triangles);
    const m = this.marksFor;
    const tinted = view.marks.showsScalp;
    const same = m && m.version === this.version && m.tool === state.tool && m.tinted === tinted && m.triangles.length === triangles.length && m.triangles.every((t, i) => t === triangles[i]);
    if (!same) {
      view.marks.setMarks(this.marks(doc));
      this.marksFor = { triangles, version: this.version, tool: state.tool, tinted };
    }
    // The painted scalp shows while its tool is on, and after, until applied or discarded.
    const preview = state.tool === 'paint-scalp' || this.scalpMask.changed ? this.scalpMask.painted : null;
    if (this.previewFor?.mask !== preview) {
      view.marks.setScalpPreview(preview);
      this.previewFor = { mask: preview };
    }
    view.redraw();
  }

  private marks(doc: HairStyle): Uint8Array | null {
    const { state } = this;
    // With the scalp tinted, the covered scalp is marked too: what stays in the tint is bare.
    const showOwners = state.tool === 'scalp' || state.tool === 'density' || this.view.marks.showsScalp;
    if (!showOwners && state.wisps.length === 0 && state.triangles.size === 0) return null;
    const owner = triangleOwners(doc, this.head);
    const marks = new Uint8Array(owner.length);
    const codes = this.view.marks.codes;
    const selectedIndex = new Set(state.wisps.map((id) => doc.wisps.findIndex((w) => w.id === id)));
    for (let t = 0; t < owner.length; t++) {
      const o = owner[t]!;
      if (o < 0) continue;
      if (selectedIndex.has(o)) marks[t] = codes.ownedBySelected;
      else if (showOwners) marks[t] = codes.owned;
    }
    for (const t of state.triangles) marks[t] = codes.selected;
    return marks;
  }

  private info(e: PointerEvent): PointerInfo {
    const rect = this.view.canvas.getBoundingClientRect();
    // A mouse reports 0.5 while a button is down and a finger often 0 or 1: only a pen's pressure means anything.
    const pressure = e.pointerType === 'pen' && e.pressure > 0 ? e.pressure : 1;
    return { x: e.clientX - rect.left, y: e.clientY - rect.top, shift: e.shiftKey, alt: e.altKey, mod: e.ctrlKey || e.metaKey, pressure };
  }

  /** Fingers on the screen now, with where each was last (a second one turns a styling touch into an orbit). */
  private readonly touches = new Map<number, { x: number; y: number }>();
  /** A pointer-down the editor sends the orbit controls itself, handing them a finger: not a gesture of ours. */
  private handingOver = false;

  /**
   * A second finger lands: whatever the first one was doing with the tool
   * is undone, and both go to the camera (two fingers orbit and pinch-zoom).
   * The orbit controls never saw the first finger's press, so it is sent
   * to them again where that finger is now.
   */
  private secondFinger(e: PointerEvent): void {
    const first = [...this.touches].find(([id]) => id !== e.pointerId);
    if (!first || !this.active || first[0] !== this.pointerId) return;
    this.cancelGesture();
    const [pointerId, { x, y }] = first;
    this.handingOver = true;
    try {
      this.view.canvas.dispatchEvent(new PointerEvent('pointerdown', { pointerId, pointerType: 'touch', isPrimary: true, clientX: x, clientY: y, button: 0, buttons: 1, bubbles: true }));
    } finally {
      this.handingOver = false;
    }
  }

  private readonly onDown = (e: PointerEvent): void => {
    if (this.handingOver) return;
    if (e.pointerType === 'touch') {
      this.touches.set(e.pointerId, { x: e.clientX, y: e.clientY });
      if (this.touches.size > 1) return this.secondFinger(e);
    }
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
    if (this.touches.has(e.pointerId)) this.touches.set(e.pointerId, { x: e.clientX, y: e.clientY });
    if (this.active && e.pointerId === this.pointerId) {
      e.stopPropagation();
      this.active.move(this.info(e));
    } else if (!this.active && e.buttons === 0 && e.target === this.view.canvas) {
      this.tools[this.state.tool].hover(this.info(e));
    }
  };

  private readonly onUp = (e: PointerEvent): void => {
    this.touches.delete(e.pointerId);
    if (!this.active || e.pointerId !== this.pointerId) return;
    e.stopPropagation();
    const tool = this.active;
    this.active = null;
    this.pointerId = null;
    tool.up(this.info(e));
  };

  private readonly onCancel = (e: PointerEvent): void => {
    this.touches.delete(e.pointerId);
    if (this.active && e.pointerId === this.pointerId) this.cancelGesture();
  };

  private cancelGesture(): void {
    const tool = this.active;
    this.active = null;
    this.pointerId = null;
    tool?.cancel();
  }

  private readonly onKeyDown = (e: KeyboardEvent): void => {
    const typing = e.target instanceof HTMLTextAreaElement || (e.target instanceof HTMLInputElement && (e.target.type === 'text' || e.target.type === 'number'));
    if ((e.key === 'r' || e.key === 'R') && !typing) this.rotateHeld = true;
    if (e.key === 'Escape') this.escape();
  };

  private readonly onKeyUp = (e: KeyboardEvent): void => {
    if (e.key === 'r' || e.key === 'R') this.rotateHeld = false;
  };
}
