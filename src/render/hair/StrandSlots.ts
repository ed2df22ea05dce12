/**
 * Where each wisp's strands live in the shared strand texture: a contiguous
 * run of strand slots per wisp, with room to grow, so that regenerating a
 * wisp rewrites its own run and nothing else. Pure bookkeeping (no GPU).
 */
export interface SlotRange {
  readonly start: number;
  readonly capacity: number;
  count: number;
}

/** Spare room given to a wisp's run, so small growth does not move it. */
const SLACK = 1.25;

export class StrandSlots<Key> {
  private readonly ranges = new Map<Key, SlotRange>();
  /** Free runs, sorted by start: [start, length]. */
  private free: Array<[number, number]> = [];
  private end = 0;

  /** Total slots in use or reserved (the texture must hold this many). */
  get size(): number {
    return this.end;
  }

  get(key: Key): SlotRange | undefined {
    return this.ranges.get(key);
  }

  entries(): IterableIterator<[Key, SlotRange]> {
    return this.ranges.entries();
  }

  /** A run for `count` strands of `key`: its old one if it still fits, else a new one (the old is freed). */
  place(key: Key, count: number): { range: SlotRange; moved: boolean } {
    const current = this.ranges.get(key);
    if (current && count <= current.capacity) {
      current.count = count;
      return { range: current, moved: false };
    }
    if (current) this.release(key);
    const capacity = Math.max(1, Math.ceil(count * SLACK));
    const range: SlotRange = { start: this.allocate(capacity), capacity, count };
    this.ranges.set(key, range);
    return { range, moved: true };
  }

  release(key: Key): void {
    const range = this.ranges.get(key);
    if (!range) return;
    this.ranges.delete(key);
    this.free.push([range.start, range.capacity]);
    this.free.sort((a, b) => a[0] - b[0]);
    // Merge neighbours; a free run at the end shrinks the used size.
    const merged: Array<[number, number]> = [];
    for (const run of this.free) {
      const last = merged[merged.length - 1];
      if (last && last[0] + last[1] === run[0]) last[1] += run[1];
      else merged.push([run[0], run[1]]);
    }
    const tail = merged[merged.length - 1];
    if (tail && tail[0] + tail[1] === this.end) {
      this.end = tail[0];
      merged.pop();
    }
    this.free = merged;
  }

  private allocate(capacity: number): number {
    // First fit among the freed runs, else at the end.
    for (let i = 0; i < this.free.length; i++) {
      const run = this.free[i]!;
      if (run[1] < capacity) continue;
      const start = run[0];
      run[0] += capacity;
      run[1] -= capacity;
      if (run[1] === 0) this.free.splice(i, 1);
      return start;
    }
    const start = this.end;
    this.end += capacity;
    return start;
  }
}
