import { anchorNormal } from '../../model/scalpAnchor';
import type { Vec3 } from '../../model/HairStyle';
import type { HeadHit } from '../ScalpPicker';
import type { PointerInfo } from '../ScreenSpace';
import { beginEdit, endEdit, type Tool, type ToolContext } from './Tool';

/** Where a brush is on the head: the point under the pointer, its triangle and normal, and the scalp triangles it covers. */
export interface BrushHit {
  /** Head space, m. */
  readonly at: Vec3;
  /** Unit normal of the skin there (the ring lies flat on it). */
  readonly normal: Vec3;
  readonly triangle: number;
  /** Scalp triangles within the radius, walked across the surface from `triangle` (empty for a head brush off the scalp). */
  readonly triangles: readonly number[];
}

/**
 * What one kind of brush does. The life cycle around it — the ring under
 * the pointer, hit-testing, spacing between dabs, one undo step per stroke,
 * Escape undoing the stroke — is BrushTool's, written once for every brush.
 */
export interface BrushAction<S> {
  /** The undo step a stroke makes, or null for a brush that does not edit the document (selection, scalp paint). */
  readonly label: string | null;
  /** Where it lands: the scalp (hair brushes), or anywhere on the head (painting where the scalp is). */
  readonly target: 'scalp' | 'head';
  /** Metres the pointer travels on the head between dabs (0: every move dabs). */
  readonly spacing: number;
  /** The radius now, m. */
  radius(): number;
  /** A stroke starts at `hit`: its state, or null to leave the gesture to the camera. */
  start(hit: BrushHit, p: PointerInfo): S | null;
  /** One dab; `previous` is the dab before it in this stroke (null for the first, right after start). */
  dab(stroke: S, hit: BrushHit, previous: BrushHit | null): void;
}

/** A stroke tool made of a brush action: Comb, Scalp selection, Density, scalp paint and the brushes to come. */
export class BrushTool<S> implements Tool {
  private stroke: { state: S; last: BrushHit } | null = null;

  constructor(
    private readonly c: ToolContext,
    private readonly action: BrushAction<S>,
  ) {}

  down(p: PointerInfo): boolean {
    const hit = this.locate(p);
    if (!hit) return false;
    const state = this.action.start(hit, p);
    if (state === null) return false;
    this.stroke = { state, last: hit };
    if (this.action.label !== null) beginEdit(this.c, this.action.label);
    this.action.dab(state, hit, null);
    this.showRing(hit);
    return true;
  }

  move(p: PointerInfo): void {
    const hit = this.locate(p);
    this.showRing(hit);
    const stroke = this.stroke;
    if (!stroke || !hit) return;
    const [x, y, z] = stroke.last.at;
    if (this.action.spacing > 0 && Math.hypot(hit.at[0] - x, hit.at[1] - y, hit.at[2] - z) < this.action.spacing) return;
    const previous = stroke.last;
    stroke.last = hit;
    this.action.dab(stroke.state, hit, previous);
  }

  up(): void {
    this.end(true);
  }

  hover(p: PointerInfo | null): void {
    this.showRing(p ? this.locate(p) : null);
  }

  cancel(): void {
    this.end(false);
  }

  private end(keep: boolean): void {
    if (!this.stroke) return;
    this.stroke = null;
    if (this.action.label !== null) endEdit(this.c, keep);
  }

  private showRing(hit: BrushHit | null): void {
    this.c.showBrush(hit?.at ?? null, hit?.normal ?? null, this.action.radius());
  }

  /** The brush under the pointer, or null off its target. */
  private locate(p: PointerInfo): BrushHit | null {
    const { c } = this;
    let hit: HeadHit | null;
    if (this.action.target === 'head') {
      const ray = c.screen.ray(p.x, p.y);
      hit = c.picker.pick(ray.origin, ray.direction);
    } else {
      const ndc = c.screen.ndc(p.x, p.y);
      hit = c.picker.pickScalp(c.screen.camera, ndc.x, ndc.y, { width: c.screen.width, height: c.screen.height });
    }
    if (!hit) return null;
    return {
      at: [hit.point.x, hit.point.y, hit.point.z],
      normal: anchorNormal(c.head, hit.triangle),
      triangle: hit.triangle,
      triangles: c.picker.brush(hit.triangle, hit.point, this.action.radius()),
    };
  }
}

/** `triangles` and, in symmetry mode on a head with a mirror map, their mirror images. */
export function withMirrorTwins(c: ToolContext, triangles: readonly number[]): number[] {
  if (!c.state.symmetry) return [...triangles];
  const out = new Set(triangles);
  for (const t of triangles) {
    const twin = c.head.mirror[t]!;
    if (twin >= 0) out.add(twin);
  }
  return [...out];
}
