import { describe, expect, it } from 'vitest';
import { PassTimer } from '../../src/render/PassTimer';

/**
 * Just enough of a WebGL2 context with timer queries to follow them: a query
 * from before a context loss is dead, and asking about it is an error.
 */
function fakeGl() {
  let contextNumber = 1;
  const asked: string[] = [];
  const ext = { TIME_ELAPSED_EXT: 0x88bf, GPU_DISJOINT_EXT: 0x8fbb };
  const gl = {
    QUERY_RESULT_AVAILABLE: 0x8867,
    QUERY_RESULT: 0x8866,
    getExtension: (name: string) => {
      asked.push(name);
      return name === 'EXT_disjoint_timer_query_webgl2' ? ext : null;
    },
    createQuery: () => ({ context: contextNumber }),
    beginQuery: () => undefined,
    endQuery: () => undefined,
    deleteQuery: () => undefined,
    getParameter: () => false,
    getQueryParameter: (query: { context: number }, parameter: number) => {
      if (query.context !== contextNumber) throw new Error('INVALID_OPERATION: a query of the lost context');
      return parameter === 0x8867 ? true : 2e6;
    },
  };
  return { gl: gl as unknown as WebGL2RenderingContext, asked, loseAndRestore: () => contextNumber++ };
}

describe('the pass timer across a lost context', () => {
  it('forgets the lost queries, enables its extension again and times the next pass', () => {
    const { gl, asked, loseAndRestore } = fakeGl();
    const timer = new PassTimer(gl);
    expect(timer.onGpu).toBe(true);
    timer.time('scene', () => undefined);
    loseAndRestore();
    timer.restore();
    expect(asked).toEqual(['EXT_disjoint_timer_query_webgl2', 'EXT_disjoint_timer_query_webgl2']);
    expect(timer.latest().size).toBe(0);
    timer.time('scene', () => undefined);
    expect(timer.latest().get('scene')).toBe(2);
  });
});
