import { BufferAttribute, BufferGeometry, DoubleSide, Group, Line, LineBasicMaterial, LineLoop, Matrix4, Mesh, MeshBasicMaterial, PlaneGeometry, SphereGeometry, Vector3 } from 'three';
import type { CutPlanePatch } from '../model/cutPlane';
import { OVERLAY_ORDER, overlayArrow, overlayMaterial } from './overlayParts';

const PLANE = '#64d2ff';
const TILT = '#ff9f0a';
/** Faint enough that the hair shows through: the plane says where, the hair what it does. */
const FILL_OPACITY = 0.14;
/** px: radius of the handles' discs. */
const HANDLE_PIXELS = 6;

const basis = new Matrix4();
const scratch = new Vector3();

/**
 * A cut plane over the hair: a translucent rectangle with its outline, a
 * move handle at its centre with an arrow toward the side that is cut away
 * (drag either along the arrow), and tilt handles at two edges. Handles keep
 * their size on screen; the rectangle is the wisp's size.
 */
export class CutPlaneOverlay {
  readonly group = new Group();
  private readonly quad: Group = new Group();
  private readonly centre = new Mesh(new SphereGeometry(1, 12, 8), overlayMaterial(new MeshBasicMaterial({ color: PLANE })));
  private readonly tiltMaterial = overlayMaterial(new MeshBasicMaterial({ color: TILT }));
  /** At the middle of the edge along u, and along v. */
  private readonly tilts = [new Mesh(this.centre.geometry, this.tiltMaterial), new Mesh(this.centre.geometry, this.tiltMaterial)] as const;
  private readonly arrow = overlayArrow(PLANE);
  /** From the centre to each tilt handle. */
  private readonly spokes: Line;

  constructor() {
    this.group.name = 'cut plane';
    this.group.visible = false;
    const fill = new Mesh(new PlaneGeometry(2, 2), overlayMaterial(new MeshBasicMaterial({ color: PLANE, opacity: FILL_OPACITY, side: DoubleSide })));
    const outlineGeometry = new BufferGeometry();
    outlineGeometry.setAttribute('position', new BufferAttribute(new Float32Array([-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0]), 3));
    const outline = new LineLoop(outlineGeometry, overlayMaterial(new LineBasicMaterial({ color: PLANE, opacity: 0.75 })));
    fill.renderOrder = OVERLAY_ORDER - 1;
    outline.renderOrder = OVERLAY_ORDER;
    this.quad.add(fill, outline);
    // Edge handle, centre, edge handle: which edges tilt.
    const spokes = new BufferGeometry();
    spokes.setAttribute('position', new BufferAttribute(new Float32Array(9), 3));
    this.spokes = new Line(spokes, overlayMaterial(new LineBasicMaterial({ color: TILT, opacity: 0.8 })));
    this.spokes.renderOrder = OVERLAY_ORDER;
    this.centre.renderOrder = OVERLAY_ORDER + 4;
    for (const tilt of this.tilts) tilt.renderOrder = OVERLAY_ORDER + 3;
    for (const object of [this.quad, this.centre, ...this.tilts, this.arrow, this.spokes]) {
      object.traverse((child) => (child.frustumCulled = false));
      this.group.add(object);
    }
  }

  /** Shows the patch (null hides it). */
  show(patch: CutPlanePatch | null): void {
    this.group.visible = !!patch;
    if (!patch) return;
    const { centre, normal, u, v, halfU, halfV } = patch;
    basis.makeBasis(scratch.set(...u), new Vector3(...v), new Vector3(...normal));
    this.quad.quaternion.setFromRotationMatrix(basis);
    this.quad.position.set(...centre);
    this.quad.scale.set(halfU, halfV, 1);
    this.centre.position.set(...centre);
    this.tilts[0].position.set(centre[0] + u[0] * halfU, centre[1] + u[1] * halfU, centre[2] + u[2] * halfU);
    this.tilts[1].position.set(centre[0] + v[0] * halfV, centre[1] + v[1] * halfV, centre[2] + v[2] * halfV);
    this.arrow.position.set(...centre);
    this.arrow.quaternion.setFromUnitVectors(scratch.set(0, 1, 0), new Vector3(...normal));
    const spokes = this.spokes.geometry.getAttribute('position') as BufferAttribute;
    spokes.setXYZ(0, this.tilts[0].position.x, this.tilts[0].position.y, this.tilts[0].position.z);
    spokes.setXYZ(1, ...centre);
    spokes.setXYZ(2, this.tilts[1].position.x, this.tilts[1].position.y, this.tilts[1].position.z);
    spokes.needsUpdate = true;
  }

  /** Sizes the handles for the camera: `metresPerPixel` at a point, the arrow `arrowPixels` long. */
  fit(metresPerPixel: (at: Vector3) => number, arrowPixels: number): void {
    if (!this.group.visible) return;
    const m = metresPerPixel(this.centre.position);
    this.centre.scale.setScalar(m * HANDLE_PIXELS);
    this.arrow.scale.setScalar(m * arrowPixels);
    for (const tilt of this.tilts) tilt.scale.setScalar(metresPerPixel(tilt.position) * HANDLE_PIXELS);
  }
}
