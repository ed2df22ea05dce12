/**
 * Whoever wants to know when hair generation is in flight (the studio's idle
 * tracker, which the browser tests wait on). Declared here so that the
 * worker shell depends on nothing above it; the app's IdleTracker fits.
 */
export interface WorkTracker {
  /** Marks one piece of work as started; the returned function ends it (once). */
  begin(): () => void;
}
