import fc from 'fast-check';
import { Matrix4, PerspectiveCamera } from 'three';
import { describe, expect, it } from 'vitest';
import { centripetalCatmullRom } from '../../src/geometry/spline/catmullRom';
import { sampleByArcLength } from '../../src/geometry/spline/sampleByArcLength';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import { hairDepthUnder } from '../../src/editor/hairUnderPointer';
import type { Wisp } from '../../src/model/HairStyle';
import { wispSpread } from '../../src/model/ops/brushes/brushReach';
import { PRESETS } from '../../src/model/presets/presetStyles';
import { runs } from '../fuzzSettings';

const head = buildMannequinHead();
const style = PRESETS['bob-fringe'].build(head);

/** Every sample of every key strand projected, none passed over: what hairDepthUnder must find. */
function everySample(camera: PerspectiveCamera, width: number, height: number, wisps: readonly Wisp[], x: number, y: number, reach: (depth: number) => number, spread: (wisp: Wisp) => number): number | null {
  camera.updateMatrixWorld();
  const m = new Matrix4().multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse).elements;
  const focal = height / 2 / Math.tan((camera.fov * Math.PI) / 360);
  let best: number | null = null;
  for (const wisp of wisps) {
    const s = sampleByArcLength(centripetalCatmullRom(wisp.keyStrand.flat()), 24).positions;
    const around = spread(wisp) * focal;
    for (let i = 0; i < s.length; i += 3) {
      const [px, py, pz] = [s[i]!, s[i + 1]!, s[i + 2]!];
      const w = m[3]! * px + m[7]! * py + m[11]! * pz + m[15]!;
      if (w <= 0) continue;
      const sx = ((m[0]! * px + m[4]! * py + m[8]! * pz + m[12]!) / w + 1) * 0.5 * width;
      const sy = (1 - (m[1]! * px + m[5]! * py + m[9]! * pz + m[13]!) / w) * 0.5 * height;
      const depth = Math.hypot(px - camera.position.x, py - camera.position.y, pz - camera.position.z);
      const r = reach(depth) + around / depth;
      if ((sx - x) ** 2 + (sy - y) ** 2 > r * r) continue;
      if (best === null || depth < best) best = depth;
    }
  }
  return best;
}

describe('hairDepthUnder', () => {
  it('finds the nearest hair under the ring that projecting every sample finds, though it passes over wisps far from the pointer', () => {
    const spread = (wisp: Wisp) => wispSpread(wisp.triangles, head.topology.centroids);
    let found = 0;
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 2 * Math.PI, noNaN: true }),
        fc.double({ min: -0.6, max: 1.2, noNaN: true }),
        fc.double({ min: 0.25, max: 0.8, noNaN: true }),
        fc.tuple(fc.double({ min: 0.2, max: 0.8, noNaN: true }), fc.double({ min: 0.2, max: 0.8, noNaN: true })),
        fc.oneof(fc.double({ min: 2, max: 120, noNaN: true }).map((px) => ({ px })), fc.double({ min: 0.002, max: 0.05, noNaN: true }).map((m) => ({ m }))),
        fc.double({ min: 0.6, max: 2, noNaN: true }),
        (azimuth, elevation, distance, [u, v], radius, aspect) => {
          const height = 300;
          const width = Math.round(height * aspect);
          const camera = new PerspectiveCamera(40, width / height, 0.01, 10);
          camera.position.set(distance * Math.cos(elevation) * Math.sin(azimuth), 0.1 + distance * Math.sin(elevation), distance * Math.cos(elevation) * Math.cos(azimuth));
          camera.lookAt(0, 0.1, 0);
          camera.updateMatrixWorld();
          const focal = height / 2 / Math.tan((camera.fov * Math.PI) / 360);
          const reach = 'px' in radius ? () => radius.px : (depth: number) => (radius.m * focal) / depth;
          const [x, y] = [u * width, v * height];
          const expected = everySample(camera, width, height, style.wisps, x, y, reach, spread);
          if (expected !== null) found++;
          expect(hairDepthUnder(camera, width, height, style.wisps, x, y, reach, spread)).toBe(expected);
        },
      ),
      { numRuns: runs(300) },
    );
    // Both kinds of answer came up: hair under the ring, and none.
    expect(found).toBeGreaterThan(30);
    expect(found).toBeLessThan(runs(300));
  });
});
