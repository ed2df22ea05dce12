import { PerspectiveCamera, Raycaster, Vector2, Vector3 } from 'three';
import { beforeAll, describe, expect, it } from 'vitest';
import { distanceAt } from '../../src/geometry/head/DistanceGrid';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import { ScalpPicker } from '../../src/editor/ScalpPicker';

let head: HeadMesh;
let picker: ScalpPicker;
/** The crown: the first hit of a ray straight down onto the top of the head. */
let crown: { triangle: number; point: Vector3 };
beforeAll(() => {
  head = buildMannequinHead();
  picker = new ScalpPicker(head);
  const hit = picker.pick(new Vector3(0, 0.5, -0.01), new Vector3(0, -1, 0))!;
  crown = { triangle: hit.triangle, point: hit.point };
});

const VIEWPORT = { width: 800, height: 600 };

function cameraAt(position: Vector3, target: Vector3): PerspectiveCamera {
  const camera = new PerspectiveCamera(30, VIEWPORT.width / VIEWPORT.height, 0.01, 10);
  camera.position.copy(position);
  camera.lookAt(target);
  camera.updateMatrixWorld();
  return camera;
}

/** The first hit of the camera ray through an NDC point, scalp or not. */
function firstHit(camera: PerspectiveCamera, x: number, y: number) {
  const raycaster = new Raycaster();
  raycaster.setFromCamera(new Vector2(x, y), camera);
  return picker.pick(raycaster.ray.origin, raycaster.ray.direction);
}

const centroid = (t: number): Vector3 =>
  new Vector3(head.topology.centroids[t * 3]!, head.topology.centroids[t * 3 + 1]!, head.topology.centroids[t * 3 + 2]!);

describe('pick', () => {
  it('leaves the head mesh as it was (the BVH must not reorder its triangles)', () => {
    const indices = head.indices.slice();
    const positions = head.positions.slice();
    new ScalpPicker(head);
    expect(head.indices).toEqual(indices);
    expect(head.positions).toEqual(positions);
  });

  it('hits the scalp on the forehead, above the hairline', () => {
    const hit = picker.pick(new Vector3(0, 0.09, 0.5), new Vector3(0, 0, -1))!;
    expect(hit).not.toBeNull();
    expect(head.scalpMask[hit.triangle]).toBe(1);
    expect(hit.point.z).toBeGreaterThan(0.05);
    expect(hit.distance).toBeCloseTo(0.5 - hit.point.z, 9);
  });

  it('returns the face at the nose, not the scalp behind it', () => {
    // The same line from behind meets scalp first: only occlusion makes the nose ray a face hit.
    const back = picker.pick(new Vector3(0, -0.02, -0.5), new Vector3(0, 0, 1))!;
    expect(head.scalpMask[back.triangle]).toBe(1);
    const hit = picker.pick(new Vector3(0, -0.02, 0.5), new Vector3(0, 0, -2))!;
    expect(head.scalpMask[hit.triangle]).toBe(0);
    expect(hit.point.z).toBeGreaterThan(0.1);
  });

  it('misses beside the head', () => {
    expect(picker.pick(new Vector3(0.5, 0, 0), new Vector3(0, 0, -1))).toBeNull();
  });
});

describe('pickScalp', () => {
  it('returns nothing at the nose with a small tolerance', () => {
    const camera = cameraAt(new Vector3(0, -0.02, 0.5), new Vector3(0, -0.02, 0));
    expect(head.scalpMask[firstHit(camera, 0, 0)!.triangle]).toBe(0);
    expect(picker.pickScalp(camera, 0, 0, VIEWPORT, 2)).toBeNull();
  });

  it('takes the centre ray on the scalp', () => {
    const camera = cameraAt(new Vector3(0, 0.09, 0.5), new Vector3(0, 0.09, 0));
    const hit = picker.pickScalp(camera, 0, 0, VIEWPORT)!;
    expect(hit.triangle).toBe(firstHit(camera, 0, 0)!.triangle);
  });

  it('gives a few pixels of grace below the hairline, nearest ring first', () => {
    const camera = cameraAt(new Vector3(0, 0.077, 0.4), new Vector3(0, 0.077, 0));
    const onScalp = (y: number): boolean => picker.pickScalp(camera, 0, y, VIEWPORT, 0) !== null;
    // Bisect the hairline along the screen's centre column: face below, scalp above.
    let lo = -0.3;
    let hi = 0.3;
    expect(onScalp(lo)).toBe(false);
    expect(onScalp(hi)).toBe(true);
    for (let k = 0; k < 40; k++) {
      const mid = (lo + hi) / 2;
      if (onScalp(mid)) hi = mid;
      else lo = mid;
    }
    const pixelY = 2 / VIEWPORT.height;
    const pixelsFrom = (hit: { point: Vector3 }, y: number): number => {
      const ndc = hit.point.clone().project(camera);
      return Math.hypot((ndc.x * VIEWPORT.width) / 2, ((ndc.y - y) * VIEWPORT.height) / 2);
    };
    for (const [below, ring] of [
      [2, 3],
      [4.5, 6],
    ] as const) {
      const y = lo - below * pixelY;
      expect(picker.pickScalp(camera, 0, y, VIEWPORT, 0)).toBeNull();
      const hit = picker.pickScalp(camera, 0, y, VIEWPORT, 6)!;
      expect(hit).not.toBeNull();
      expect(head.scalpMask[hit.triangle]).toBe(1);
      expect(pixelsFrom(hit, y)).toBeLessThanOrEqual(ring + 0.05);
    }
  });

  it('never returns scalp hidden behind the ear', () => {
    // Looking at the right ear (x > 0) from the side; the ear is not scalp on the mannequin.
    const camera = cameraAt(new Vector3(0.4, 0, -0.014), new Vector3(0, 0, -0.014));
    let earRays = 0;
    let graceHits = 0;
    for (let x = -0.6; x <= 0.6; x += 0.05) {
      for (let y = -0.6; y <= 0.6; y += 0.05) {
        const first = firstHit(camera, x, y);
        const hit = picker.pickScalp(camera, x, y, VIEWPORT, 6);
        if (first && head.scalpMask[first.triangle] === 0) {
          earRays++;
          expect(picker.pickScalp(camera, x, y, VIEWPORT, 0)).toBeNull();
          if (hit) graceHits++;
        }
        if (!hit) continue;
        expect(head.scalpMask[hit.triangle]).toBe(1);
        expect(hit.point.x).toBeGreaterThan(0);
        // Nothing lies between the camera and the returned point.
        const direct = picker.pick(camera.position, hit.point.clone().sub(camera.position))!;
        expect(direct.distance).toBeCloseTo(hit.point.distanceTo(camera.position), 6);
      }
    }
    expect(earRays).toBeGreaterThan(20);
    expect(graceHits).toBeGreaterThan(0);
  });
});

describe('brush', () => {
  it('with radius 0 is just the triangle', () => {
    expect(picker.brush(crown.triangle, crown.point, 0)).toEqual([crown.triangle]);
  });

  it('brushes nothing from a face triangle', () => {
    const nose = picker.pick(new Vector3(0, -0.02, 0.5), new Vector3(0, 0, -1))!;
    expect(picker.brush(nose.triangle, nose.point, 0.02)).toEqual([]);
  });

  it('of 2 cm is connected scalp within 2 cm, holding all scalp within 1 cm', () => {
    const brushed = picker.brush(crown.triangle, crown.point, 0.02);
    expect(brushed.length).toBeGreaterThan(50);
    for (let i = 1; i < brushed.length; i++) expect(brushed[i]!).toBeGreaterThan(brushed[i - 1]!);
    const inBrush = new Set(brushed);
    for (const t of brushed) {
      expect(head.scalpMask[t]).toBe(1);
      expect(centroid(t).distanceTo(crown.point)).toBeLessThanOrEqual(0.02);
    }
    // Connected: a walk over shared edges inside the brush reaches every triangle of it.
    const reached = new Set([crown.triangle]);
    const queue = [crown.triangle];
    while (queue.length) {
      const t = queue.pop()!;
      for (let e = 0; e < 3; e++) {
        const u = head.topology.adjacency[t * 3 + e]!;
        if (inBrush.has(u) && !reached.has(u)) {
          reached.add(u);
          queue.push(u);
        }
      }
    }
    expect(reached.size).toBe(brushed.length);
    // The crown is smooth and convex: the scalp within 1 cm of it is one patch, all reachable.
    let near = 0;
    for (const t of head.scalpTriangles) {
      if (centroid(t).distanceTo(crown.point) > 0.01) continue;
      near++;
      expect(inBrush.has(t)).toBe(true);
    }
    expect(near).toBeGreaterThan(10);
  });
});

describe('closestScalpPoint', () => {
  it('3 cm above the crown is the crown, with its normal pointing up', () => {
    const above = crown.point.clone().add(new Vector3(0, 0.03, 0));
    const closest = picker.closestScalpPoint(above);
    expect(head.scalpMask[closest.triangle]).toBe(1);
    expect(closest.point.distanceTo(above)).toBeCloseTo(0.03, 3);
    expect(Math.abs(distanceAt(head.distance, closest.point.x, closest.point.y, closest.point.z))).toBeLessThan(0.001);
    expect(closest.normal.length()).toBeCloseTo(1, 9);
    expect(closest.normal.y).toBeGreaterThan(0.95);
  });

  it('ignores the face: in front of the nose it finds the hairline, not the nose', () => {
    const p = new Vector3(0, -0.02, 0.14);
    const closest = picker.closestScalpPoint(p);
    expect(head.scalpMask[closest.triangle]).toBe(1);
    expect(closest.point.y).toBeGreaterThan(0);
    expect(closest.point.distanceTo(p)).toBeGreaterThan(0.05);
    expect(closest.normal.length()).toBeCloseTo(1, 9);
  });
});
