import { centripetalCatmullRom } from '../../src/geometry/spline/catmullRom';
import { sampleByArcLength } from '../../src/geometry/spline/sampleByArcLength';
import type { HairStyle, Vec3 } from '../../src/model/HairStyle';

/** m: where along a key strand its lie is read, from the root (the measure). */
export const LIE_AT = 0.02;

/** Unit tangent of a key strand's spline `at` m of arc length from its root (the tip's where the strand is shorter). */
export function tangentAt(keyStrand: readonly Vec3[], at = LIE_AT): Vec3 {
  const { tangents: t, length } = sampleByArcLength(centripetalCatmullRom(keyStrand.flat()), 241);
  // The sample nearest `at`: 241 samples put one within 0.25 mm of it on a 12 cm strand.
  const k = Math.min(240, Math.round((at / length) * 240));
  return [t[k * 3]!, t[k * 3 + 1]!, t[k * 3 + 2]!];
}

/**
 * Degrees between the lie of each wisp of `ids` (default: all) and that of
 * its nearest other wisp by root distance: how far neighbouring key
 * strands disagree 2 cm from the root.
 */
export function neighbourLieAngles(style: Pick<HairStyle, 'wisps'>, ids?: ReadonlySet<string>): number[] {
  const tangents = style.wisps.map((w) => tangentAt(w.keyStrand));
  const roots = style.wisps.map((w) => w.keyStrand[0]!);
  const angles: number[] = [];
  style.wisps.forEach((wisp, i) => {
    if (ids && !ids.has(wisp.id)) return;
    let nearest = -1;
    let best = Infinity;
    roots.forEach((r, j) => {
      const d = Math.hypot(r[0] - roots[i]![0], r[1] - roots[i]![1], r[2] - roots[i]![2]);
      if (j !== i && d < best) {
        best = d;
        nearest = j;
      }
    });
    if (nearest < 0) return;
    const a = tangents[i]!;
    const b = tangents[nearest]!;
    const cos = Math.min(1, Math.max(-1, a[0] * b[0] + a[1] * b[1] + a[2] * b[2]));
    angles.push((Math.acos(cos) * 180) / Math.PI);
  });
  return angles;
}

export function median(values: readonly number[]): number {
  const sorted = [...values].sort((a, b) => a - b);
  const m = sorted.length >> 1;
  return sorted.length % 2 ? sorted[m]! : (sorted[m - 1]! + sorted[m]!) / 2;
}
