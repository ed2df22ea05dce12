interface TimerQueryExtension {
  readonly TIME_ELAPSED_EXT: number;
  readonly GPU_DISJOINT_EXT: number;
}

/**
 * Times render passes: on the GPU with EXT_disjoint_timer_query_webgl2 where
 * the browser offers it (results arrive a frame or two later), otherwise as
 * CPU time around the pass's GL calls (which undercounts GPU work).
 */
export class PassTimer {
  private ext: TimerQueryExtension | null;
  private readonly pending: Array<{ name: string; query: WebGLQuery }> = [];
  private readonly results = new Map<string, number>();
  private open: WebGLQuery | null = null;

  constructor(private readonly gl: WebGL2RenderingContext) {
    this.ext = gl.getExtension('EXT_disjoint_timer_query_webgl2') as TimerQueryExtension | null;
  }

  /**
   * After a lost context came back: its queries died with it (asking about
   * them is an INVALID_OPERATION) and extensions must be enabled again.
   */
  restore(): void {
    this.ext = this.gl.getExtension('EXT_disjoint_timer_query_webgl2') as TimerQueryExtension | null;
    this.pending.length = 0;
    this.open = null;
  }

  /** Whether times are measured on the GPU. */
  get onGpu(): boolean {
    return this.ext !== null;
  }

  /** Runs `pass`, timing it under `name`. Passes may not nest. */
  time(name: string, pass: () => void): void {
    if (!this.ext || this.open) {
      const start = performance.now();
      pass();
      if (!this.ext) this.results.set(name, performance.now() - start);
      return;
    }
    const query = this.gl.createQuery();
    if (!query) {
      pass();
      return;
    }
    this.open = query;
    this.gl.beginQuery(this.ext.TIME_ELAPSED_EXT, query);
    try {
      pass();
    } finally {
      this.gl.endQuery(this.ext.TIME_ELAPSED_EXT);
      this.open = null;
      this.pending.push({ name, query });
    }
  }

  /** Latest time per pass, ms (collects GPU results that have arrived). */
  latest(): ReadonlyMap<string, number> {
    if (this.ext) {
      const disjoint = this.gl.getParameter(this.ext.GPU_DISJOINT_EXT) as boolean;
      while (this.pending.length > 0) {
        const { name, query } = this.pending[0]!;
        if (!this.gl.getQueryParameter(query, this.gl.QUERY_RESULT_AVAILABLE)) break;
        const nanoseconds = this.gl.getQueryParameter(query, this.gl.QUERY_RESULT) as number;
        if (!disjoint) this.results.set(name, nanoseconds / 1e6);
        this.gl.deleteQuery(query);
        this.pending.shift();
      }
    }
    return this.results;
  }
}
