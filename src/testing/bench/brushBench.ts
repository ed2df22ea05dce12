import type { Studio } from '../../app/Studio';
import type { HairStyle, WispId } from '../../model/HairStyle';
import { strandsArrived } from './arrivals';
import { gpuFinish, hidePanels, settle } from './gpu';
import { firePointer, scalpPixelToward } from './scalpPixel';

/** What the brush benchmark measured: ms per dab, and what a dab changed. */
export interface BrushDabRun {
  readonly times: number[];
  /** ms per stroke's end: pointer-up to every strand of the wisps it changed grown in full and uploaded. */
  readonly releases: number[];
  /** Wisps one dab changed (the last). */
  readonly wisps: number;
  /** m: the brush radius that touched them. */
  readonly radius: number;
  readonly strands: number;
}

/** The brush radii tried, m, smallest first: the first whose dab changes `WISPS_WANTED` wisps or more is timed. */
const RADII = [0.008, 0.012, 0.016, 0.02, 0.025, 0.03, 0.035, 0.04, 0.045, 0.05];
const WISPS_WANTED = 10;
/** CSS px the pointer travels down the screen in a dab's stroke, in one move: several millimetres on the scalp, past the comb's spacing, so one move is one dab. */
const STROKE_PIXELS = 24;

/**
 * `edit.brush_dab_ms`: one Comb dab on the style shown, touching about ten
 * wisps, by pointer events on the canvas through the real tool, op, hair
 * client, worker and upload: a stroke begun (down, one move down the
 * screen: its first dab, untimed), then the next move down timed, from the
 * pointer event to every wisp that dab changed on the GPU (strands and
 * their per-point frames): the preview quarter a stroke draws, as for
 * edit.update_ms, and like it timed to those strands' arrival, not to the
 * studio's going idle after (the workers' "done" and a task of waiting);
 * the release times the rest grown as the stroke ends.
 * Timing a dab inside the stroke, as nearly all of
 * a stroke's dabs are, leaves out what only a stroke's start and end do
 * (Undo and Redo changing state, a page repaint each in software, let
 * finish before the timed move: see settle). Drawing
 * is left out, as for edit.update_ms: frames are held off and so are the
 * panels. Each stroke is undone, untimed, before the next. The tool is driven only by events, so the benchmark
 * follows whatever the Comb does inside.
 */
export async function benchBrushDab(studio: Studio, dabs: number): Promise<BrushDabRun> {
  const { viewport, editorState: state } = studio;
  const renderer = viewport.renderer;
  const radiusBefore = state.brushRadius;
  const unitBefore = state.brushRadiusUnit;
  // Radii on the head, so the wisps a dab touches do not depend on the window's size.
  state.brushRadiusUnit = 'scene';
  studio.editor.setTool('comb');
  await studio.idle.whenIdle();
  viewport.frames.suspend();
  const showPanels = hidePanels();
  // Up and to the front of the head: hair all round, as on the crown of a real head.
  const from = scalpPixelToward(studio, [0, 0.7, 0.7]);
  const mid = { x: from.x, y: from.y + STROKE_PIXELS };
  const to = { x: from.x, y: from.y + 2 * STROKE_PIXELS };
  /** Waits for the hair client's jobs (frames are held, so idle means the worker is done) and uploads what came back. */
  const uploaded = async (): Promise<void> => {
    await studio.idle.whenIdle();
    studio.scene.hair.prepare(renderer);
    gpuFinish(renderer);
  };
  const changedWisps = (before: HairStyle, after: HairStyle): WispId[] => {
    const old = new Map(before.wisps.map((w) => [w.id, w]));
    return after.wisps.filter((w) => old.get(w.id) !== w).map((w) => w.id);
  };
  // A dab as most of a stroke's dabs are: with the stroke under way.
  const dab = async (): Promise<{ ms: number; wisps: number; release: number }> => {
    const start = studio.store.current;
    firePointer(studio, 'pointerdown', from, 13);
    firePointer(studio, 'pointermove', mid, 13);
    await uploaded();
    const before = studio.store.current;
    // The stroke's first dab enabled Undo: its repaint is no part of the next dab.
    await settle(renderer);
    const t0 = performance.now();
    firePointer(studio, 'pointermove', to, 13);
    // The op ran in the event: what it changed is known now, and none of it can have arrived yet.
    const changed = changedWisps(before, studio.store.current);
    await strandsArrived(studio, changed);
    studio.scene.hair.prepare(renderer);
    gpuFinish(renderer);
    const ms = performance.now() - t0;
    await uploaded();
    const wisps = changed.length;
    // The stroke ends: the strands a stroke does not draw (all but the preview's) grow now.
    const r0 = performance.now();
    firePointer(studio, 'pointerup', to, 13);
    await uploaded();
    const release = performance.now() - r0;
    if (studio.store.current !== start) {
      studio.session.undo();
      await uploaded();
    }
    return { ms, wisps, release };
  };
  try {
    gpuFinish(renderer);
    let radius = RADII[0]!;
    let wisps = 0;
    for (radius of RADII) {
      state.brushRadius = radius;
      state.changed();
      wisps = (await dab()).wisps;
      if (wisps >= WISPS_WANTED) break;
    }
    if (wisps === 0) throw new Error('the comb changed nothing: the dab missed the hair');
    const times: number[] = [];
    const releases: number[] = [];
    for (let i = 0; i < dabs; i++) {
      const run = await dab();
      times.push(run.ms);
      releases.push(run.release);
      wisps = run.wisps;
    }
    return { times, releases, wisps, radius, strands: studio.hair.counts().strands };
  } finally {
    showPanels();
    viewport.frames.resume();
    state.brushRadius = radiusBefore;
    state.brushRadiusUnit = unitBefore;
    state.changed();
    studio.editor.setTool('style');
    await studio.idle.whenIdle();
  }
}
