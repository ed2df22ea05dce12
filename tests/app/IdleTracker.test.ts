import { describe, expect, it } from 'vitest';
import { IdleTracker } from '../../src/app/IdleTracker';

describe('idle tracker', () => {
  it('is idle with nothing pending', async () => {
    await expect(new IdleTracker().whenIdle()).resolves.toBeUndefined();
  });

  it('waits for every piece of work, including work started as another ends', async () => {
    const idle = new IdleTracker();
    const endFirst = idle.begin();
    let resolved = false;
    void idle.whenIdle().then(() => {
      resolved = true;
    });
    endFirst();
    const endSecond = idle.begin(); // chained, in the same task
    await new Promise((r) => setTimeout(r, 5));
    expect(resolved).toBe(false);
    endSecond();
    endSecond(); // ending twice counts once
    await new Promise((r) => setTimeout(r, 5));
    expect(resolved).toBe(true);
    expect(idle.busy).toBe(false);
  });
});
