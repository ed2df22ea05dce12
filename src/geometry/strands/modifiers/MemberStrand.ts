import type { KeyStrandSampling } from '../sampleKeyStrand';

/**
 * One member strand while its wisp's modifiers work on it: its points
 * (the root first, never moved), where along the key strand each point
 * reads (a fractional fine-sample index: the key strand's
 * rotation-minimising frame there — the styling frame's scalp normal carried
 * along the strand, and the perpendicular to it and the tangent — is where
 * modifiers displace it). Reused from member to member: no allocation per strand.
 */
export class MemberStrand {
  readonly points: Float64Array;
  /** Per point: fractional index into the key strand's fine samples. */
  readonly along: Float64Array;
  /** Whether `along` steps evenly (j × along[1]): lets the periodic modifiers step their angle instead of calling sin and cos per point. */
  uniform = true;

  constructor(readonly count: number) {
    this.points = new Float64Array(count * 3);
    this.along = new Float64Array(count);
  }

  /** Starts a new member (the caller fills points and along). */
  reset(): void {
    this.uniform = true;
  }

  /** Metres along the key strand where point j reads. */
  arc(key: KeyStrandSampling, j: number): number {
    return (this.along[j]! / (key.fine - 1)) * key.length;
  }

  /** The points were spread again (a cut): `along` no longer steps evenly. */
  relaid(): void {
    this.uniform = false;
  }
}
