import { hash32 } from '../../random';
import type { KeyStrandSampling } from '../sampleKeyStrand';
import type { MemberStrand } from './MemberStrand';

/**
 * Smooth noise in the plane across the strand: one random point of the unit
 * disk per lattice cell along the key strand (cell length 1/frequency m),
 * blended between cells with a smoothstep. A blend of points of the disk
 * stays in the disk, so the offset never exceeds amplitude[j].
 */
export function frizz(member: MemberStrand, key: KeyStrandSampling, amplitude: Float64Array, cellsPerMetre: number, memberSeed: number): void {
  member.frames(key);
  const p = member.points;
  const n = member.normals;
  const b = member.binormals;
  let cell = -1;
  let x0 = 0;
  let y0 = 0;
  let x1 = 0;
  let y1 = 0;
  for (let j = 1; j < member.count; j++) {
    const u = member.arc(key, j) * cellsPerMetre;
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
    const o = j * 3;
    p[o] = p[o]! + dn * n[o]! + db * b[o]!;
    p[o + 1] = p[o + 1]! + dn * n[o + 1]! + db * b[o + 1]!;
    p[o + 2] = p[o + 2]! + dn * n[o + 2]! + db * b[o + 2]!;
  }
}

// A hash's low 16 bits pick the angle, the high 16 the radius (√ for an even spread over the disk).
const diskRadius = (h: number): number => Math.sqrt((h >>> 16) / 65536);
const diskAngle = (h: number): number => ((h & 0xffff) / 65536) * 2 * Math.PI;
function diskX(h: number): number {
  return diskRadius(h) * Math.cos(diskAngle(h));
}
function diskY(h: number): number {
  return diskRadius(h) * Math.sin(diskAngle(h));
}
