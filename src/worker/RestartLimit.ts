/**
 * How often a crashed hair worker may be started again: at most `limit`
 * restarts within any `windowMs`. A worker that keeps dying (a bad build, a
 * style that crashes it every time) would otherwise be restarted forever,
 * regenerating the whole head each time; past the limit the client stops
 * trying and generates on the main thread instead.
 */
export class RestartLimit {
  private readonly times: number[] = [];

  constructor(
    private readonly limit = 3,
    private readonly windowMs = 60_000,
    private readonly now: () => number = () => performance.now(),
  ) {}

  /** Records a restart if one is still allowed; false once the limit is reached within the window. */
  take(): boolean {
    const now = this.now();
    while (this.times.length > 0 && now - this.times[0]! >= this.windowMs) this.times.shift();
    if (this.times.length >= this.limit) return false;
    this.times.push(now);
    return true;
  }
}
