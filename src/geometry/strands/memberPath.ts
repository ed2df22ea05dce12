import type { MemberStrand } from './modifiers/MemberStrand';
import type { KeyStrandSampling } from './sampleKeyStrand';

/*
 * A member's points read off its key strand one at a time, as the member
 * loop in generateMembers computes them: what a cut by length measures
 * before a member is written, and how a member a modifier stack worked on
 * (MemberStrand) becomes points.
 */

/** The member's own offsets from the key strand: one direction in the grown frames (the paper), or per control point (Choe & Ko). */
export interface MemberOffset {
  choeKo: boolean;
  offsets: Float64Array;
  lt: number;
  ln: number;
  lb: number;
  dx: number;
  dy: number;
  dz: number;
}

/**
 * Writes the member's point at fine coordinate f (as generateMembers' loop
 * computes it, with `spread` of the member's own offset from the key strand) to out[o..o+2].
 */
function memberPointAt(key: KeyStrandSampling, m: MemberOffset, f: number, spread: number, out: Float64Array, o: number): void {
  if (m.choeKo) choeKoPointAt(key, m, f, spread, out, o);
  else linearPointAt(key, m, f, spread, out, o);
}

/** The paper's member point: the key strand's, plus one direction in its grown frames (small enough to be inlined). */
function linearPointAt(key: KeyStrandSampling, m: MemberOffset, f: number, spread: number, out: Float64Array, o: number): void {
  const last = key.fine - 2;
  let i = f | 0;
  if (i > last) i = last;
  const a = f - i;
  const kp = key.positions;
  const frames = key.grownFrames;
  const lt = m.lt;
  const ln = m.ln;
  const lb = m.lb;
  const i3 = i * 3;
  const i9 = i * 9;
  const ox0 = lt * frames[i9]! + ln * frames[i9 + 3]! + lb * frames[i9 + 6]!;
  const oy0 = lt * frames[i9 + 1]! + ln * frames[i9 + 4]! + lb * frames[i9 + 7]!;
  const oz0 = lt * frames[i9 + 2]! + ln * frames[i9 + 5]! + lb * frames[i9 + 8]!;
  const ox1 = lt * frames[i9 + 9]! + ln * frames[i9 + 12]! + lb * frames[i9 + 15]!;
  const oy1 = lt * frames[i9 + 10]! + ln * frames[i9 + 13]! + lb * frames[i9 + 16]!;
  const oz1 = lt * frames[i9 + 11]! + ln * frames[i9 + 14]! + lb * frames[i9 + 17]!;
  out[o] = kp[i3]! + a * (kp[i3 + 3]! - kp[i3]!) + spread * (m.dx + ox0 + a * (ox1 - ox0));
  out[o + 1] = kp[i3 + 1]! + a * (kp[i3 + 4]! - kp[i3 + 1]!) + spread * (m.dy + oy0 + a * (oy1 - oy0));
  out[o + 2] = kp[i3 + 2]! + a * (kp[i3 + 5]! - kp[i3 + 2]!) + spread * (m.dz + oz0 + a * (oz1 - oz0));
}

/** Choe & Ko's member point: the key strand's, plus the spline through the member's own control-point offsets. */
function choeKoPointAt(key: KeyStrandSampling, m: MemberOffset, f: number, spread: number, out: Float64Array, o: number): void {
  const last = key.fine - 2;
  let i = f | 0;
  if (i > last) i = last;
  const a = f - i;
  const kp = key.positions;
  const weights = key.weights;
  const weightIndex = key.weightIndex;
  const offsets = m.offsets;
  const i3 = i * 3;
  const i4 = i * 4;
  let ox0 = 0, oy0 = 0, oz0 = 0, ox1 = 0, oy1 = 0, oz1 = 0;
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
  out[o] = kp[i3]! + a * (kp[i3 + 3]! - kp[i3]!) + spread * (m.dx + ox0 + a * (ox1 - ox0));
  out[o + 1] = kp[i3 + 1]! + a * (kp[i3 + 4]! - kp[i3 + 1]!) + spread * (m.dy + oy0 + a * (oy1 - oy0));
  out[o + 2] = kp[i3 + 2]! + a * (kp[i3 + 5]! - kp[i3 + 2]!) + spread * (m.dz + oz0 + a * (oz1 - oz0));
}

/**
 * Chords a member's path is measured by before a cut by length. A chord of
 * a quarter of a 12 cm strand bent to an 8 cm radius is 0.2 mm short of its
 * arc (s³/24R²): well under one output sample (4 mm).
 */
const CUT_PROBES = 4;
const probe = new Float64Array(6);

/**
 * The read length (share of the key strand) that makes the member's own
 * path `cut` metres long, if it is longer when read to `length`: its path
 * measured at a few points (offsets make a member a little longer or
 * shorter than its key strand), the read length scaled to fit.
 */
export function cutReadLength(key: KeyStrandSampling, m: MemberOffset, length: number, cut: number): number {
  if (cut >= length * key.length * 1.2) return length; // far too long to bite: offsets change a length by a few per cent
  const span = (key.fine - 1) * length;
  memberPointAt(key, m, 0, 1, probe, 0);
  let total = 0;
  for (let k = 1; k <= CUT_PROBES; k++) {
    const o = (k & 1) * 3;
    memberPointAt(key, m, (span * k) / CUT_PROBES, 1, probe, o);
    const b = 3 - o;
    total += Math.sqrt((probe[o]! - probe[b]!) ** 2 + (probe[o + 1]! - probe[b + 1]!) ** 2 + (probe[o + 2]! - probe[b + 2]!) ** 2);
  }
  return total > cut ? (length * cut) / total : length;
}



/**
 * Where in the key strand's frames (9 numbers a fine sample) the frame
 * nearest fine coordinate `at` starts. The nearest sample, not a blend: the
 * samples are a quarter of an output segment apart, where the frame turns
 * by a fraction of a degree, and a looked-up frame stays exactly unit.
 */
export function frameIndex(at: number, top: number): number {
  let i = (at + 0.5) | 0;
  if (i > top) i = top;
  return i * 9;
}

/**
 * Writes the points of a member the modifiers worked on, after its root,
 * to `out` from point `first` (xyz each): each where it reads the key strand,
 * with its spread of the member's offset, displaced across the strand in
 * the key strand's frame there (the nearest fine sample's: frameIndex).
 */
export function writeModifiedPoints(key: KeyStrandSampling, m: MemberOffset, member: MemberStrand, out: Float32Array, first: number): void {
  if (m.choeKo) writeChoeKoPoints(key, m, member, out, first);
  else writeLinearPoints(key, m, member, out, first);
}

/** The paper's members: one offset direction in the grown frames, inlined. */
function writeLinearPoints(key: KeyStrandSampling, m: MemberOffset, member: MemberStrand, out: Float32Array, first: number): void {
  const last = key.fine - 2;
  const kp = key.positions;
  const grown = key.grownFrames;
  const frames = key.frames;
  const along = member.along;
  const spread = member.spread;
  const normal = member.normal;
  const binormal = member.binormal;
  const count = member.count;
  const lt = m.lt;
  const ln = m.ln;
  const lb = m.lb;
  const dx = m.dx;
  const dy = m.dy;
  const dz = m.dz;
  for (let j = 1; j < count; j++) {
    const f = along[j]!;
    let i = f | 0;
    if (i > last) i = last;
    const a = f - i;
    const i3 = i * 3;
    const i9 = i * 9;
    const ox0 = lt * grown[i9]! + ln * grown[i9 + 3]! + lb * grown[i9 + 6]!;
    const oy0 = lt * grown[i9 + 1]! + ln * grown[i9 + 4]! + lb * grown[i9 + 7]!;
    const oz0 = lt * grown[i9 + 2]! + ln * grown[i9 + 5]! + lb * grown[i9 + 8]!;
    const ox1 = lt * grown[i9 + 9]! + ln * grown[i9 + 12]! + lb * grown[i9 + 15]!;
    const oy1 = lt * grown[i9 + 10]! + ln * grown[i9 + 13]! + lb * grown[i9 + 16]!;
    const oz1 = lt * grown[i9 + 11]! + ln * grown[i9 + 14]! + lb * grown[i9 + 17]!;
    const s = spread[j]!;
    const n = normal[j]!;
    const b = binormal[j]!;
    // frameIndex(f) (i is clamped to the last span, so a ≤ 1), without a branch the random a would mispredict.
    const q = (i + ((a + 0.5) | 0)) * 9;
    const x = kp[i3]! + a * (kp[i3 + 3]! - kp[i3]!) + s * (dx + ox0 + a * (ox1 - ox0)) + n * frames[q + 3]! + b * frames[q + 6]!;
    const y = kp[i3 + 1]! + a * (kp[i3 + 4]! - kp[i3 + 1]!) + s * (dy + oy0 + a * (oy1 - oy0)) + n * frames[q + 4]! + b * frames[q + 7]!;
    const z = kp[i3 + 2]! + a * (kp[i3 + 5]! - kp[i3 + 2]!) + s * (dz + oz0 + a * (oz1 - oz0)) + n * frames[q + 5]! + b * frames[q + 8]!;
    const o = (first + j) * 3;
    out[o] = x;
    out[o + 1] = y;
    out[o + 2] = z;
  }
}

/** Choe & Ko's members: their own spline through per-control-point offsets (memberPointAt). */
function writeChoeKoPoints(key: KeyStrandSampling, m: MemberOffset, member: MemberStrand, out: Float32Array, first: number): void {
  const top = key.fine - 1;
  const frames = key.frames;
  for (let j = 1; j < member.count; j++) {
    const f = member.along[j]!;
    memberPointAt(key, m, f, member.spread[j]!, point, 0);
    const n = member.normal[j]!;
    const b = member.binormal[j]!;
    const q = frameIndex(f, top);
    const x = point[0]! + n * frames[q + 3]! + b * frames[q + 6]!;
    const y = point[1]! + n * frames[q + 4]! + b * frames[q + 7]!;
    const z = point[2]! + n * frames[q + 5]! + b * frames[q + 8]!;
    const o = (first + j) * 3;
    out[o] = x;
    out[o + 1] = y;
    out[o + 2] = z;
  }
}

const point = new Float64Array(3);
