import type { HeadMesh } from '../../geometry/head/HeadMesh';
import { DEFAULT_HAIR, emptyStyle, type HairStyle, type WispParams } from '../HairStyle';
import { anchor, KEY_STRAND_CLEARANCE, keepSplineOutOfHead, ramp, wispsOf } from './presetWisps';
import { controlPointsAlong, traceStrandPath } from './traceStrandPath';

/**
 * Short crop: a few centimetres of hair lying close to the head, combed
 * back over the top, back and a little up along the sides, and down over
 * the back of the head to the nape; longest on top, shortest at the nape
 * and above the ears.
 */
export function shortCrop(head: HeadMesh): HairStyle {
  const params: WispParams = { maxOffset: 0.0015, offsetGrowth: 0.8, lengthVariation: 0.25, distribution: 'linear-offset' };
  const wisps = wispsOf(
    head,
    240,
    (triangle) => {
      const { root, normal } = anchor(head, triangle);
      const top = ramp(root[1], 0.0, 0.09);
      const path = traceStrandPath(head.distance, root, normal, {
        length: 0.018 + 0.022 * top,
        lift: 0.0025,
        stiffness: 110,
        hang: false,
        comb: (p) => {
          // Behind the crown the back comb turns down the back of the head (the skin there faces backward).
          const behind = ramp(-p[2], 0.01, 0.07);
          return [-1.4 * p[0], 0.3 * (1 - behind) - 1.5 * behind, -1];
        },
      });
      return keepSplineOutOfHead(head, controlPointsAlong(path, 5), KEY_STRAND_CLEARANCE);
    },
    params,
  );
  return { ...emptyStyle(head, 'Short crop'), hair: { ...DEFAULT_HAIR, colour: '#3a2b22', pointsPerStrand: 12 }, wisps };
}
