/** Counts work in flight so that callers can wait until the studio is quiet (the app's idle tracker). */
export interface WorkTracker {
  /** Marks one piece of work as started; the returned function ends it. */
  begin(): () => void;
}

/**
 * Renders on demand: a request schedules one animation frame, however many
 * requests arrive before it; nothing runs while nothing changes. A plain
 * request lets the frame draw only what changed (see FrameChanges: the
 * brush ring following the pointer draws the handles alone over the kept
 * hair); `requestFull` makes it draw everything again.
 */
export class FrameScheduler {
  private endPending: (() => void) | null = null;
  private fullPending = false;
  private framesDrawn = 0;
  private firstFrameEnd: number | null = null;
  private suspended = false;

  /** `draw(full)`: `full` when a frame must draw everything again, whatever it sees changed. */
  constructor(
    private readonly draw: (full: boolean) => void,
    private readonly idle: WorkTracker,
  ) {}

  /** Asks for a frame that draws what changed; cheap to call from every event handler. */
  request(): void {
    if (this.endPending || this.suspended) return;
    this.endPending = this.idle.begin();
    requestAnimationFrame(this.tick);
  }

  /** Asks for a frame that draws everything again (what it would keep is gone or cannot be trusted). */
  requestFull(): void {
    this.fullPending = true;
    this.request();
  }

  /** Draws nothing until resume() (the GL context is lost: drawing would only advance our bookkeeping, not the picture). */
  suspend(): void {
    this.suspended = true;
  }

  /** Draws again, starting with a full frame now. */
  resume(): void {
    this.suspended = false;
    this.requestFull();
  }

  /** Frames drawn since start: lets tests see that an idle studio draws nothing. */
  get frames(): number {
    return this.framesDrawn;
  }

  /** performance.now() when the first frame was drawn: how long the studio took to show something. */
  get firstFrameAt(): number | null {
    return this.firstFrameEnd;
  }

  private readonly tick = (): void => {
    const end = this.endPending;
    const full = this.fullPending;
    this.endPending = null;
    try {
      if (this.suspended) return;
      this.fullPending = false;
      this.draw(full);
      this.framesDrawn++;
      this.firstFrameEnd ??= performance.now();
    } finally {
      end?.();
    }
  };
}
