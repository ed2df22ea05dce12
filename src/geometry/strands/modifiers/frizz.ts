import { hash32 } from '../../random';
import type { KeyStrandSampling } from '../sampleKeyStrand';
import type { MemberStrand } from './MemberStrand';
import { frameIndex } from './periodic';

/**
 * Smooth noise in the plane across the strand: one random point per lattice
 * cell along the key strand (cell length 1/frequency m), in the square of
 * half-side 1/√2 (so inside the unit disk), blended between cells with a
 * smoothstep. A blend of points of the disk stays in the disk, so the
 * offset never exceeds amplitude[j]. No sines: a hash's two halves are the
 * two coordinates.
 */
export function frizz(member: MemberStrand, key: KeyStrandSampling, amplitude: Float64Array, cellsPerMetre: number, memberSeed: number): void {
  const p = member.points;
  const at0 = member.first;
  const f = key.frames;
  const top = key.fine - 1;
  const perAlong = (key.length / (key.fine - 1)) * cellsPerMetre;
  let cell = -1;
  let x0 = 0;
  let y0 = 0;
  let x1 = 0;
  let y1 = 0;
  const count = member.count;
  for (let j = 1; j < count; j++) {
    const u = member.along[j]! * perAlong;
    const k = Math.floor(u);
    if (k !== cell) {
      if (k === cell + 1) {
        x0 = x1;
        y0 = y1;
      } else {
        const h0 = hash32(memberSeed, k);
        x0 = diskX(h0);
        y0 = diskY(h0);
      }
      const h1 = hash32(memberSeed, k + 1);
      x1 = diskX(h1);
      y1 = diskY(h1);
      cell = k;
    }
    const t = u - k;
    const w = t * t * (3 - 2 * t);
    const a = amplitude[j]!;
    const dn = a * (x0 + w * (x1 - x0));
    const db = a * (y0 + w * (y1 - y0));
    const o = at0 + j * 3;
    const q = frameIndex(member.along[j]!, top);
    p[o] = p[o]! + dn * f[q + 3]! + db * f[q + 6]!;
    p[o + 1] = p[o + 1]! + dn * f[q + 4]! + db * f[q + 7]!;
    p[o + 2] = p[o + 2]! + dn * f[q + 5]! + db * f[q + 8]!;
  }
}

const HALF_SIDE = Math.SQRT1_2 / 32768;
// A hash's low 16 bits are one coordinate, its high 16 the other, each in [−1/√2, 1/√2).
function diskX(h: number): number {
  return ((h & 0xffff) - 32768) * HALF_SIDE;
}
function diskY(h: number): number {
  return ((h >>> 16) - 32768) * HALF_SIDE;
}
