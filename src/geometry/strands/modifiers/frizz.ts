import { hash32 } from '../../random';
import type { KeyStrandSampling } from '../sampleKeyStrand';
import type { MemberStrand } from './MemberStrand';

/**
 * Smooth noise in the plane across the strand: one random point per lattice
 * cell along the key strand (cell length 1/frequency m), in the square of
 * half-side 1/√2 (so inside the unit disk), blended between cells with a
 * smoothstep. A blend of points of the disk stays in the disk, so the
 * offset never exceeds amplitude[j]. No sines: a hash's two halves are the
 * two coordinates.
 */
export function frizz(member: MemberStrand, key: KeyStrandSampling, amplitude: Float64Array, cellsPerMetre: number, memberSeed: number): void {
  const normal = member.normal;
  const binormal = member.binormal;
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
    normal[j] = normal[j]! + a * (x0 + w * (x1 - x0));
    binormal[j] = binormal[j]! + a * (y0 + w * (y1 - y0));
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
