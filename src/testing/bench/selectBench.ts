import type { Studio } from '../../app/Studio';
import { gpuFinish } from './gpu';
import { firePointer, scalpPixel } from './scalpPixel';

/** What the select benchmark measured: ms per click and per full redraw, and what the clicks drew. */
export interface SelectFrameRun {
  readonly select: number[];
  readonly full: number[];
  /** Scalp triangles the last click selected. */
  readonly triangles: number;
  /** Times the hair was drawn during all the clicks' frames (0: the clicks drew the head and the handles only). */
  readonly hairDrawsInClicks: number;
}

/**
 * `edit.select_frame_ms` and `edit.full_frame_ms`: a Scalp-tool click
 * (pointer-down and -up on the canvas, through the real tool) selecting a
 * patch of the style shown, from the pointer-down to its frame drawn and
 * done on the GPU; against a full redraw of the same view (hair, head and
 * handles) timed the same way, request to GPU done. Clicks alternate
 * between two patches, so each one paints new marks; rounds interleave
 * clicks and full redraws, so a shared machine's drift falls on both.
 * Drawing is what is measured here: frames run as they do for the user.
 */
export async function benchSelectFrame(studio: Studio, clicks: number, fulls: number): Promise<SelectFrameRun> {
  const { viewport, editor, editorState: state } = studio;
  const renderer = viewport.renderer;
  editor.setTool('scalp');
  state.setTriangles([]);
  await studio.idle.whenIdle();
  const places = [scalpPixel(studio, 0), scalpPixel(studio, 3)];
  const select: number[] = [];
  const full: number[] = [];
  let hairDrawsInClicks = 0;
  const click = async (k: number): Promise<number> => {
    const at = places[k % 2]!;
    gpuFinish(renderer);
    const before = state.triangles.size > 0 ? [...state.triangles][0] : -1;
    const hairBefore = viewport.layerDraws.hair;
    const start = performance.now();
    firePointer(studio, 'pointerdown', at, 11);
    firePointer(studio, 'pointerup', at, 11);
    await studio.idle.whenIdle();
    gpuFinish(renderer);
    const ms = performance.now() - start;
    hairDrawsInClicks += viewport.layerDraws.hair - hairBefore;
    if (state.triangles.size === 0 || [...state.triangles][0] === before) throw new Error('the click selected nothing new: it missed the scalp');
    return ms;
  };
  const redraw = async (): Promise<number> => {
    gpuFinish(renderer);
    const start = performance.now();
    viewport.frames.requestFull();
    await studio.idle.whenIdle();
    gpuFinish(renderer);
    return performance.now() - start;
  };
  try {
    // Warm-up: the first frames compile what the layers draw with.
    await click(1);
    await redraw();
    hairDrawsInClicks = 0;
    for (let i = 0; i < Math.max(clicks, fulls); i++) {
      if (i < clicks) select.push(await click(i));
      if (i < fulls) full.push(await redraw());
    }
    return { select, full, triangles: state.triangles.size, hairDrawsInClicks };
  } finally {
    state.setTriangles([]);
    editor.setTool('style');
    await studio.idle.whenIdle();
  }
}
