import type { HeadMesh } from '../../geometry/head/HeadMesh';
import type { CutPlanePatch } from '../../model/cutPlane';
import type { Vec3 } from '../../model/HairStyle';
import type { CutPlane } from '../../model/modifiers';
import type { EditorState } from '../EditorState';
import type { EditSession } from '../EditSession';
import type { ScalpPicker } from '../ScalpPicker';
import type { PointerInfo, ScreenSpace } from '../ScreenSpace';

/** The styling-direction gizmo where it stands now: at the selected control point. */
export interface GizmoPose {
  readonly at: Vec3;
  readonly axes: readonly [Vec3, Vec3, Vec3];
  /** Screen length of the arrows, metres. */
  readonly length: number;
}

/** The cut-plane gizmo where it stands now: over the first selected wisp, for its cut at `index` of the stack. */
export interface CutPlaneGizmo {
  readonly index: number;
  readonly plane: CutPlane;
  readonly patch: CutPlanePatch;
  /** Screen length of the arrow along the normal, metres (as the styling gizmo's arrows). */
  readonly length: number;
}

/** What every tool works with. */
export interface ToolContext {
  readonly head: HeadMesh;
  readonly state: EditorState;
  readonly session: EditSession;
  readonly picker: ScalpPicker;
  readonly screen: ScreenSpace;
  /** Whether the rotate key (R) is held: a drag turns the styling frame. */
  readonly rotating: () => boolean;
  readonly gizmo: () => GizmoPose | null;
  /** The selected wisp's cut plane, when it has one and the Style tool is on. */
  readonly cutPlane: () => CutPlaneGizmo | null;
  /** Preview quality while something moves. */
  readonly setInteracting: (on: boolean) => void;
  /** The brush ring at a head point, lying on the skin (null hides it); radius m. */
  readonly showBrush: (at: Vec3 | null, normal: Vec3 | null, radius: number) => void;
  readonly report: (message: string) => void;
}

/**
 * A tool: a small state machine fed pointer events. `down` returns whether
 * the tool takes the gesture; if not, the camera orbits instead.
 */
export interface Tool {
  down(p: PointerInfo): boolean;
  move(p: PointerInfo): void;
  up(p: PointerInfo): void;
  /** The pointer moves with no button down. */
  hover(p: PointerInfo | null): void;
  /** Escape, or the pointer was lost: undo what the gesture did so far. */
  cancel(): void;
}

/** An editing gesture starts: what follows until it ends is one undo step, drawn at preview quality. */
export function beginEdit(c: ToolContext, label: string): void {
  c.session.begin(label);
  c.setInteracting(true);
}

/** The gesture ends: kept as one undo step, or (Escape, a lost pointer) undone. Full quality again. */
export function endEdit(c: ToolContext, keep: boolean): void {
  if (keep) c.session.commit();
  else c.session.cancel();
  c.setInteracting(false);
}
