/**
 * An op was asked for something the document cannot hold (a triangle that
 * is not scalp, a root moved, a number out of limits). Ops throw it instead
 * of returning an invalid document; tools catch it, keep the previous
 * document and tell the person. `op` names the op, e.g. 'moveControlPoint'.
 */
export class OpError extends Error {
  override readonly name = 'OpError';
  constructor(
    readonly op: string,
    readonly reason: string,
  ) {
    super(`${op}: ${reason}`);
  }
}
