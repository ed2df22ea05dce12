import type { KeyStrandSampling } from './sampleKeyStrand';

/*
 * A member's path read off its key strand one point at a time, as the
 * member loop in generateMembers computes it: what a cut by length needs
 * to measure a member before it is written.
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

const offsetScratch: MemberOffset = { choeKo: false, offsets: new Float64Array(0), lt: 0, ln: 0, lb: 0, dx: 0, dy: 0, dz: 0 };

/** Writes the member's point at fine coordinate f (as the loop above computes it) to out[o..o+2]. */
function memberPointAt(key: KeyStrandSampling, m: MemberOffset, f: number, out: Float64Array, o: number): void {
  if (m.choeKo) choeKoPointAt(key, m, f, out, o);
  else linearPointAt(key, m, f, out, o);
}

/** The paper's member point: the key strand's, plus one direction in its grown frames (small enough to be inlined). */
function linearPointAt(key: KeyStrandSampling, m: MemberOffset, f: number, out: Float64Array, o: number): void {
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
  out[o] = kp[i3]! + a * (kp[i3 + 3]! - kp[i3]!) + m.dx + ox0 + a * (ox1 - ox0);
  out[o + 1] = kp[i3 + 1]! + a * (kp[i3 + 4]! - kp[i3 + 1]!) + m.dy + oy0 + a * (oy1 - oy0);
  out[o + 2] = kp[i3 + 2]! + a * (kp[i3 + 5]! - kp[i3 + 2]!) + m.dz + oz0 + a * (oz1 - oz0);
}

/** Choe & Ko's member point: the key strand's, plus the spline through the member's own control-point offsets. */
function choeKoPointAt(key: KeyStrandSampling, m: MemberOffset, f: number, out: Float64Array, o: number): void {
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
  out[o] = kp[i3]! + a * (kp[i3 + 3]! - kp[i3]!) + m.dx + ox0 + a * (ox1 - ox0);
  out[o + 1] = kp[i3 + 1]! + a * (kp[i3 + 4]! - kp[i3 + 1]!) + m.dy + oy0 + a * (oy1 - oy0);
  out[o + 2] = kp[i3 + 2]! + a * (kp[i3 + 5]! - kp[i3 + 2]!) + m.dz + oz0 + a * (oz1 - oz0);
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
  memberPointAt(key, m, 0, probe, 0);
  let total = 0;
  for (let k = 1; k <= CUT_PROBES; k++) {
    const o = (k & 1) * 3;
    memberPointAt(key, m, (span * k) / CUT_PROBES, probe, o);
    const b = 3 - o;
    total += Math.sqrt((probe[o]! - probe[b]!) ** 2 + (probe[o + 1]! - probe[b + 1]!) ** 2 + (probe[o + 2]! - probe[b + 2]!) ** 2);
  }
  return total > cut ? (length * cut) / total : length;
}

export function memberOffset(choeKo: boolean, offsets: Float64Array, lt: number, ln: number, lb: number, dx: number, dy: number, dz: number): MemberOffset {
  const m = offsetScratch;
  m.choeKo = choeKo;
  m.offsets = offsets;
  m.lt = lt;
  m.ln = ln;
  m.lb = lb;
  m.dx = dx;
  m.dy = dy;
  m.dz = dz;
  return m;
}

