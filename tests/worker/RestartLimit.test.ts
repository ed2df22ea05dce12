import { describe, expect, it } from 'vitest';
import { RestartLimit } from '../../src/worker/RestartLimit';

describe('the worker restart limit', () => {
  it('allows three restarts within a minute, refuses the fourth, and allows again once the first is a minute old', () => {
    let now = 0;
    const limit = new RestartLimit(3, 60_000, () => now);
    expect([limit.take(), (now = 10_000, limit.take()), (now = 20_000, limit.take())]).toEqual([true, true, true]);
    now = 59_999;
    expect(limit.take()).toBe(false);
    // A refusal is not a restart: it does not push the window on.
    now = 60_000;
    expect(limit.take()).toBe(true);
    expect(limit.take()).toBe(false);
    now = 70_000;
    expect(limit.take()).toBe(true);
  });
});
