import type { HeadMesh } from '../geometry/head/HeadMesh';
import type { DensityMap, HairStyle } from './HairStyle';

/** Strands per cm² on triangle `t` before densityScale: its override, else the default. Binary search over the sorted overrides. */
export function densityAt(map: DensityMap, t: number): number {
  const { overrides } = map;
  let lo = 0;
  let hi = overrides.length - 1;
  while (lo <= hi) {
    const mid = (lo + hi) >> 1;
    const entry = overrides[mid]!;
    if (entry[0] === t) return entry[1];
    if (entry[0] < t) lo = mid + 1;
    else hi = mid - 1;
  }
  return map.default;
}

/**
 * Strands the style is expected to grow: Σ over wisp triangles of
 * density · densityScale · area, area in cm² (the head stores m², hence 1e4).
 * The generator places roots by the same expectation, so this is what the
 * hair buffers must hold.
 */
export function expectedStrandCount(style: Pick<HairStyle, 'wisps' | 'density' | 'hair'>, head: HeadMesh): number {
  const areas = head.topology.areas;
  let total = 0;
  for (const wisp of style.wisps) {
    for (const t of wisp.triangles) total += densityAt(style.density, t) * areas[t]!;
  }
  return total * style.hair.densityScale * 1e4;
}
