import { snapPlane } from '../../model/cutPlane';
import type { Vec3, WispId } from '../../model/HairStyle';
import type { CutPlane } from '../../model/modifiers';
import { editModifier } from '../../model/ops';
import { distanceToSegment, type PointerInfo } from '../ScreenSpace';
import { dragAlongAxis } from '../stylingFrame';
import { beginEdit, endEdit, type CutPlaneGizmo, type Tool, type ToolContext } from './Tool';

/** Pixels around a handle that still hit it (as the styling gizmo's). */
const HIT_PX = 9;
/** m: the plane's origin stays this close to the head (well inside the document's limits). */
const REACH = 1;

/** What a drag holds: the centre (or the arrow) moves the plane along its normal, an edge handle (on u or on v) tilts it about the centre. */
export type CutPlaneGrip = 'move' | 'tilt-u' | 'tilt-v';

type State =
  | { kind: 'idle' }
  | { kind: 'holding'; grip: CutPlaneGrip; wisps: readonly WispId[]; gizmo: CutPlaneGizmo; x: number; y: number; moved: boolean };

const add = (a: Vec3, b: Vec3, s = 1): Vec3 => [a[0] + b[0] * s, a[1] + b[1] * s, a[2] + b[2] * s];
const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const clamp = (v: number): number => Math.min(REACH, Math.max(-REACH, v));

/**
 * The cut-plane gizmo's gestures, within the Style tool: press on the
 * plane's centre handle or its arrow and drag to slide the plane along its
 * normal; press on an edge handle and drag to tilt it about its centre.
 * Each drag works from the plane as it was at pointer-down (start + delta)
 * and is one undo step over the selected wisps (the editModifier op).
 */
export class CutPlaneTool implements Tool {
  private state: State = { kind: 'idle' };

  constructor(private readonly c: ToolContext) {}

  /**
   * The grip under the pointer, or null. An edge handle seen end-on (its
   * edge pointing at the viewer, onto the centre) is left out: the centre
   * is meant there, and the other edge handle tilts the plane in this view.
   */
  gripAt(p: PointerInfo, gizmo: CutPlaneGizmo): CutPlaneGrip | null {
    const { screen } = this.c;
    const { centre, normal } = gizmo.patch;
    const middle = screen.project(centre);
    const tip = screen.project(add(centre, normal, gizmo.length));
    let best: CutPlaneGrip | null = null;
    let nearest = HIT_PX;
    if (middle.inFront) {
      nearest = Math.min(Math.hypot(p.x - middle.x, p.y - middle.y), distanceToSegment(p.x, p.y, middle, tip));
      if (nearest <= HIT_PX) best = 'move';
      else nearest = HIT_PX;
    }
    for (const grip of ['tilt-u', 'tilt-v'] as const) {
      const edge = screen.project(edgeOf(gizmo, grip));
      if (!edge.inFront || Math.hypot(edge.x - middle.x, edge.y - middle.y) < 2 * HIT_PX) continue;
      const d = Math.hypot(p.x - edge.x, p.y - edge.y);
      if (d <= nearest) {
        nearest = d;
        best = grip;
      }
    }
    return best;
  }

  down(p: PointerInfo): boolean {
    const gizmo = this.c.cutPlane();
    if (!gizmo) return false;
    const grip = this.gripAt(p, gizmo);
    if (!grip) return false;
    this.state = { kind: 'holding', grip, wisps: [...this.c.state.wisps], gizmo, x: p.x, y: p.y, moved: false };
    return true;
  }

  move(p: PointerInfo): void {
    const s = this.state;
    if (s.kind !== 'holding') return;
    if (!s.moved) {
      if (Math.hypot(p.x - s.x, p.y - s.y) < 2) return;
      s.moved = true;
      beginEdit(this.c, s.grip === 'move' ? 'Move cut plane' : 'Tilt cut plane');
    }
    const plane = this.planeAt(s.grip, s.gizmo, [p.x - s.x, p.y - s.y]);
    const { index } = s.gizmo;
    this.c.session.update((doc) => editModifier(doc, { wispIds: s.wisps, index, type: 'cut', changes: { plane } }), s.wisps);
  }

  up(): void {
    if (this.state.kind === 'holding' && this.state.moved) endEdit(this.c, true);
    this.state = { kind: 'idle' };
  }

  hover(): void {}

  cancel(): void {
    if (this.state.kind === 'holding' && this.state.moved) endEdit(this.c, false);
    this.state = { kind: 'idle' };
  }

  /** The plane after a drag of `delta` pixels from pointer-down. */
  private planeAt(grip: CutPlaneGrip, gizmo: CutPlaneGizmo, delta: readonly [number, number]): CutPlane {
    const project = (q: Vec3): readonly [number, number] => {
      const r = this.c.screen.project(q);
      return [r.x, r.y];
    };
    const { centre, normal, u, v, halfU, halfV } = gizmo.patch;
    if (grip === 'move') {
      const t = dot(add(dragAlongAxis(centre, normal, delta, project), centre, -1), normal);
      const origin = add(gizmo.plane.origin, normal, t);
      return snapPlane({ origin: [clamp(origin[0]), clamp(origin[1]), clamp(origin[2])], normal: gizmo.plane.normal });
    }
    // The edge handle follows the pointer along the normal; the plane turns about the centre to pass through it.
    const [axis, half] = grip === 'tilt-u' ? [u, halfU] : [v, halfV];
    const edge = add(centre, axis, half);
    const t = dot(add(dragAlongAxis(edge, normal, delta, project), edge, -1), normal);
    return snapPlane({ origin: centre, normal: add(add([0, 0, 0], normal, half), axis, -t) });
  }
}

/** Where a tilt handle sits: the middle of the patch's edge along u or v. */
export function edgeOf(gizmo: CutPlaneGizmo, grip: 'tilt-u' | 'tilt-v'): Vec3 {
  const { centre, u, v, halfU, halfV } = gizmo.patch;
  return grip === 'tilt-u' ? add(centre, u, halfU) : add(centre, v, halfV);
}
