/**
 * Counts work in flight (frames, worker jobs, uploads) so that callers, and
 * the browser tests, can wait until the studio is quiet instead of sleeping.
 */
export class IdleTracker {
  private pending = 0;
  private waiters: Array<() => void> = [];
  private checkScheduled = false;

  /** Marks one piece of work as started; call the returned function once when it ends. */
  begin(): () => void {
    this.pending++;
    let ended = false;
    return () => {
      if (ended) return;
      ended = true;
      this.pending--;
      if (this.pending === 0) this.scheduleCheck();
    };
  }

  get busy(): boolean {
    return this.pending > 0;
  }

  /** Resolves once nothing is pending (work that chains more work counts as one). */
  whenIdle(): Promise<void> {
    if (this.pending === 0 && !this.checkScheduled) return Promise.resolve();
    return new Promise((resolve) => {
      this.waiters.push(resolve);
    });
  }

  // Wait one task before declaring quiet: work often schedules its successor
  // right after it ends (a frame after an upload, a job after a reply).
  private scheduleCheck(): void {
    if (this.checkScheduled) return;
    this.checkScheduled = true;
    setTimeout(() => {
      this.checkScheduled = false;
      if (this.pending > 0) return;
      const waiters = this.waiters;
      this.waiters = [];
      for (const resolve of waiters) resolve();
    }, 0);
  }
}
