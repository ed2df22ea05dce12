import type { HeadMesh } from './HeadMesh';

/**
 * A short hash of what styles depend on: triangle numbering, scalp
 * membership and vertex positions (to 0.01 mm). Two heads with the same
 * id and version must have the same fingerprint.
 */
export function headFingerprint(head: Pick<HeadMesh, 'indices' | 'scalpMask' | 'positions'>): string {
  let h = 0x811c9dc5;
  const mix = (value: number): void => {
    h ^= value & 0xffff;
    h = Math.imul(h, 0x01000193);
    h ^= value >>> 16;
    h = Math.imul(h, 0x01000193);
  };
  for (let i = 0; i < head.indices.length; i++) mix(head.indices[i]!);
  for (let i = 0; i < head.scalpMask.length; i++) mix(head.scalpMask[i]!);
  for (let i = 0; i < head.positions.length; i++) mix(Math.round(head.positions[i]! * 1e5));
  return (h >>> 0).toString(16).padStart(8, '0');
}
