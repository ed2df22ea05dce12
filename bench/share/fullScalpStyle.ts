import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { emptyStyle, type HairStyle, type WispId } from '../../src/model/HairStyle';
import { snapWisp } from '../../src/model/precision';
import { partitionScalp } from '../../src/model/presets/partitionScalp';
import { controlPointsAlong, traceStrandPath } from '../../src/model/presets/traceStrandPath';
import { anchorNormal, triangleCentroid } from '../../src/model/scalpAnchor';

/**
 * The share-link benchmark's style: `count` wisps that together cover the
 * whole scalp, each with a key strand of `points` control points combed down
 * and back, placed on the document's grid as the styling tools place them.
 */
export function fullScalpStyle(head: HeadMesh, count = 100, points = 6): HairStyle {
  const wisps = partitionScalp(head, count).map((triangles, i) => {
    const root = triangleCentroid(head, triangles[0]!);
    const side = root[0] >= 0 ? 1 : -1;
    const path = traceStrandPath(head.distance, root, anchorNormal(head, triangles[0]!), {
      length: 0.25,
      lift: 0.005,
      comb: () => [side * 0.6, -1, -0.8],
    });
    const keyStrand = [root, ...controlPointsAlong(path, points).slice(1)];
    return snapWisp({
      id: `w${i + 1}` as WispId,
      triangles,
      keyStrand,
      params: { maxOffset: 0.003, offsetGrowth: 1.5, lengthVariation: 0.15, distribution: 'linear-offset' as const },
      modifiers: [],
    });
  });
  return { ...emptyStyle(head, 'Full scalp, 100 wisps'), wisps };
}
