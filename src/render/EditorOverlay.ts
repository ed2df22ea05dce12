import {
  BufferAttribute,
  BufferGeometry,
  Color,
  Group,
  Line,
  LineBasicMaterial,
  LineLoop,
  Mesh,
  MeshBasicMaterial,
  SphereGeometry,
  Vector3,
  type Camera,
} from 'three';
import { centripetalCatmullRom, curveEnd, evaluateCurve } from '../geometry/spline/catmullRom';
import type { CutPlanePatch } from '../model/cutPlane';
import type { Vec3 } from '../model/HairStyle';
import { CutPlaneOverlay } from './CutPlaneOverlay';
import { behindHeadMaterial, inSightMaterial, OVERLAY_ORDER, overlayArrow, overlayMaterial } from './overlayParts';
import { SCREEN_ONLY } from './Viewport';

const scratch = new Vector3();

const ORDER = OVERLAY_ORDER;
const CURVE_SAMPLES = 48;
const ACTIVE = new Color('#ff3b30');
const INACTIVE = new Color('#ffd60a');
const POINT = new Color('#9fd3ff');
const POINT_SELECTED = new Color('#ffffff');
const CURVE = new Color('#e8f1ff');
const CURVE_OTHER = new Color('#8aa0b8');

const arrow = (): Group => overlayArrow(INACTIVE);

/** A handle's faint twin: drawn first, under the bright part where both show. */
function behindHead<T extends Line | Mesh>(twin: T): T {
  twin.renderOrder = ORDER - 1;
  twin.frustumCulled = false;
  return twin;
}

/**
 * What the editor shows over the head: the selected wisps' key strands, the
 * control points of the first, the styling-direction gizmo at the selected
 * control point (active arrow red, the others yellow), the selected wisp's
 * cut plane and the brush ring.
 * Sizes follow the camera distance so handles keep their size on screen.
 */
export class EditorOverlay {
  readonly group = new Group();
  private readonly curves: Line[] = [];
  private readonly points: Mesh[] = [];
  private readonly arrows: Group[] = [arrow(), arrow(), arrow()];
  private readonly gizmo = new Group();
  private readonly brush: LineLoop;
  private readonly pointGeometry = new SphereGeometry(1, 12, 8);
  private gizmoAt: Vector3 | null = null;
  private readonly cutPlane = new CutPlaneOverlay();

  /** `heightPx`: the view's height in CSS pixels now (handles are sized in screen pixels). */
  constructor(
    private readonly camera: Camera & { fov?: number },
    private readonly heightPx: () => number,
  ) {
    this.group.name = 'editor overlay';
    this.group.userData[SCREEN_ONLY] = true; // handles, not part of the picture: exports leave them out
    this.gizmo.add(...this.arrows);
    this.gizmo.visible = false;
    const ring = new Float32Array(64 * 3);
    for (let i = 0; i < 64; i++) {
      const a = (i / 64) * Math.PI * 2;
      ring.set([Math.cos(a), Math.sin(a), 0], i * 3);
    }
    const ringGeometry = new BufferGeometry();
    ringGeometry.setAttribute('position', new BufferAttribute(ring, 3));
    this.brush = new LineLoop(ringGeometry, overlayMaterial(new LineBasicMaterial({ color: '#ffffff', opacity: 0.8 })));
    this.brush.renderOrder = ORDER;
    this.brush.visible = false;
    this.group.add(this.gizmo, this.brush, this.cutPlane.group);
  }

  /** The selected wisp's cut plane, with its move and tilt handles (null hides it). */
  showCutPlane(patch: CutPlanePatch | null): void {
    this.cutPlane.show(patch);
  }

  /**
   * Key strands to draw; the first with its control points, `selected`
   * highlighted. Each is drawn bright where it is in sight and faint where
   * the head hides it (a twin sharing its geometry), so strands behind the
   * head never lie across the face.
   */
  showKeyStrands(strands: readonly (readonly Vec3[])[], selected: number | null): void {
    while (this.curves.length < strands.length) {
      const geometry = new BufferGeometry();
      const line = new Line(geometry, inSightMaterial(new LineBasicMaterial({ color: CURVE })));
      line.renderOrder = ORDER;
      line.frustumCulled = false;
      line.add(behindHead(new Line(geometry, behindHeadMaterial(new LineBasicMaterial({ color: CURVE })))));
      this.curves.push(line);
      this.group.add(line);
    }
    this.curves.forEach((line, i) => {
      const strand = strands[i];
      line.visible = !!strand;
      if (!strand) return;
      // Documents are immutable: the same key strand array is the same curve, so a drag resamples only the strand it moves.
      if (line.userData.strand !== strand) {
        line.geometry.setAttribute('position', new BufferAttribute(sampleCurve(strand), 3));
        line.userData.strand = strand;
      }
      for (const part of [line, line.children[0] as Line]) (part.material as LineBasicMaterial).color.copy(i === 0 ? CURVE : CURVE_OTHER);
    });
    const first = strands[0] ?? [];
    while (this.points.length < first.length) {
      const m = new Mesh(this.pointGeometry, inSightMaterial(new MeshBasicMaterial({ color: POINT })));
      m.renderOrder = ORDER + 1;
      m.frustumCulled = false;
      m.add(behindHead(new Mesh(this.pointGeometry, behindHeadMaterial(new MeshBasicMaterial({ color: POINT })))));
      this.points.push(m);
      this.group.add(m);
    }
    this.points.forEach((m, i) => {
      const p = first[i];
      m.visible = !!p;
      if (!p) return;
      m.position.set(p[0], p[1], p[2]);
      for (const part of [m, m.children[0] as Mesh]) (part.material as MeshBasicMaterial).color.copy(i === selected ? POINT_SELECTED : POINT);
    });
  }

  /** The gizmo's three arrows at `at` (null hides it); arrow `active` red. */
  showGizmo(at: Vec3 | null, axes: readonly [Vec3, Vec3, Vec3] | null, active: number): void {
    this.gizmo.visible = !!at && !!axes;
    if (!at || !axes) {
      this.gizmoAt = null;
      return;
    }
    this.gizmoAt = new Vector3(...at);
    this.gizmo.position.copy(this.gizmoAt);
    const up = new Vector3(0, 1, 0);
    this.arrows.forEach((a, k) => {
      a.quaternion.setFromUnitVectors(up, new Vector3(...axes[k]!));
      for (const child of a.children) ((child as Mesh).material as MeshBasicMaterial).color.copy(k === active ? ACTIVE : INACTIVE);
    });
  }

  /** The brush ring at a scalp point, facing along `normal` (null hides it). */
  showBrush(at: Vec3 | null, normal: Vec3 | null, radius: number): void {
    this.brush.visible = !!at && !!normal;
    if (!at || !normal) return;
    this.brush.position.set(...at);
    this.brush.quaternion.setFromUnitVectors(new Vector3(0, 0, 1), new Vector3(...normal));
    this.brush.scale.setScalar(radius);
  }

  /** Metres per screen pixel at the gizmo, so arrows can be measured in pixels. */
  static metresPerPixel(camera: Camera & { fov?: number }, at: Vector3, heightPx: number): number {
    const distance = camera.position.distanceTo(at);
    const fov = ((camera.fov ?? 30) * Math.PI) / 180;
    return (2 * distance * Math.tan(fov / 2)) / heightPx;
  }

  /** m: the length of the gizmo's arrows at a point, seen from the camera as it is now. */
  gizmoLength(at: Vec3): number {
    scratch.set(at[0], at[1], at[2]);
    return EditorOverlay.metresPerPixel(this.camera, scratch, this.heightPx()) * GIZMO_PIXELS;
  }

  /** Sizes handles for the camera before a frame: arrows ~70 px long, points ~5 px in radius. */
  fitToCamera(): void {
    const height = this.heightPx();
    for (const m of this.points) {
      if (m.visible) m.scale.setScalar(EditorOverlay.metresPerPixel(this.camera, m.position, height) * 5);
    }
    if (this.gizmoAt) this.gizmo.scale.setScalar(EditorOverlay.metresPerPixel(this.camera, this.gizmoAt, height) * GIZMO_PIXELS);
    this.cutPlane.fit((at) => EditorOverlay.metresPerPixel(this.camera, at, height), GIZMO_PIXELS);
  }
}

/** Screen length of a gizmo arrow, px. */
export const GIZMO_PIXELS = 70;

function sampleCurve(strand: readonly Vec3[]): Float32Array {
  const out = new Float32Array(CURVE_SAMPLES * 3);
  if (strand.length < 2) return out;
  const curve = centripetalCatmullRom(strand.flat());
  const end = curveEnd(curve);
  const p = new Float64Array(3);
  for (let i = 0; i < CURVE_SAMPLES; i++) {
    evaluateCurve(curve, (i / (CURVE_SAMPLES - 1)) * end, p);
    out.set(p, i * 3);
  }
  return out;
}
