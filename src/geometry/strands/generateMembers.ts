import { distanceAt, pushOutOfHead, type DistanceGrid } from '../head/DistanceGrid';
import { hash32, Random } from '../random';
import { cutReadLength, memberOffset } from './memberPath';
import { applyStack, type PreparedStack } from './modifiers/stack';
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
 * A one-sample test that most points near the head pass: the nearest grid
 * sample is within √3/2 of a cell, so a value that far above the margin
 * (with slope up to 1.5) proves the point clear without interpolating.
 */
function clearOfSkin(grid: DistanceGrid, points: Float32Array, o: number): boolean {
  const nx = grid.size[0];
  const ny = grid.size[1];
  const nz = grid.size[2];
  const inverse = grid.inverseCell;
  const fx = (points[o]! - grid.origin[0]) * inverse + 0.5;
  const fy = (points[o + 1]! - grid.origin[1]) * inverse + 0.5;
  const fz = (points[o + 2]! - grid.origin[2]) * inverse + 0.5;
  if (!(fx >= 0 && fy >= 0 && fz >= 0 && fx < nx && fy < ny && fz < nz)) return true;
  const i = fx | 0;
  const j = fy | 0;
  const k = fz | 0;
  return grid.values[(k * ny + j) * nx + i]! > SKIN_MARGIN + 1.3 * grid.cell;
}

/** The farthest a point is pushed straight out of the skin; deeper points are handled along their strand. */
const MAX_PUSH = 0.015;

/**
 * Keeps point `index` (not a root) outside the skin. Just under it, it is
 * pushed straight out. Deeper (a key strand driven through the head, or a
 * crease behind an ear), the strand is followed from its previous point,
 * which is outside, to where it enters the skin, and the point is put there,
 * on the margin: the strand rests against the head instead of jumping.
 */
function keepOutOfHead(grid: DistanceGrid, points: Float32Array, index: number, gradient: 'sampled' | 'trilinear' = 'sampled'): void {
  if (pushOutOfHead(grid, points, index, SKIN_MARGIN, MAX_PUSH, gradient)) return;
  const o = index * 3;
  const px = points[o - 3]!;
  const py = points[o - 2]!;
  const pz = points[o - 1]!;
  let inside = 1;
  let outside = 0;
  for (let step = 0; step < 12; step++) {
    const t = (inside + outside) / 2;
    const d = distanceAt(grid, px + t * (points[o]! - px), py + t * (points[o + 1]! - py), pz + t * (points[o + 2]! - pz));
    if (d < SKIN_MARGIN) inside = t;
    else outside = t;
  }
  points[o] = px + outside * (points[o]! - px);
  points[o + 1] = py + outside * (points[o + 1]! - py);
  points[o + 2] = pz + outside * (points[o + 2]! - pz);
}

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
 * The offset of each control point of member `draw` (xyz, metres), into `out`:
 * - `linear-offset` (the paper): one offset vector per member, fixed in the
 *   key strand's rotation-minimising frame, its length ℓ times the growth
 *   at each control point (0 at the root, so roots stay on the scalp);
 * - `choe-ko`: an independent random vector per control point, uniform in
 *   the ball of radius maxOffset times the same growth.
 */
export function memberControlOffsets(
  key: KeyStrandSampling,
  draw: MemberDraw,
  params: MemberParams,
  random: Random,
  out: Float64Array,
): void {
  const frames = key.controlFrames;
  for (let k = 0; k < key.controlPointCount; k++) {
    const g = key.controlGrowth[k]!;
    if (params.distribution === 'choe-ko') {
      const z = 2 * random.next() - 1;
      const phi = 2 * Math.PI * random.next();
      const r = Math.sqrt(Math.max(0, 1 - z * z));
      const radius = params.maxOffset * g * Math.cbrt(random.next());
      out[k * 3] = radius * r * Math.cos(phi);
      out[k * 3 + 1] = radius * r * Math.sin(phi);
      out[k * 3 + 2] = radius * z;
    } else {
      const l = draw.offset * g;
      const f = k * 9;
      for (let c = 0; c < 3; c++) {
        out[k * 3 + c] = l * (draw.dt * frames[f + c]! + draw.dn * frames[f + 3 + c]! + draw.db * frames[f + 6 + c]!);
      }
    }
  }
}

/**
 * Writes the member strands of one wisp into `out` (xyz per point, strands
 * one after another, `pointsPerStrand` points each).
 *
 * A member is the key strand reproduced at the member's root plus an offset
 * curve: the key strand's own spline (same knots) through the member's
 * control-point offsets (memberControlOffsets). The paper's offsets keep the
 * key strand's shape; Choe & Ko's make uniformly curved wisps wavy. Members
 * shortened by length variation read the key strand up to their length.
 * The wisp's modifier stack (prepareStack), if any, then works on each
 * member in the key strand's frame; only after it are points that would
 * fall inside the head pushed out to SKIN_MARGIN, so no modifier can put
 * hair through the skin.
 *
 * @param roots xyz of the members' roots, metres, on the scalp
 * @param rootIds a stable identity per root (rootId: its triangle and its index in the triangle's list, whatever the density): seeds its draws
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
  stack: PreparedStack | null = null,
): void {
  const strands = rootIds.length;
  const fine = key.fine;
  const last = fine - 2;
  const kp = key.positions;
  const weights = key.weights;
  const weightIndex = key.weightIndex;
  const maxGrowth = key.controlGrowth[key.controlPointCount - 1]!;
  const random = new Random(0);
  const draw: MemberDraw = { length: 1, offset: 0, dt: 0, dn: 0, db: 0 };
  const offsets = new Float64Array(key.controlPointCount * 3);
  const frames = key.grownFrames;
  const choeKo = params.distribution === 'choe-ko';
  const fineScale = (fine - 1) / (pointsPerStrand - 1);
  const kx0 = kp[0]!;
  const ky0 = kp[1]!;
  const kz0 = kp[2]!;

  for (let m = 0; m < strands; m++) {
    drawMember(random, seed, rootIds[m]!, params, draw);
    if (choeKo) memberControlOffsets(key, draw, params, random, offsets);
    const lt = draw.offset * draw.dt;
    const ln = draw.offset * draw.dn;
    const lb = draw.offset * draw.db;
    const rx = roots[m * 3]!;
    const ry = roots[m * 3 + 1]!;
    const rz = roots[m * 3 + 2]!;
    const dx = rx - kx0;
    const dy = ry - ky0;
    const dz = rz - kz0;
    // How far this member can stray from the key strand: bounds the distance
    // lookups to the points that could be near the skin.
    const reach = Math.hypot(dx, dy, dz) + (choeKo ? params.maxOffset : draw.offset) * maxGrowth * 1.2;
    const base = m * pointsPerStrand;
    // A cut by length shortens how far the member reads its key strand; with a stack, the head is kept out after it.
    const length = stack !== null && stack.cutLength !== Infinity ? cutReadLength(key, memberOffset(choeKo, offsets, lt, ln, lb, dx, dy, dz), draw.length, stack.cutLength) : draw.length;
    const collide = grid !== null && stack === null;
    out[base * 3] = rx;
    out[base * 3 + 1] = ry;
    out[base * 3 + 2] = rz;
    for (let j = 1; j < pointsPerStrand; j++) {
      const f = j * fineScale * length;
      let i = f | 0;
      if (i > last) i = last;
      const a = f - i;
      const i3 = i * 3;
      let ox0: number, oy0: number, oz0: number, ox1: number, oy1: number, oz1: number;
      if (choeKo) {
        ox0 = oy0 = oz0 = ox1 = oy1 = oz1 = 0;
        const i4 = i * 4;
        for (let q = 0; q < 4; q++) {
          const w0 = weights[i4 + q]!;
          const c0 = weightIndex[i4 + q]! * 3;
          ox0 += w0 * offsets[c0]!;
          oy0 += w0 * offsets[c0 + 1]!;
          oz0 += w0 * offsets[c0 + 2]!;
          const w1 = weights[i4 + 4 + q]!;
          const c1 = weightIndex[i4 + 4 + q]! * 3;
          ox1 += w1 * offsets[c1]!;
          oy1 += w1 * offsets[c1 + 1]!;
          oz1 += w1 * offsets[c1 + 2]!;
        }
      } else {
        // The same spline, folded into the key strand's grown frames (one
        // direction per member, so the sum over control points is precomputed).
        const i9 = i * 9;
        ox0 = lt * frames[i9]! + ln * frames[i9 + 3]! + lb * frames[i9 + 6]!;
        oy0 = lt * frames[i9 + 1]! + ln * frames[i9 + 4]! + lb * frames[i9 + 7]!;
        oz0 = lt * frames[i9 + 2]! + ln * frames[i9 + 5]! + lb * frames[i9 + 8]!;
        ox1 = lt * frames[i9 + 9]! + ln * frames[i9 + 12]! + lb * frames[i9 + 15]!;
        oy1 = lt * frames[i9 + 10]! + ln * frames[i9 + 13]! + lb * frames[i9 + 16]!;
        oz1 = lt * frames[i9 + 11]! + ln * frames[i9 + 14]! + lb * frames[i9 + 17]!;
      }
      const o = (base + j) * 3;
      out[o] = kp[i3]! + a * (kp[i3 + 3]! - kp[i3]!) + dx + ox0 + a * (ox1 - ox0);
      out[o + 1] = kp[i3 + 1]! + a * (kp[i3 + 4]! - kp[i3 + 1]!) + dy + oy0 + a * (oy1 - oy0);
      out[o + 2] = kp[i3 + 2]! + a * (kp[i3 + 5]! - kp[i3 + 2]!) + dz + oz0 + a * (oz1 - oz0);
      // Only points that could be near the skin pay for a distance lookup.
      if (collide && key.spanClearance[i]! - reach < SKIN_MARGIN * 2 && !clearOfSkin(grid, out, o)) {
        keepOutOfHead(grid, out, base + j);
      }
    }
    if (stack) modifyMember(key, stack, fineScale * length, hash32(seed, rootIds[m]!, 0x73746b), reach, grid, out, base);
  }
}

/**
 * Runs the wisp's modifiers on the member just written at point `base` of
 * `out` (its points read the key strand `step` fine samples apart), then
 * keeps it outside the head, widening the distance test by how far the
 * modifiers can move a point.
 */
function modifyMember(key: KeyStrandSampling, stack: PreparedStack, step: number, memberSeed: number, reach: number, grid: DistanceGrid | null, out: Float32Array, base: number): void {
  const member = stack.member;
  const first = base * 3;
  member.reset(out, first);
  const along = member.along;
  const count = member.count;
  for (let j = 0; j < count; j++) along[j] = j * step;
  applyStack(stack, key, memberSeed);
  if (!grid) return;
  const last = key.fine - 2;
  const wide = reach + stack.reach;
  for (let j = 1; j < count; j++) {
    const o = first + j * 3;
    let i = along[j]! | 0;
    if (i > last) i = last;
    if (key.spanClearance[i]! - wide < SKIN_MARGIN * 2 && !clearOfSkin(grid, out, o)) keepOutOfHead(grid, out, base + j, 'trilinear');
  }
}
