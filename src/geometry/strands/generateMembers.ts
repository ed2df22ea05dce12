import { pushOutOfHead, type DistanceGrid } from '../head/DistanceGrid';
import { hash32, Random } from '../random';
import type { KeyStrandSampling } from './sampleKeyStrand';

export type OffsetDistribution = 'linear-offset' | 'choe-ko';

export interface MemberParams {
  /** Largest initial offset, metres. */
  readonly maxOffset: number;
  /** Members are up to this fraction shorter than the key strand (0…1). */
  readonly lengthVariation: number;
  readonly distribution: OffsetDistribution;
}

/** Gap kept between hair and skin, metres: a little more than a hair's width. */
export const SKIN_MARGIN = 5e-4;

/**
 * The random draws of one member strand, made from its root's identity so
 * they never depend on which other roots share its wisp.
 */
export interface MemberDraw {
  /** Length factor, 1 − lengthVariation·ξ. */
  length: number;
  /** Initial offset length ℓ (metres), uniform in the ball of radius maxOffset. */
  offset: number;
  /** Unit offset direction in the key strand's frame (tangent, normal, binormal components). */
  dt: number;
  dn: number;
  db: number;
}

/** Draws member `root`'s length and offset (the paper's: direction uniform over the sphere, length up to the maximum). */
export function drawMember(random: Random, seed: number, root: number, params: MemberParams, out: MemberDraw): void {
  random.reseed(hash32(seed, root, 0x6d656d62));
  out.length = 1 - params.lengthVariation * random.next();
  const z = 2 * random.next() - 1;
  const phi = 2 * Math.PI * random.next();
  const r = Math.sqrt(Math.max(0, 1 - z * z));
  out.dt = z;
  out.dn = r * Math.cos(phi);
  out.db = r * Math.sin(phi);
  out.offset = params.maxOffset * Math.cbrt(random.next());
}

/**
 * Writes the member strands of one wisp into `out` (xyz per point, strands
 * one after another, `pointsPerStrand` points each).
 *
 * A member is the key strand reproduced at the member's root, plus an
 * offset that is zero at the root and grows along the strand:
 * - `linear-offset` (the paper): one offset vector per member, fixed in the
 *   key strand's rotation-minimising frame, its length following the growth
 *   profile — the member keeps the key strand's shape;
 * - `choe-ko`: an independent random offset at every control point, joined
 *   by the key strand's own spline — uniformly curved wisps turn wavy.
 * Points that would fall inside the head are pushed out to SKIN_MARGIN.
 *
 * @param roots xyz of the members' roots, metres, on the scalp
 * @param rootIds a stable identity per root (its index in the root field): seeds its draws
 */
export function generateMembers(
  key: KeyStrandSampling,
  roots: Float32Array,
  rootIds: Uint32Array,
  params: MemberParams,
  pointsPerStrand: number,
  seed: number,
  grid: DistanceGrid | null,
  out: Float32Array,
): void {
  const strands = rootIds.length;
  const fine = key.fine;
  const last = fine - 2;
  const kp = key.positions;
  const tg = key.tangentGrowth;
  const ng = key.normalGrowth;
  const bg = key.binormalGrowth;
  const maxGrowth = key.growth[fine - 1]!;
  const random = new Random(0);
  const draw: MemberDraw = { length: 1, offset: 0, dt: 0, dn: 0, db: 0 };
  const choeKo = params.distribution === 'choe-ko';
  const n = key.controlPointCount;
  const controlOffsets = new Float64Array(n * 3);
  const fineScale = (fine - 1) / (pointsPerStrand - 1);
  const kx0 = kp[0]!;
  const ky0 = kp[1]!;
  const kz0 = kp[2]!;

  for (let m = 0; m < strands; m++) {
    drawMember(random, seed, rootIds[m]!, params, draw);
    const rx = roots[m * 3]!;
    const ry = roots[m * 3 + 1]!;
    const rz = roots[m * 3 + 2]!;
    const dx = rx - kx0;
    const dy = ry - ky0;
    const dz = rz - kz0;
    const shift = Math.hypot(dx, dy, dz);
    if (choeKo) {
      // Choe & Ko: every control point its own offset, uniform in the ball
      // whose radius follows the same growth profile (zero at the root).
      for (let k = 0; k < n; k++) {
        const z = 2 * random.next() - 1;
        const phi = 2 * Math.PI * random.next();
        const r = Math.sqrt(Math.max(0, 1 - z * z));
        const radius = params.maxOffset * key.controlGrowth[k]! * Math.cbrt(random.next());
        controlOffsets[k * 3] = radius * r * Math.cos(phi);
        controlOffsets[k * 3 + 1] = radius * r * Math.sin(phi);
        controlOffsets[k * 3 + 2] = radius * z;
      }
    }
    const reach = shift + (choeKo ? params.maxOffset * maxGrowth : draw.offset * maxGrowth);
    const base = m * pointsPerStrand;
    out[base * 3] = rx;
    out[base * 3 + 1] = ry;
    out[base * 3 + 2] = rz;
    for (let j = 1; j < pointsPerStrand; j++) {
      const f = j * fineScale * draw.length;
      let i = f | 0;
      if (i > last) i = last;
      const a = f - i;
      const i3 = i * 3;
      const o = (base + j) * 3;
      let px = kp[i3]! + a * (kp[i3 + 3]! - kp[i3]!) + dx;
      let py = kp[i3 + 1]! + a * (kp[i3 + 4]! - kp[i3 + 1]!) + dy;
      let pz = kp[i3 + 2]! + a * (kp[i3 + 5]! - kp[i3 + 2]!) + dz;
      if (choeKo) {
        let ox0 = 0, oy0 = 0, oz0 = 0, ox1 = 0, oy1 = 0, oz1 = 0;
        for (let q = 0; q < 4; q++) {
          const w0 = key.weights[i * 4 + q]!;
          const c0 = key.weightIndex[i * 4 + q]! * 3;
          ox0 += w0 * controlOffsets[c0]!;
          oy0 += w0 * controlOffsets[c0 + 1]!;
          oz0 += w0 * controlOffsets[c0 + 2]!;
          const w1 = key.weights[i * 4 + 4 + q]!;
          const c1 = key.weightIndex[i * 4 + 4 + q]! * 3;
          ox1 += w1 * controlOffsets[c1]!;
          oy1 += w1 * controlOffsets[c1 + 1]!;
          oz1 += w1 * controlOffsets[c1 + 2]!;
        }
        px += ox0 + a * (ox1 - ox0);
        py += oy0 + a * (oy1 - oy0);
        pz += oz0 + a * (oz1 - oz0);
      } else {
        const l = draw.offset;
        const t = draw.dt;
        const nn = draw.dn;
        const b = draw.db;
        const x0 = t * tg[i3]! + nn * ng[i3]! + b * bg[i3]!;
        const y0 = t * tg[i3 + 1]! + nn * ng[i3 + 1]! + b * bg[i3 + 1]!;
        const z0 = t * tg[i3 + 2]! + nn * ng[i3 + 2]! + b * bg[i3 + 2]!;
        const x1 = t * tg[i3 + 3]! + nn * ng[i3 + 3]! + b * bg[i3 + 3]!;
        const y1 = t * tg[i3 + 4]! + nn * ng[i3 + 4]! + b * bg[i3 + 4]!;
        const z1 = t * tg[i3 + 5]! + nn * ng[i3 + 5]! + b * bg[i3 + 5]!;
        px += l * (x0 + a * (x1 - x0));
        py += l * (y0 + a * (y1 - y0));
        pz += l * (z0 + a * (z1 - z0));
      }
      out[o] = px;
      out[o + 1] = py;
      out[o + 2] = pz;
      // Only points that could be near the skin pay for a distance lookup.
      if (grid && key.spanClearance[i]! - reach < SKIN_MARGIN * 2) pushOutOfHead(grid, out, base + j, SKIN_MARGIN);
    }
  }
}
