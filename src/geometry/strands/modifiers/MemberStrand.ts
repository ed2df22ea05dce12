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
      for (let c = 0; c < 3; c++) {
        this.normals[j * 3 + c] = f[o + 3 + c]! + a * (f[o + 12 + c]! - f[o + 3 + c]!);
        this.binormals[j * 3 + c] = f[o + 6 + c]! + a * (f[o + 15 + c]! - f[o + 6 + c]!);
      }
    }
    this.framesAt = this.along;
  }

  /** The along-layout changed (points resampled): frames must be looked up again. */
  relaid(): void {
    this.uniform = false;
    this.framesAt = null;
  }
}
