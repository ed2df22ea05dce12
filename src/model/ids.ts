import type { HairStyle, WispId } from './HairStyle';
import { LIMITS } from './limits';
import { WISP_ID_PATTERN } from './styleSchema';

const NUMBERED = /^w(\d+)$/;

/** True when `id` is a well-formed wisp id ([A-Za-z0-9_-], 1–64 characters); says nothing about whether a style uses it. */
export function isWispId(id: unknown): id is WispId {
  return typeof id === 'string' && id.length >= 1 && id.length <= LIMITS.wispIdLength && WISP_ID_PATTERN.test(id);
}

/**
 * The id for a new wisp: 'w' + one more than the largest number any 'w<n>'
 * id in the style uses ('w1' for the first). Deterministic, so replaying the
 * same ops gives the same ids. BigInt because a hand-edited file may hold
 * 'w' + 60 digits, where doubles would round and could collide.
 */
export function nextWispId(style: Pick<HairStyle, 'wisps'>): WispId {
  let largest = 0n;
  for (const wisp of style.wisps) {
    const match = NUMBERED.exec(wisp.id);
    if (!match) continue;
    const n = BigInt(match[1]!);
    if (n > largest) largest = n;
  }
  const id = `w${largest + 1n}`;
  if (id.length <= LIMITS.wispIdLength) return id as WispId;
  // Past 'w' + 63 nines the next number would be too long: take the smallest free one (at most wisps + 1).
  const used = new Set<string>(style.wisps.map((w) => w.id));
  let n = 1;
  while (used.has(`w${n}`)) n++;
  return `w${n}` as WispId;
}
