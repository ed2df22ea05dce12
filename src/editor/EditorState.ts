import type { WispId } from '../model/HairStyle';
import type { RootFalloff } from '../model/ops/brushes/BrushDab';
import { IDENTITY_ROTATION, type FrameRotation } from './stylingFrame';
import { DEFAULT_BRUSH_PIXELS, type BrushRadiusUnit } from '../model/ops/brushes/brushSize';

/** The groom brushes: they shape, lengthen, add and remove wisps under a ring that follows the pointer. */
export type BrushName = 'comb' | 'smooth' | 'puff' | 'pinch' | 'snake-hook' | 'slide' | 'grow' | 'cut' | 'add' | 'erase' | 'density' | 'select';

/**
 * What the pointer does on the head: shape wisps by their control points,
 * select scalp triangles, brush, or paint where the scalp is (an imported head).
 */
export type ToolName = 'style' | 'scalp' | 'paint-scalp' | BrushName;

/** How each tool is called in the status bar. */
export const TOOL_NAMES: Record<ToolName, string> = {
  style: 'Style',
  scalp: 'Scalp',
  'paint-scalp': 'Scalp paint',
  comb: 'Comb',
  smooth: 'Smooth',
  puff: 'Puff',
  pinch: 'Pinch',
  'snake-hook': 'Snake hook',
  slide: 'Slide',
  grow: 'Grow / Shrink',
  cut: 'Cut',
  add: 'Add',
  erase: 'Delete brush',
  density: 'Density brush',
  select: 'Select brush',
};

/** The styling directions at a control point: curve tangent, scalp normal, their perpendicular. */
export type Axis = 0 | 1 | 2;
export const AXIS_NAMES = ['tangent', 'normal', 'perpendicular'] as const;

export type EditorListener = () => void;

/**
 * The editor's view state: which tool is active and what is selected. None of
 * it is in the document, so selecting never touches undo history.
 */
export class EditorState {
  tool: ToolName = 'style';
  /** Scalp triangles picked with the scalp tool, in the order picked (the first anchors a new wisp). */
  readonly triangles = new Set<number>();
  /** Selected wisps; the first is the one whose key strand shows its control points. */
  wisps: WispId[] = [];
  /** The selected control point of the first selected wisp, or null. */
  point: number | null = null;
  axis: Axis = 0;
  /**
   * Which modifier of the first selected wisp's stack the cut-plane gizmo
   * edits, when that is a cut in plane mode (else the last such cut there).
   */
  cutIndex: number | null = null;
  /** Per key strand: how the user turned its styling frame. */
  readonly rotations = new Map<WispId, FrameRotation>();
  /** What the brushes' radius (scalp selection, density, the groom brushes) is measured in: screen pixels or millimetres on the head. */
  brushRadiusUnit: BrushRadiusUnit = 'view';
  /** CSS px: the brushes' radius on screen, in `view` units. */
  brushPixels = DEFAULT_BRUSH_PIXELS;
  /** m: the brushes' radius on the head, in `scene` units. */
  brushRadius = 0.008;
  /** 0..1: how much a groom brush's dab does (pen pressure scales it). */
  brushStrength = 0.5;
  /** How a groom brush's effect is shared from root to tip. */
  brushFalloff: RootFalloff = 'smooth';
  /** cm²: about how much scalp each wisp that Fill or the Add brush grows covers. */
  fillArea = 4;
  /** Strands per cm² the density brush paints. */
  brushDensity = 150;
  /** Every edit to a wisp is applied to its mirror twin too. */
  symmetry = false;
  private readonly listeners = new Set<EditorListener>();

  get wisp(): WispId | null {
    return this.wisps[0] ?? null;
  }

  rotation(wisp: WispId): FrameRotation {
    return this.rotations.get(wisp) ?? IDENTITY_ROTATION;
  }

  selectWisps(wisps: readonly WispId[]): void {
    const same = wisps.length === this.wisps.length && wisps.every((w, i) => w === this.wisps[i]);
    if (same) return;
    this.wisps = [...wisps];
    this.point = null;
    this.changed();
  }

  selectPoint(point: number | null): void {
    if (this.point === point) return;
    this.point = point;
    this.changed();
  }

  setTriangles(triangles: Iterable<number>): void {
    this.triangles.clear();
    for (const t of triangles) this.triangles.add(t);
    this.changed();
  }

  subscribe(listener: EditorListener): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  /** Tells the views (overlay, panels, status) that something here changed. */
  changed(): void {
    for (const listener of this.listeners) listener();
  }
}
