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

/** Triangles whose density differs between two maps (ascending), with their densities before and after (strands per cm², before densityScale). */
export interface DensityChanges {
  readonly triangles: Uint32Array;
  readonly before: Float64Array;
  readonly after: Float64Array;
}

/**
 * What a density edit changed, worked out from the two maps alone (they are
 * immutable values): a walk over both sorted override lists, or over the
 * whole scalp when the default changed (then every triangle without an
 * override may have).
 */
export function densityChanges(head: Pick<HeadMesh, 'scalpTriangles'>, before: DensityMap, after: DensityMap): DensityChanges {
  const triangles: number[] = [];
  const was: number[] = [];
  const now: number[] = [];
  const note = (t: number, b: number, a: number): void => {
    if (b === a) return;
    triangles.push(t);
    was.push(b);
    now.push(a);
  };
  if (before !== after) {
    const bo = before.overrides;
    const ao = after.overrides;
    let i = 0;
    let j = 0;
    if (before.default === after.default) {
      // Only overridden triangles can differ: merge the two lists.
      while (i < bo.length || j < ao.length) {
        const bt = i < bo.length ? bo[i]![0] : Infinity;
        const at = j < ao.length ? ao[j]![0] : Infinity;
        const t = Math.min(bt, at);
        note(t, bt === t ? bo[i++]![1] : before.default, at === t ? ao[j++]![1] : after.default);
      }
    } else {
      for (const t of head.scalpTriangles) {
        while (i < bo.length && bo[i]![0] < t) i++;
        while (j < ao.length && ao[j]![0] < t) j++;
        note(t, i < bo.length && bo[i]![0] === t ? bo[i]![1] : before.default, j < ao.length && ao[j]![0] === t ? ao[j]![1] : after.default);
      }
    }
  }
  return { triangles: Uint32Array.from(triangles), before: Float64Array.from(was), after: Float64Array.from(now) };
}
