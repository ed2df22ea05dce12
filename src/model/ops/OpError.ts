import { sentence } from '../sentence';

/**
 * An op was asked for something the document cannot hold (a triangle that
 * is not scalp, a root moved, a number out of limits). Ops throw it instead
 * of returning an invalid document; tools catch it, keep the previous
 * document and tell the person. `op` names the op, e.g. 'moveControlPoint';
 * `reason` says exactly what was wrong (ids, triangles: for tests and
 * reports), `says` what the person is told, in their words (by default the
 * reason as a sentence).
 */
export class OpError extends Error {
  override readonly name = 'OpError';
  readonly says: string;

  constructor(
    readonly op: string,
    readonly reason: string,
    says?: string,
  ) {
    super(`${op}: ${reason}`);
    this.says = says ?? sentence(reason);
  }
}
