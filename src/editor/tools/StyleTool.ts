import { Vector3 } from 'three';
import { KEY_STRAND_CLEARANCE } from '../../model/defaultKeyStrand';
import type { HairStyle, Vec3, WispId } from '../../model/HairStyle';
import { moveControlPoint } from '../../model/ops';
import type { Axis } from '../EditorState';
import { keyStrandSamples, triangleOwners } from '../ownership';
import { distanceToSegment, type PointerInfo } from '../ScreenSpace';
import { dragAlongAxis, keepOutsideHead, rotateFrameAbout, type FrameRotation } from '../stylingFrame';
import { CutPlaneTool } from './CutPlaneTool';
import { beginEdit, endEdit, type Tool, type ToolContext } from './Tool';

/** Pixels around a handle that still hit it (the paper's hit region). */
const HIT_PX = 9;
/** m: how far behind the skin a point may be and still count as seen (a strand resting on the skin, a grazing view). */
const SEEN_SLACK = 0.002;
/** Radians the frame turns per pixel of a rotate drag. */
const TURN_PER_PX = 0.01;

type State =
  | { kind: 'idle' }
  | { kind: 'dragging'; wisp: WispId; index: number; start: Vec3; axis: Vec3; x: number; y: number; moved: boolean }
  | { kind: 'rotating'; wisp: WispId; axis: Axis; start: FrameRotation; x: number }
  | { kind: 'cut-plane' };

/**
 * Shaping key strands: click a wisp's hair or triangles to select it
 * (shift adds or removes), click a control point to select it, click an
 * arrow of the gizmo to make it the active styling direction, drag a point
 * to move it along the active direction only, hold R and drag to turn the
 * styling frame about the active arrow; drag the selected wisp's cut plane
 * by its handles (CutPlaneTool).
 */
export class StyleTool implements Tool {
  private state: State = { kind: 'idle' };
  private readonly cutPlane: CutPlaneTool;

  constructor(private readonly c: ToolContext) {
    this.cutPlane = new CutPlaneTool(c);
  }

  down(p: PointerInfo): boolean {
    const { state } = this.c;
    const doc = this.c.session.current;
    const wisp = state.wisp ? doc.wisps.find((w) => w.id === state.wisp) : undefined;
    const gizmo = this.c.gizmo();
    if (wisp && state.point !== null && gizmo && this.c.rotating()) {
      this.state = { kind: 'rotating', wisp: wisp.id, axis: state.axis, start: state.rotation(wisp.id), x: p.x };
      return true;
    }
    // A cut plane shows only when asked for, and its centre sits on the key
    // strand: its handles come before the control points they may cover (its
    // arrow reaches clear of them, and a turn of the view parts them).
    if (this.cutPlane.down(p)) {
      this.state = { kind: 'cut-plane' };
      return true;
    }
    // Control points next: arrows seen end-on shrink onto their point.
    if (wisp) {
      const point = this.controlPointAt(p, wisp.keyStrand);
      if (point !== null) {
        state.selectPoint(point);
        if (point > 0) this.startDrag(p, wisp.id, point, doc);
        return true;
      }
    }
    if (wisp && gizmo) {
      const arrow = this.arrowAt(p, gizmo.at, gizmo.axes, gizmo.length);
      if (arrow !== null) {
        state.axis = arrow;
        state.changed();
        this.startDrag(p, wisp.id, state.point!, doc);
        return true;
      }
    }
    const hit = this.wispAt(p, doc);
    if (hit) {
      if (p.shift) state.selectWisps(state.wisps.includes(hit) ? state.wisps.filter((w) => w !== hit) : [...state.wisps, hit]);
      else state.selectWisps([hit]);
      return true;
    }
    return false;
  }

  move(p: PointerInfo): void {
    const s = this.state;
    if (s.kind === 'cut-plane') return this.cutPlane.move(p);
    if (s.kind === 'rotating') {
      this.c.state.rotations.set(s.wisp, rotateFrameAbout(s.start, s.axis, (p.x - s.x) * TURN_PER_PX));
      this.c.state.changed();
      return;
    }
    if (s.kind !== 'dragging') return;
    if (!s.moved) {
      if (Math.hypot(p.x - s.x, p.y - s.y) < 2) return;
      s.moved = true;
      beginEdit(this.c, 'Move control point');
    }
    const project = (q: Vec3): readonly [number, number] => {
      const r = this.c.screen.project(q);
      return [r.x, r.y];
    };
    const wanted = dragAlongAxis(s.start, s.axis, [p.x - s.x, p.y - s.y], project);
    // The point may not enter the head: it stops at the clearance above the skin.
    const position = keepOutsideHead(this.c.head.distance, s.start, wanted, KEY_STRAND_CLEARANCE);
    this.c.session.update((doc) => moveControlPoint(doc, { wispId: s.wisp, index: s.index, position }), [s.wisp]);
  }

  up(): void {
    if (this.state.kind === 'cut-plane') this.cutPlane.up();
    if (this.state.kind === 'dragging' && this.state.moved) {
      endEdit(this.c, true);
    }
    this.state = { kind: 'idle' };
  }

  hover(): void {}

  cancel(): void {
    if (this.state.kind === 'cut-plane') this.cutPlane.cancel();
    if (this.state.kind === 'dragging' && this.state.moved) {
      endEdit(this.c, false);
    }
    if (this.state.kind === 'rotating') {
      this.c.state.rotations.set(this.state.wisp, this.state.start);
      this.c.state.changed();
    }
    this.state = { kind: 'idle' };
  }

  private startDrag(p: PointerInfo, wisp: WispId, index: number, doc: HairStyle): void {
    const gizmo = this.c.gizmo();
    const strand = doc.wisps.find((w) => w.id === wisp)!.keyStrand;
    if (!gizmo || index === 0) return;
    // The arrow is taken at pointer-down and held for the whole drag.
    this.state = { kind: 'dragging', wisp, index, start: strand[index]!, axis: gizmo.axes[this.c.state.axis], x: p.x, y: p.y, moved: false };
  }

  private arrowAt(p: PointerInfo, at: Vec3, axes: readonly [Vec3, Vec3, Vec3], length: number): Axis | null {
    const { screen } = this.c;
    const origin = screen.project(at);
    let best: Axis | null = null;
    let bestDistance = HIT_PX;
    axes.forEach((axis, k) => {
      const tip = screen.project([at[0] + axis[0] * length, at[1] + axis[1] * length, at[2] + axis[2] * length]);
      // The shaft near the point belongs to the control point: only the outer 80 % is the arrow.
      const from = { x: origin.x + (tip.x - origin.x) * 0.2, y: origin.y + (tip.y - origin.y) * 0.2 };
      const d = distanceToSegment(p.x, p.y, from, tip);
      // Within the control point's own disc the point is meant, not an arrow.
      if (Math.hypot(p.x - origin.x, p.y - origin.y) < HIT_PX) return;
      if (d < bestDistance) {
        bestDistance = d;
        best = k as Axis;
      }
    });
    return best;
  }

  /**
   * The control point under the pointer: the nearest on screen within the
   * hit region, the front-most where two coincide; never one the head hides.
   */
  private controlPointAt(p: PointerInfo, strand: readonly Vec3[]): number | null {
    let best: number | null = null;
    let bestScore = Infinity;
    strand.forEach((q, i) => {
      const s = this.c.screen.project(q);
      const d = Math.hypot(s.x - p.x, s.y - p.y);
      if (!s.inFront || d > HIT_PX || !this.seen(q)) return;
      // Whole pixels first, so points drawn on top of each other go to the nearer one.
      const score = Math.round(d) * 1000 + s.depth;
      if (score < bestScore) {
        bestScore = score;
        best = i;
      }
    });
    return best;
  }

  /**
   * A wisp whose key strand passes under the pointer where the head does not
   * hide it, else the wisp whose triangle is there: a click on the hair one
   * sees never picks a strand behind the head.
   */
  private wispAt(p: PointerInfo, doc: HairStyle): WispId | null {
    const { screen } = this.c;
    const near: Array<{ score: number; wisp: WispId; a: Vec3; b: Vec3 }> = [];
    for (const wisp of doc.wisps) {
      const samples = keyStrandSamples(wisp);
      const points = samples.map((q) => screen.project(q));
      for (let i = 1; i < points.length; i++) {
        const d = distanceToSegment(p.x, p.y, points[i - 1]!, points[i]!);
        if (d > HIT_PX) continue;
        // Nearest on screen first, then nearest to the camera.
        near.push({ score: d * 1000 + points[i]!.depth, wisp: wisp.id, a: samples[i - 1]!, b: samples[i]! });
      }
    }
    // Only the few segments near the pointer are looked along for the head in front of them.
    near.sort((x, y) => x.score - y.score);
    const seen = near.find((n) => this.seen(n.a) || this.seen(n.b));
    if (seen) return seen.wisp;
    const { origin, direction } = screen.ray(p.x, p.y);
    const hit = this.c.picker.pick(origin, direction);
    if (!hit) return null;
    const owner = triangleOwners(doc, this.c.head)[hit.triangle]!;
    return owner >= 0 ? doc.wisps[owner]!.id : null;
  }

  /** Whether head-space point q is in sight: no skin between it and the camera (2 mm of slack, for strands resting on the skin). */
  private seen(q: Vec3): boolean {
    const eye = this.c.screen.camera.position;
    const direction = new Vector3(q[0] - eye.x, q[1] - eye.y, q[2] - eye.z);
    const distance = direction.length();
    if (distance === 0) return true;
    const hit = this.c.picker.pick(eye.clone(), direction.divideScalar(distance));
    return !hit || hit.distance >= distance - SEEN_SLACK;
  }
}
