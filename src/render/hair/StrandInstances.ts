import { hash32 } from '../../geometry/random';
import { PREVIEW_FRACTION } from '../../model/HairGenerator';
import type { SlotRange } from './StrandSlots';

/** Where one wisp's strands sit in the instance lists: [start, start + count) of all, of the preview. */
export interface InstanceSpan {
  readonly start: number;
  readonly count: number;
  readonly previewStart: number;
  readonly previewCount: number;
}

/**
 * The per-instance lists the hair is drawn from: for every strand shown,
 * its slot in the strand texture and its row in the taper table, and the
 * same for the preview subset: a grown wisp's leading strands (the
 * generator puts its preview strands first, so a stroke grows and uploads
 * only them), and of strands from elsewhere those whose slot hashes below
 * PREVIEW_FRACTION, stable while slots stay. Each wisp's strands are one
 * run in each list, so a wisp that changes taper row is rewritten in place.
 * Pure bookkeeping (no GPU).
 */
export class StrandInstances<Key> {
  slots = new Float32Array(1024);
  tapers = new Float32Array(1024);
  previewSlots = new Float32Array(1024);
  previewTapers = new Float32Array(1024);
  count = 0;
  previewCount = 0;
  private readonly spans = new Map<Key, InstanceSpan>();

  /** Lists every shown wisp's strands again, in slot-map order. */
  rebuild(ranges: Iterable<[Key, SlotRange]>, shown: (key: Key) => boolean, rowOf: (key: Key) => number, leadingOf: (key: Key) => number | undefined = () => undefined): void {
    const entries = [...ranges].filter(([key]) => shown(key));
    let total = 0;
    for (const [, range] of entries) total += range.count;
    if (this.slots.length < total) {
      const size = Math.ceil(total * 1.25);
      this.slots = new Float32Array(size);
      this.tapers = new Float32Array(size);
      this.previewSlots = new Float32Array(size);
      this.previewTapers = new Float32Array(size);
    }
    this.spans.clear();
    let n = 0;
    let k = 0;
    for (const [key, range] of entries) {
      const row = rowOf(key);
      const start = n;
      const previewStart = k;
      const leading = leadingOf(key);
      for (let s = 0; s < range.count; s++) {
        const slot = range.start + s;
        this.slots[n] = slot;
        this.tapers[n++] = row;
        if (leading !== undefined ? s < leading : hash32(slot) / 4294967296 < PREVIEW_FRACTION) {
          this.previewSlots[k] = slot;
          this.previewTapers[k++] = row;
        }
      }
      this.spans.set(key, { start, count: n - start, previewStart, previewCount: k - previewStart });
    }
    this.count = n;
    this.previewCount = k;
  }

  /** Gives a listed wisp's strands another taper row, in place; returns where they are, or null when the wisp is not listed. */
  retag(key: Key, row: number): InstanceSpan | null {
    const span = this.spans.get(key);
    if (!span) return null;
    this.tapers.fill(row, span.start, span.start + span.count);
    this.previewTapers.fill(row, span.previewStart, span.previewStart + span.previewCount);
    return span;
  }
}
