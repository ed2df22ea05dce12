import { affine, type Affine } from './importedHeadPlacement';

/**
 * A person's correction to where an imported head is placed, on top of
 * the placement found from its shape (its cranium's width matched to the
 * mannequin's, its mirror plane on x = 0): a size relative to that, and a
 * shift up and forward. Not sideways: the head's mirror plane stays on the
 * studio's (Mirror and Symmetry reflect across x = 0).
 */
export interface HeadAdjust {
  /** Times the fitted size (1: as fitted). */
  readonly size: number;
  /** m up (+y). */
  readonly raise: number;
  /** m toward the face (+z). */
  readonly forward: number;
}

export const UNADJUSTED: HeadAdjust = { size: 1, raise: 0, forward: 0 };

/** What a person may ask: half to twice the fitted size, a tenth of a metre up, down, forward or back. */
export const HEAD_ADJUST_LIMITS = { minSize: 0.5, maxSize: 2, maxShift: 0.1 } as const;

/** The steps kept: a tenth of a per cent of size, a tenth of a millimetre of shift (the head's id names them exactly). */
const SIZE_STEP = 1e-3;
const SHIFT_STEP = 1e-4;

/** `adjust` within the limits and on the kept steps; null where a value is not a finite number. */
export function checkedAdjust(adjust: { size: unknown; raise: unknown; forward: unknown }): HeadAdjust | null {
  const { size, raise, forward } = adjust;
  if (typeof size !== 'number' || typeof raise !== 'number' || typeof forward !== 'number') return null;
  if (![size, raise, forward].every(Number.isFinite)) return null;
  const { minSize, maxSize, maxShift } = HEAD_ADJUST_LIMITS;
  const step = (value: number, by: number, lo: number, hi: number): number => Math.round(Math.min(hi, Math.max(lo, value)) / by) * by;
  return { size: step(size, SIZE_STEP, minSize, maxSize), raise: step(raise, SHIFT_STEP, -maxShift, maxShift), forward: step(forward, SHIFT_STEP, -maxShift, maxShift) };
}

export function isUnadjusted(adjust: HeadAdjust): boolean {
  return adjust.size === 1 && adjust.raise === 0 && adjust.forward === 0;
}

/** The part of a head's id that names its adjustment ('' when there is none): another adjustment is another head. */
export function adjustIdSuffix(adjust: HeadAdjust): string {
  if (isUnadjusted(adjust)) return '';
  const n = (value: number, by: number): string => String(Math.round(value / by));
  return `-a${n(adjust.size, SIZE_STEP)}_${n(adjust.raise, SHIFT_STEP)}_${n(adjust.forward, SHIFT_STEP)}`;
}

/** The adjustment as a similarity: scaled by `size` about `centre` (the cranium's), then shifted. */
export function adjustMatrix(adjust: HeadAdjust, centre: readonly [number, number, number]): Affine {
  const k = adjust.size;
  const shift = [0, adjust.raise, adjust.forward];
  return affine([k, 0, 0, 0, k, 0, 0, 0, k], [0, 1, 2].map((c) => centre[c]! * (1 - k) + shift[c]!));
}
