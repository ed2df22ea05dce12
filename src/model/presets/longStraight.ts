import type { HeadMesh } from '../../geometry/head/HeadMesh';
import { DEFAULT_HAIR, emptyStyle, type HairStyle, type WispParams } from '../HairStyle';
import { anchor, keyStrandAlong, ramp, wispsOf } from './presetWisps';
import { traceStrandPath } from './traceStrandPath';

/**
 * Long straight: parted in the middle, combed smooth over the head and
 * falling straight past the shoulders to a blunt hem; the hair in front of
 * the ears hangs beside the face, the rest down the back.
 */
export function longStraight(head: HeadMesh): HairStyle {
  const params: WispParams = { maxOffset: 0.0015, offsetGrowth: 0.6, lengthVariation: 0.03, distribution: 'linear-offset' };
  const wisps = wispsOf(
    head,
    200,
    (triangle) => {
      const { root, normal } = anchor(head, triangle);
      const side = root[0] >= 0 ? 1 : -1;
      const back = 0.15 + 1.6 * ramp(root[2], -0.02, 0.07);
      const path = traceStrandPath(head.distance, root, normal, {
        length: 0.6,
        lift: 0.005,
        hemY: -0.34,
        // Away from the part on top of the head; behind the crown both sides close over the midline.
        comb: (p) => [side * ((0.3 + 1.1 * ramp(p[1], 0.01, 0.09)) * ramp(p[2], -0.07, -0.02) - 0.08), -1, -back],
      });
      return keyStrandAlong(head, path, 0.05, 8, 0.03);
    },
    params,
    [
      { type: 'clump', amount: 0.5, variation: 0.3, profile: [[0, 0], [0.5, 0.4], [1, 1]] },
      { type: 'frizz', amplitude: 0.0012, frequency: 6, fraction: 0.12, profile: [[0, 0], [1, 1]] },
    ],
  );
  return { ...emptyStyle(head, 'Long straight'), hair: { ...DEFAULT_HAIR, colour: '#b08850', pointsPerStrand: 32 }, wisps };
}
