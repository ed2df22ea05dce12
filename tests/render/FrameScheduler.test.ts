import { afterEach, describe, expect, it, vi } from 'vitest';
import { IdleTracker } from '../../src/app/IdleTracker';
import { FrameScheduler } from '../../src/render/FrameScheduler';

/** Animation frames that run when the test says so. */
function frames() {
  const queued: Array<() => void> = [];
  vi.stubGlobal('requestAnimationFrame', (run: () => void) => queued.push(run));
  return { queued, run: () => queued.splice(0).forEach((f) => f()) };
}

afterEach(() => {
  vi.unstubAllGlobals();
});

describe('the frame scheduler while the GL context is lost', () => {
  it('draws nothing while suspended, yet the studio goes quiet; resuming draws one frame', async () => {
    const raf = frames();
    const idle = new IdleTracker();
    let drawn = 0;
    const scheduler = new FrameScheduler(() => drawn++, idle);
    // A frame already asked for when the context goes: it is skipped, not drawn.
    scheduler.request();
    scheduler.suspend();
    scheduler.request();
    raf.run();
    await idle.whenIdle();
    expect(drawn).toBe(0);
    expect(scheduler.frames).toBe(0);
    expect(raf.queued).toHaveLength(0);

    scheduler.resume();
    expect(idle.busy).toBe(true);
    raf.run();
    await idle.whenIdle();
    expect(drawn).toBe(1);
    expect(scheduler.frames).toBe(1);
  });
});

describe('the frame scheduler asked for frames', () => {
  it('draws one frame for many requests; a full one when any of them asked for it; resuming draws a full one', async () => {
    const raf = frames();
    const idle = new IdleTracker();
    const drawn: boolean[] = [];
    const scheduler = new FrameScheduler((full) => drawn.push(full), idle);
    scheduler.request();
    scheduler.request();
    raf.run();
    scheduler.request();
    scheduler.requestFull();
    scheduler.request();
    raf.run();
    expect(drawn).toEqual([false, true]);
    scheduler.request();
    raf.run();
    expect(drawn, 'a full request is used up by its frame').toEqual([false, true, false]);
    scheduler.suspend();
    scheduler.resume();
    raf.run();
    await idle.whenIdle();
    expect(drawn).toEqual([false, true, false, true]);
  });
});
