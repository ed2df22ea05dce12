import { triangleCount, type HeadMesh } from '../../geometry/head/HeadMesh';
import { deepFreeze } from '../deepFreeze';
import type { DensityMap, HairStyle } from '../HairStyle';
import { LIMITS } from '../limits';
import { OpError } from './OpError';
import { requireHead, requireInteger, requireNumber, requireStrandBudget } from './opChecks';

const OP = 'setDensity';

export interface SetDensityArgs {
  /** Needed to check the triangles (in range, scalp) and the strand budget. */
  readonly head: HeadMesh;
  readonly triangles: ArrayLike<number>;
  /** Strands per cm², before densityScale. */
  readonly density: number;
}

type Override = readonly [triangle: number, density: number];

/**
 * Paints a density onto scalp triangles. Overrides stay sorted and unique;
 * painting the map's default removes a triangle's override, so the document
 * records only what differs and "back to default" leaves no trace.
 */
export function setDensity(style: HairStyle, { head, triangles, density }: SetDensityArgs): HairStyle {
  requireHead(OP, style, head);
  requireNumber(OP, 'density', density, 0, LIMITS.maxDensity);
  const count = triangleCount(head);
  const painted = [...new Set(Array.from(triangles))].sort((a, b) => a - b);
  for (const t of painted) {
    requireInteger(OP, 'triangle', t, 0, count - 1);
    if (head.scalpMask[t] !== 1) throw new OpError(OP, `triangle ${t} is not on the scalp`);
  }
  const overrides = mergeOverrides(style.density.overrides, painted, density === style.density.default ? null : density);
  if (overrides === style.density.overrides) return style;
  if (overrides.length > LIMITS.densityOverrides) throw new OpError(OP, `a style holds at most ${LIMITS.densityOverrides} density overrides`);
  const map: DensityMap = { default: style.density.default, overrides };
  const next: HairStyle = { ...style, density: map };
  requireStrandBudget(OP, next, head);
  return deepFreeze(next);
}

/**
 * Merges sorted overrides with sorted painted triangles: each painted one
 * gets `density`, or loses its override when `density` is null. Returns the
 * same array when nothing changes.
 */
function mergeOverrides(old: readonly Override[], painted: readonly number[], density: number | null): readonly Override[] {
  const out: Override[] = [];
  let changed = false;
  let i = 0;
  for (const t of painted) {
    while (i < old.length && old[i]![0] < t) out.push(old[i++]!);
    const existing = i < old.length && old[i]![0] === t ? old[i++]! : null;
    if (density === null) {
      if (existing) changed = true;
    } else if (existing && existing[1] === density) {
      out.push(existing);
    } else {
      out.push([t, density]);
      changed = true;
    }
  }
  while (i < old.length) out.push(old[i++]!);
  return changed ? out : old;
}
