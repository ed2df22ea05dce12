import type { Studio } from '../../app/Studio';
import type { WispId } from '../../model/HairStyle';

/**
 * Resolves once new strands of every wisp in `ids` have reached the
 * renderer: what the edit benchmarks time a move to, before the upload.
 * Call it before the move that sends them (arrivals come in later tasks).
 */
export function strandsArrived(studio: Studio, ids: readonly WispId[]): Promise<void> {
  const waiting = new Set(ids);
  if (waiting.size === 0) return Promise.resolve();
  return new Promise<void>((resolve) => {
    const off = studio.hair.onStrands((id) => {
      waiting.delete(id);
      if (waiting.size > 0) return;
      off();
      resolve();
    });
  });
}
