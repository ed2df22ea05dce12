import { BufferAttribute, BufferGeometry, DoubleSide, Ray, Raycaster, Triangle, Vector2, Vector3, type Camera } from 'three';
import { MeshBVH } from 'three-mesh-bvh';
import type { HeadMesh } from '../geometry/head/HeadMesh';

/** A surface hit: the head's triangle index, the point (head space, m) and its distance from the ray origin (m). */
export interface HeadHit {
  readonly triangle: number;
  readonly point: Vector3;
  readonly distance: number;
}

/** A closest point on the scalp, with the smooth (vertex-interpolated) normal there. */
export interface ScalpPoint {
  readonly point: Vector3;
  readonly normal: Vector3;
  readonly triangle: number;
}

export interface ViewportSize {
  readonly width: number;
  readonly height: number;
}

/** Rays per ring of the pick region, and the rings' radii as fractions of the tolerance. */
const RING_RAYS = 8;
const RINGS = [0.5, 1] as const;

/**
 * Picking and brushing on a head, in head space: the head is drawn
 * untransformed, so a camera's world space is head space.
 *
 * Both BVHs are built `indirect`: three-mesh-bvh then leaves the index buffer
 * alone and reports faceIndex in the mesh's own numbering, which is the
 * numbering styles store (a direct BVH reorders the index in place).
 */
export class ScalpPicker {
  readonly head: HeadMesh;
  private readonly bvh: MeshBVH;
  /** Over the scalp triangles only; its faceIndex k is head.scalpTriangles[k]. */
  private readonly scalpBvh: MeshBVH;
  private readonly raycaster = new Raycaster();
  private readonly ray = new Ray();

  constructor(head: HeadMesh) {
    this.head = head;
    const position = new BufferAttribute(head.positions, 3);
    const whole = new BufferGeometry();
    whole.setAttribute('position', position);
    whole.setIndex(new BufferAttribute(head.indices, 1));
    this.bvh = new MeshBVH(whole, { indirect: true });

    const scalpIndex = new Uint32Array(head.scalpTriangles.length * 3);
    for (let k = 0; k < head.scalpTriangles.length; k++) {
      const t = head.scalpTriangles[k]!;
      scalpIndex[k * 3] = head.indices[t * 3]!;
      scalpIndex[k * 3 + 1] = head.indices[t * 3 + 1]!;
      scalpIndex[k * 3 + 2] = head.indices[t * 3 + 2]!;
    }
    const scalp = new BufferGeometry();
    scalp.setAttribute('position', position);
    scalp.setIndex(new BufferAttribute(scalpIndex, 1));
    this.scalpBvh = new MeshBVH(scalp, { indirect: true });
  }

  /** The front-most head surface along the ray (either side of a triangle counts, so nothing is seen through). */
  pick(origin: Vector3, direction: Vector3): HeadHit | null {
    this.ray.origin.copy(origin);
    this.ray.direction.copy(direction).normalize();
    return this.first(this.ray);
  }

  /**
   * The scalp under the cursor at (ndcX, ndcY). The centre ray wins if its
   * first hit is scalp; otherwise two rings of rays (radius tolerance/2 and
   * tolerance, in pixels) give a few pixels' grace at the hairline, as in the
   * paper. Only each ray's first hit counts, so the scalp behind an ear or
   * the face is never picked through it. Closest ring first, then nearest.
   */
  pickScalp(camera: Camera, ndcX: number, ndcY: number, viewportPx: ViewportSize, tolerancePx = 6): HeadHit | null {
    const centre = this.scalpHitAt(camera, ndcX, ndcY);
    if (centre || tolerancePx <= 0) return centre;
    // One pixel is 2 / width of NDC across and 2 / height up.
    const sx = 2 / viewportPx.width;
    const sy = 2 / viewportPx.height;
    for (const fraction of RINGS) {
      const r = tolerancePx * fraction;
      let best: HeadHit | null = null;
      for (let k = 0; k < RING_RAYS; k++) {
        const a = (2 * Math.PI * k) / RING_RAYS;
        const hit = this.scalpHitAt(camera, ndcX + r * Math.cos(a) * sx, ndcY + r * Math.sin(a) * sy);
        if (hit && (!best || hit.distance < best.distance)) best = hit;
      }
      if (best) return best;
    }
    return null;
  }

  /**
   * Scalp triangles whose centroid is within `radius` of `centre`, grown
   * from `triangle` across shared edges through such triangles only: the
   * brush follows the surface and never reaches the far side of an ear or
   * the head. The seed itself is always in (radius 0 brushes one triangle);
   * a non-scalp seed brushes nothing.
   */
  brush(triangle: number, centre: Vector3, radius: number): number[] {
    const { scalpMask, topology } = this.head;
    if (scalpMask[triangle] !== 1) return [];
    const { adjacency, centroids } = topology;
    const r2 = radius * radius;
    const seen = new Uint8Array(scalpMask.length);
    const found: number[] = [triangle];
    seen[triangle] = 1;
    for (let i = 0; i < found.length; i++) {
      const t = found[i]!;
      for (let e = 0; e < 3; e++) {
        const u = adjacency[t * 3 + e]!;
        if (u < 0 || seen[u] || scalpMask[u] !== 1) continue;
        seen[u] = 1;
        const dx = centroids[u * 3]! - centre.x;
        const dy = centroids[u * 3 + 1]! - centre.y;
        const dz = centroids[u * 3 + 2]! - centre.z;
        if (dx * dx + dy * dy + dz * dz <= r2) found.push(u);
      }
    }
    return found.sort((a, b) => a - b);
  }

  /** The closest point to p on the scalp alone (not the face or ears), with the interpolated vertex normal there. */
  closestScalpPoint(p: Vector3): ScalpPoint {
    const hit = this.scalpBvh.closestPointToPoint(p);
    if (!hit) throw new Error('the head has no scalp triangles');
    const triangle = this.head.scalpTriangles[hit.faceIndex]!;
    return { point: hit.point.clone(), normal: this.normalAt(triangle, hit.point), triangle };
  }

  /** Vertex normals blended by the barycentric coordinates of `point` in `triangle`, normalised. */
  private normalAt(triangle: number, point: Vector3): Vector3 {
    const { indices, positions, normals } = this.head;
    const corner = (k: number, from: Float32Array): Vector3 => {
      const v = indices[triangle * 3 + k]! * 3;
      return new Vector3(from[v]!, from[v + 1]!, from[v + 2]!);
    };
    const weights = new Vector3();
    const found = Triangle.getBarycoord(point, corner(0, positions), corner(1, positions), corner(2, positions), weights);
    // A degenerate triangle has no barycentric coordinates: weigh its corners equally.
    if (!found) weights.set(1 / 3, 1 / 3, 1 / 3);
    const normal = corner(0, normals).multiplyScalar(weights.x);
    normal.addScaledVector(corner(1, normals), weights.y).addScaledVector(corner(2, normals), weights.z);
    return normal.normalize();
  }

  /** First hit of the camera ray through an NDC point, if that hit is on the scalp. */
  private scalpHitAt(camera: Camera, ndcX: number, ndcY: number): HeadHit | null {
    this.raycaster.setFromCamera(new Vector2(ndcX, ndcY), camera);
    const hit = this.first(this.raycaster.ray);
    return hit && this.head.scalpMask[hit.triangle] === 1 ? hit : null;
  }

  private first(ray: Ray): HeadHit | null {
    const hit = this.bvh.raycastFirst(ray, DoubleSide);
    if (!hit || hit.faceIndex == null) return null;
    return { triangle: hit.faceIndex, point: hit.point.clone(), distance: hit.distance };
  }
}
