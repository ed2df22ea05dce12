import type { HeadMesh } from '../../geometry/head/HeadMesh';
import { DEFAULT_HAIR, emptyStyle, type HairStyle, type Vec3, type WispParams } from '../HairStyle';
import { anchor, keyStrandAlong, ramp, wispsOf } from './presetWisps';
import { traceStrandPath } from './traceStrandPath';

/** Where the bob's hair radiates from: the crown. */
const CROWN: Vec3 = [0, 0.11, -0.02];
/** Height of the fringe's straight edge, metres: above the brow ridge (y ≈ 0.037). */
export const FRINGE_Y = 0.058;
/** Height of the bob's hem, metres: the chin is at y ≈ −0.095. */
export const BOB_HEM_Y = -0.085;
/** Half-angle of the fringe's sector seen from above, around the crown (radians from straight ahead). */
const FRINGE_ANGLE = 0.72;

/** True for roots in front of the crown, within the fringe's sector: their hair is combed forward into the fringe. */
export function inFringe(root: Vec3): boolean {
  return root[2] > CROWN[2] && Math.atan2(Math.abs(root[0]), root[2] - CROWN[2]) < FRINGE_ANGLE;
}

/**
 * Bob with a fringe: hair radiating from the crown and falling to a hem at
 * the chin all around, with the front of the top combed forward over the
 * forehead into a straight fringe above the eyebrows.
 */
export function bobFringe(head: HeadMesh): HairStyle {
  const params: WispParams = { maxOffset: 0.002, offsetGrowth: 1, lengthVariation: 0.03, distribution: 'linear-offset' };
  const wisps = wispsOf(
    head,
    200,
    (triangle) => {
      const { root, normal } = anchor(head, triangle);
      if (inFringe(root)) {
        const path = traceStrandPath(head.distance, root, normal, {
          length: 0.22,
          lift: 0.007,
          hemY: FRINGE_Y,
          comb: (p) => [(0.45 * p[0]) / 0.05, -0.3, 1],
        });
        return keyStrandAlong(head, path, 0.025, 7, 0.02);
      }
      // Radially out from the crown, but never forward: the hair beside the fringe falls beside the face.
      const path = traceStrandPath(head.distance, root, normal, {
        length: 0.32,
        lift: 0.009,
        hemY: BOB_HEM_Y,
        comb: (p) => {
          const x = p[0] - CROWN[0];
          const z = Math.min(p[2] - CROWN[2], -0.2 * Math.abs(x));
          const l = Math.hypot(x, z) || 1;
          return [x / l, -1.2, z / l];
        },
      });
      return keyStrandAlong(head, path, 0.03, 7, 0.02);
    },
    params,
    [
      { type: 'clump', amount: 0.3, variation: 0.3, profile: [[0, 0], [1, 1]] },
      { type: 'frizz', amplitude: 0.0008, frequency: 5, fraction: 0.1, profile: [[0, 0], [1, 1]] },
    ],
  );
  return { ...emptyStyle(head, 'Bob with a fringe'), hair: { ...DEFAULT_HAIR, colour: '#1c1511', pointsPerStrand: 24 }, wisps };
}
