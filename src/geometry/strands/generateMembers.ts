import { distanceAt, pushOutOfHead, skinFloor, type DistanceGrid, type SkinFloor } from '../head/DistanceGrid';
import { hash32, Random } from '../random';
import { cutReadLength, writeModifiedPoints, type MemberOffset } from './memberPath';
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
  // Two loops, so that the paper's (every strand without modifiers) stays as small as it was for the compiler.
  if (stack) generateModifiedMembers(key, roots, rootIds, params, pointsPerStrand, seed, grid, out, stack);
  else generatePaperMembers(key, roots, rootIds, params, pointsPerStrand, seed, grid, out);
}

/** A member made ready to be written: its draws, its offset from the key strand, and how far it can stray from it. */
class MemberPlacement {
  readonly random = new Random(0);
  readonly draw: MemberDraw = { length: 1, offset: 0, dt: 0, dn: 0, db: 0 };
  readonly offset: MemberOffset;
  /** m: how far this member can stray from the key strand (bounds the distance lookups to the points that could be near the skin). */
  reach = 0;
  private readonly maxGrowth: number;

  constructor(
    private readonly key: KeyStrandSampling,
    private readonly params: MemberParams,
    private readonly seed: number,
  ) {
    this.maxGrowth = key.controlGrowth[key.controlPointCount - 1]!;
    this.offset = { choeKo: params.distribution === 'choe-ko', offsets: new Float64Array(key.controlPointCount * 3), lt: 0, ln: 0, lb: 0, dx: 0, dy: 0, dz: 0 };
  }

  /** Places member `m`, rooted at roots[3m..3m+2]. */
  place(roots: Float32Array, rootIds: Uint32Array, m: number): void {
    const { key, params, draw, offset } = this;
    drawMember(this.random, this.seed, rootIds[m]!, params, draw);
    if (offset.choeKo) memberControlOffsets(key, draw, params, this.random, offset.offsets);
    offset.lt = draw.offset * draw.dt;
    offset.ln = draw.offset * draw.dn;
    offset.lb = draw.offset * draw.db;
    const kp = key.positions;
    offset.dx = roots[m * 3]! - kp[0]!;
    offset.dy = roots[m * 3 + 1]! - kp[1]!;
    offset.dz = roots[m * 3 + 2]! - kp[2]!;
    this.reach = Math.hypot(offset.dx, offset.dy, offset.dz) + (offset.choeKo ? params.maxOffset : draw.offset) * this.maxGrowth * 1.2;
  }
}

/** The paper's members: the key strand's spline through their offsets, pushed out of the head where they dip into it. */
function generatePaperMembers(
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
  const weights = key.weights;
  const weightIndex = key.weightIndex;
  const frames = key.grownFrames;
  const fineScale = (fine - 1) / (pointsPerStrand - 1);
  const placement = new MemberPlacement(key, params, seed);
  const member = placement.offset;
  const offsets = member.offsets;
  const choeKo = member.choeKo;

  for (let m = 0; m < strands; m++) {
    placement.place(roots, rootIds, m);
    const { lt, ln, lb, dx, dy, dz } = member;
    const reach = placement.reach;
    const length = placement.draw.length;
    const base = m * pointsPerStrand;
    out[base * 3] = roots[m * 3]!;
    out[base * 3 + 1] = roots[m * 3 + 1]!;
    out[base * 3 + 2] = roots[m * 3 + 2]!;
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
      if (grid !== null && key.spanClearance[i]! - reach < SKIN_MARGIN * 2 && !clearOfSkin(grid, out, o)) {
        keepOutOfHead(grid, out, base + j);
      }
    }
  }
}

/**
 * Members a modifier stack works on: each is placed as the paper's, read
 * shorter by a cut by length, worked on by the stack (modifyMember) and
 * then written, the head kept out after the whole stack.
 */
function generateModifiedMembers(
  key: KeyStrandSampling,
  roots: Float32Array,
  rootIds: Uint32Array,
  params: MemberParams,
  pointsPerStrand: number,
  seed: number,
  grid: DistanceGrid | null,
  out: Float32Array,
  stack: PreparedStack,
): void {
  const fineScale = (key.fine - 1) / (pointsPerStrand - 1);
  const placement = new MemberPlacement(key, params, seed);
  const skin = grid === null ? null : skinFloor(grid, SKIN_MARGIN);
  for (let m = 0; m < rootIds.length; m++) {
    placement.place(roots, rootIds, m);
    const base = m * pointsPerStrand;
    out[base * 3] = roots[m * 3]!;
    out[base * 3 + 1] = roots[m * 3 + 1]!;
    out[base * 3 + 2] = roots[m * 3 + 2]!;
    const draw = placement.draw;
    const length = stack.cutLength !== Infinity ? cutReadLength(key, placement.offset, draw.length, stack.cutLength) : draw.length;
    modifyMember(key, stack, placement.offset, fineScale * length, hash32(seed, rootIds[m]!, 0x73746b), grid, skin, out, base);
  }
}

/**
 * Runs the wisp's modifiers on member `offset`, whose points read the key
 * strand `step` fine samples apart, and writes its points after the root
 * (written already) at point `base` of `out`, then keeps outside the head
 * those that `skin` cannot prove clear of it: modifiers can put any point
 * anywhere near the skin, so every point is tested, by one read.
 */
function modifyMember(
  key: KeyStrandSampling,
  stack: PreparedStack,
  offset: MemberOffset,
  step: number,
  memberSeed: number,
  grid: DistanceGrid | null,
  skin: SkinFloor | null,
  out: Float32Array,
  base: number,
): void {
  const member = stack.member;
  member.reset(step);
  applyStack(stack, key, memberSeed, offset, out, base);
  const near = stack.near;
  writeModifiedPoints(key, offset, member, out, base);
  if (grid === null || skin === null) return;
  // The root (point 0) is on the scalp, where it belongs.
  const touching = skin.nearPoints(out, base + 1, member.count - 1, near);
  for (let k = 0; k < touching; k++) keepOutOfHead(grid, out, base + 1 + near[k]!, 'trilinear');
}
