import type { KeyStrandSampling } from '../sampleKeyStrand';

/**
 * One member strand while its wisp's modifiers work on it: its points, in
 * place in the wisp's output (the root first, never moved), where along the key strand each point
 * reads (a fractional fine-sample index: the key strand's
 * rotation-minimising frame there — the styling frame's scalp normal carried
 * along the strand, and the perpendicular to it and the tangent — is where
 * modifiers displace it). Reused from member to member: no allocation per strand.
 */
export class MemberStrand {
  /** The wisp's output, which the member is written into; its points start at `first` (xyz each). */
  points: Float32Array = new Float32Array(0);
  first = 0;
  /** Per point: fractional index into the key strand's fine samples. */
  readonly along: Float64Array;
  /** Whether `along` steps evenly (j × along[1]): lets the periodic modifiers step their angle instead of calling sin and cos per point. */
  uniform = true;

  constructor(readonly count: number) {
    this.along = new Float64Array(count);
  }

  /** Starts a new member, written at float `first` of `points` (the caller fills along). */
  reset(points: Float32Array, first: number): void {
    this.points = points;
    this.first = first;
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
