/** Counts work in flight so that callers can wait until the studio is quiet (the app's idle tracker). */
export interface WorkTracker {
  /** Marks one piece of work as started; the returned function ends it. */
  begin(): () => void;
}

/**
 * Renders on demand: a request schedules one animation frame, however many
 * requests arrive before it; nothing runs while nothing changes.
 */
export class FrameScheduler {
  private endPending: (() => void) | null = null;
  private framesDrawn = 0;
  private firstFrameEnd: number | null = null;
  private suspended = false;

  constructor(
    private readonly draw: () => void,
    private readonly idle: WorkTracker,
  ) {}

  /** Asks for a frame; cheap to call from every event handler. */
  request(): void {
    if (this.endPending || this.suspended) return;
    this.endPending = this.idle.begin();
    requestAnimationFrame(this.tick);
  }

  /** Draws nothing until resume() (the GL context is lost: drawing would only advance our bookkeeping, not the picture). */
  suspend(): void {
    this.suspended = true;
  }

  /** Draws again, starting with a frame now. */
  resume(): void {
    this.suspended = false;
    this.request();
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
    this.endPending = null;
    try {
      if (this.suspended) return;
      this.draw();
      this.framesDrawn++;
      this.firstFrameEnd ??= performance.now();
    } finally {
      end?.();
    }
  };
}
