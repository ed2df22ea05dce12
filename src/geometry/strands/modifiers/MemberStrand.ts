/**
 * One member strand while its wisp's modifiers work on it, held as what
 * they change rather than as points: per point, where along the key strand
 * it reads (a fractional fine-sample index), how much of the member's own
 * offset from the key strand is left (`spread`: clump lowers it), and how
 * far it is displaced across the strand in the key strand's
 * rotation-minimising frame (`normal`: along the styling frame's scalp
 * normal carried down the strand; `binormal`: along the perpendicular to it
 * and the tangent). Its point j is
 *
 *   key(along) + spread × offset(along) + normal × N(along) + binormal × B(along),
 *
 * made once, after the whole stack (memberPath's memberPointAt): a modifier
 * adds to two numbers instead of reading a frame and writing a point, and
 * the frame is read once a point however many modifiers there are.
 * Reused from member to member: no allocation per strand.
 */
export class MemberStrand {
  /** Per point: fractional index into the key strand's fine samples. */
  readonly along: Float64Array;
  /** Per point: the share of the member's own offset from the key strand that is left (1 as the paper grows it). */
  readonly spread: Float64Array;
  /** Per point: metres along the frame's normal. */
  readonly normal: Float64Array;
  /** Per point: metres along the frame's binormal. */
  readonly binormal: Float64Array;
  /** The four per-point fields, in that order (what a cut relays together). */
  readonly fields: readonly Float64Array[];
  /** Whether `along` steps evenly (j × along[1]): lets the periodic modifiers step their angle instead of calling sin and cos per point. */
  uniform = true;

  constructor(readonly count: number) {
    this.along = new Float64Array(count);
    this.spread = new Float64Array(count);
    this.normal = new Float64Array(count);
    this.binormal = new Float64Array(count);
    this.fields = [this.along, this.spread, this.normal, this.binormal];
  }

  /** Starts a new member whose points read the key strand `step` fine samples apart, unmoved. */
  reset(step: number): void {
    const { along, spread, normal, binormal, count } = this;
    for (let j = 0; j < count; j++) {
      along[j] = j * step;
      spread[j] = 1;
      normal[j] = 0;
      binormal[j] = 0;
    }
    this.uniform = true;
  }

  /** The points were spread again (a cut): `along` no longer steps evenly. */
  relaid(): void {
    this.uniform = false;
  }
}
