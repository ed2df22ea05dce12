import type { KeyStrandSampling } from '../sampleKeyStrand';

/**
 * One member strand while its wisp's modifiers work on it: its points
 * (the root first, never moved), where along the key strand each point
 * reads (a fractional fine-sample index), and the key strand's
 * rotation-minimising frame there (normal and binormal: the styling frame's
 * scalp normal carried along the strand, and the perpendicular to it and
 * the tangent). Reused from member to member: no allocation per strand.
 */
export class MemberStrand {
  readonly points: Float64Array;
  /** Per point: fractional index into the key strand's fine samples. */
  readonly along: Float64Array;
  readonly normals: Float64Array;
  readonly binormals: Float64Array;
  /** Whether `along` steps evenly (j × along[1]): lets the periodic modifiers step their angle instead of calling sin and cos per point. */
  uniform = true;
  private framesAt: Float64Array | null = null;

  constructor(readonly count: number) {
    this.points = new Float64Array(count * 3);
    this.along = new Float64Array(count);
    this.normals = new Float64Array(count * 3);
    this.binormals = new Float64Array(count * 3);
  }

  /** Starts a new member (the caller fills points and along). */
  reset(): void {
    this.uniform = true;
    this.framesAt = null;
  }

  /** Metres along the key strand where point j reads. */
  arc(key: KeyStrandSampling, j: number): number {
    return (this.along[j]! / (key.fine - 1)) * key.length;
  }

  /** The frames at every point, looked up once per layout of `along` (a cut changes it). */
  frames(key: KeyStrandSampling): void {
    if (this.framesAt === this.along) return;
    const f = key.frames;
    const last = key.fine - 2;
    for (let j = 0; j < this.count; j++) {
      const at = this.along[j]!;
      let i = at | 0;
      if (i > last) i = last;
      const a = at - i;
      const o = i * 9;
      const n = this.normals;
      const b = this.binormals;
      const j3 = j * 3;
      n[j3] = f[o + 3]! + a * (f[o + 12]! - f[o + 3]!);
      n[j3 + 1] = f[o + 4]! + a * (f[o + 13]! - f[o + 4]!);
      n[j3 + 2] = f[o + 5]! + a * (f[o + 14]! - f[o + 5]!);
      b[j3] = f[o + 6]! + a * (f[o + 15]! - f[o + 6]!);
      b[j3 + 1] = f[o + 7]! + a * (f[o + 16]! - f[o + 7]!);
      b[j3 + 2] = f[o + 8]! + a * (f[o + 17]! - f[o + 8]!);
    }
    this.framesAt = this.along;
  }

  /** The along-layout changed (points resampled): frames must be looked up again. */
  relaid(): void {
    this.uniform = false;
    this.framesAt = null;
  }
}
