import type { HeadMesh } from '../../geometry/head/HeadMesh';
import { hash32, Random } from '../../geometry/random';
import { DEFAULT_HAIR, emptyStyle, type HairStyle, type WispParams } from '../HairStyle';
import { anchor, keyStrandAlong, ramp, wispsOf } from './presetWisps';
import { traceStrandPath } from './traceStrandPath';

/**
 * Fuzzy: medium-length hair standing off the head, its members spread far
 * from their key strands (the paper's §3.3: a large maximum offset m makes
 * hair look fuzzy), each wisp combed a little differently from the next.
 */
export function fuzzy(head: HeadMesh): HairStyle {
  const params: WispParams = { maxOffset: 0.012, offsetGrowth: 2.5, lengthVariation: 0.3, distribution: 'choe-ko' };
  const wisps = wispsOf(
    head,
    160,
    (triangle, index) => {
      const { root, normal } = anchor(head, triangle);
      const side = root[0] >= 0 ? 1 : -1;
      const random = new Random(hash32(11, index));
      const jitter = [random.next() - 0.5, random.next() - 0.5];
      const back = 0.3 + 1.6 * ramp(root[2], -0.02, 0.07);
      const path = traceStrandPath(head.distance, root, normal, {
        length: 0.22,
        lift: 0.014,
        hemY: -0.06,
        stiffness: 45,
        // Away from the part on top; behind the crown both sides close over the midline.
        comb: (p) => [
          side * ((0.35 + 1.1 * ramp(p[1], 0.01, 0.08)) * ramp(p[2], -0.07, -0.02) - 0.1) + 0.8 * jitter[0]!,
          -1,
          -back + 0.8 * jitter[1]!,
        ],
      });
      return keyStrandAlong(head, path, 0.025, 7, 0.02);
    },
    params,
    [
      { type: 'frizz', amplitude: 0.004, frequency: 9, fraction: 0.7, profile: [[0, 0], [0.3, 0.5], [1, 1]] },
      { type: 'clump', amount: 0.2, variation: 0.5, profile: [[0, 0], [1, 1]] },
    ],
  );
  return { ...emptyStyle(head, 'Fuzzy'), hair: { ...DEFAULT_HAIR, colour: '#7a3d1f', pointsPerStrand: 24 }, wisps };
}
