import { beforeAll, describe, expect, it, vi } from 'vitest';
import type { ScalpPicker } from '../../src/editor/ScalpPicker';
import type { ScreenSpace } from '../../src/editor/ScreenSpace';
import { groomBrushes } from '../../src/editor/tools/groomBrushes';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import type { HairStyle } from '../../src/model/HairStyle';
import { line, smoothMediumFromTheLeft, toolHarness } from './toolHarness';

// Counts the key strands sampled, while sampling them as ever.
const sampled = vi.hoisted(() => ({ count: 0 }));
vi.mock('../../src/geometry/spline/sampleByArcLength', async (importOriginal) => {
  const real = await importOriginal<typeof import('../../src/geometry/spline/sampleByArcLength')>();
  return {
    ...real,
    sampleByArcLength: (...args: Parameters<typeof real.sampleByArcLength>) => {
      sampled.count++;
      return real.sampleByArcLength(...args);
    },
  };
});

/**
 * A stroke's dab finds the key strands the dab before it reshaped already
 * sampled when the page had a moment between them, and combs them exactly
 * as it would have sampled them itself.
 */
let head: HeadMesh;
let picker: ScalpPicker;
let screen: ScreenSpace;
let preset: HairStyle;
beforeAll(() => {
  ({ head, picker, screen, preset } = smoothMediumFromTheLeft());
});

/** Over the side of the head, above the ear, from the back toward the face. */
const STROKE = line(230, 150, 170, 150, 12);
/** What the page does between pointer moves when it is idle: its idle tasks run. */
const idleMoment = (): Promise<void> => new Promise((resolve) => setTimeout(resolve, 5));

/** A comb stroke; with `pauses`, a moment of idle page between its moves. Returns the document and the strands its moves sampled. */
async function comb(pauses: boolean): Promise<{ style: HairStyle; sampledInMoves: number }> {
  const h = toolHarness(head, picker, screen, preset);
  h.c.state.brushRadius = 0.015;
  h.c.state.brushStrength = 0.8;
  const tool = groomBrushes(h.c).comb;
  let sampledInMoves = 0;
  expect(tool.down(STROKE[0]!)).toBe(true);
  for (const p of STROKE.slice(1)) {
    if (pauses) await idleMoment();
    const before = sampled.count;
    tool.move(p);
    sampledInMoves += sampled.count - before;
  }
  tool.up();
  await idleMoment();
  return { style: h.store.current, sampledInMoves };
}

describe('a comb stroke with idle moments between its dabs', () => {
  it('makes exactly the document a stroke with none makes, and its dabs sample no strand themselves', async () => {
    // The preset's own strands sampled once first: each stroke below then samples only what it reshapes.
    await comb(false);
    const rushed = await comb(false);
    const paused = await comb(true);
    expect(paused.style.wisps).toEqual(rushed.style.wisps);
    expect(paused.style.wisps).not.toEqual(preset.wisps);
    // Without pauses every dab samples the strands the one before it reshaped, for picking and for its reach; with them those are ready.
    expect(rushed.sampledInMoves).toBeGreaterThan(0);
    expect(paused.sampledInMoves).toBe(0);
  });
});
