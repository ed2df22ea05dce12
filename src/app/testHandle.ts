import type { CameraViewName } from '../render/cameraViews';
import { HairGenerator } from '../model/HairGenerator';
import type { HairParams, HairStyle, WispId, WispParams } from '../model/HairStyle';
import { setHairParams, setWispParams } from '../model/ops';
import { validateStyle } from '../model/validateStyle';
import { benchHeadBuild, benchWispRoundtrip } from './benchInPage';
import { benchEditUpdate } from './editBench';
import { renderBench as benchRender } from './renderBench';
import { editorTestHandle, type EditorTestHandle } from './editorTestHandle';
import type { GroomUp } from '../io/groom/groomPlacement';
import { GROOM_KEY } from './GroomImport';
import type { Interchange } from './Interchange';
import type { ScalpPainting } from './ScalpPainting';
import { renderTestHandle, type RenderTestHandle } from './renderTestHandle';
import type { Documents } from './Documents';
import type { Studio, StudioState } from './Studio';

/**
 * `window.__hair`, present in development and test builds only: the browser
 * tests drive and read the studio through it instead of sleeping.
 */
export interface StudioTestHandle {
  /** Settles when boot has finished (with or without a studio). */
  readonly ready: Promise<void>;
  /** Resolves once every pending frame, worker job and upload is done. */
  whenIdle(): Promise<void>;
  /** The studio's state, or null where it could not start (see `bootError`). */
  state(): StudioState | null;
  /** The message shown when the studio could not start, else null. */
  bootError(): string | null;
  /** `gl.getError()` of the studio's context (0 is no error). */
  glError(): number;
  setView(name: CameraViewName): void;
  setScalpTint(on: boolean): void;
  /** The current style document. */
  style(): HairStyle;
  /** Opens a style document (validated as a file would be); returns the validator's message on failure. */
  openStyle(doc: unknown): string | null;
  /** Changes global hair parameters of the current style. */
  setHair(params: Partial<HairParams>): void;
  /** Changes one wisp's parameters (the setWispParams op). */
  setWispParams(wispId: string, params: Partial<WispParams>): void;
  /** The positions the renderer holds for a wisp (as received from the worker), or null. */
  wispPositions(wispId: string): number[] | null;
  /** The same wisp generated on this thread by the same model code. */
  wispPositionsOnMainThread(wispId: string): number[];
  /** Kills the hair worker and reports it failed, as the browser reports a crashed worker (no-op on the main-thread fallback). */
  crashWorker(): void;
  /** Hair workers started again after a crash. */
  workerRestarts(): number;
  /** Files, links and the kept session. */
  readonly documents: {
    /** The share link of the current style. */
    link(): string;
    /** Whether the current style has changes not saved to a file. */
    unsaved(): boolean;
    /** Resolves once every committed change is written to the browser's storage. */
    whenSaved(): Promise<void>;
    /** The undo and redo steps held now. */
    steps(): { undo: number; redo: number };
  };
  /** Imported grooms and exports. */
  readonly interchange: {
    /** The imported groom now, or null. */
    groom(): {
      file: string;
      format: string;
      strands: number;
      points: number;
      unit: string;
      up: string;
      turn: number;
      scale: number;
      offset: [number, number, number];
      drawnStrands: number;
      styledShown: boolean;
      /** Bounds of the strands as drawn (placed on the head), metres. */
      drawnBounds: { min: [number, number, number]; max: [number, number, number] } | null;
    } | null;
    /** Places the imported groom anew (scale per file unit, offset in metres); resolves when drawn. */
    placeGroom(scale: number, offset: readonly [number, number, number]): Promise<void>;
    /** Turns the imported groom to another file up axis ('+y', '-z', …) and turn (degrees), fitted again. */
    orientGroom(up: string, turn: number): Promise<void>;
    showStyled(on: boolean): void;
  };
  /** Painting the scalp of an imported head. */
  readonly scalp: {
    /** Paints (or erases) under a brush of `radiusMm` at a head point, as a drag there would. */
    paint(point: [number, number, number], radiusMm: number, erase: boolean): number;
    /** Keeps the painted scalp (the page starts again on it); false with a message when the style would not fit it. */
    apply(): Promise<boolean>;
  };
  /** Renderer probes: synthetic strands, read-backs, counters. */
  readonly render: RenderTestHandle;
  /** Editor probes: selection, gizmo, screen positions. */
  readonly editor: EditorTestHandle;
  /** Benchmarks run inside the page (`npm run bench`): times in ms. */
  readonly bench: {
    /** Builds the mannequin `runs` times; each build's duration. */
    headBuild(runs: number): number[];
    /** performance.now() at the end of the first frame, or null before it. */
    firstFrameAt(): number | null;
    /** A 1,000-strand wisp regenerated through the real worker after each move: times in ms. */
    wispRoundtrip(runs: number): Promise<{ times: number[]; strands: number }>;
    /** A control point of a 1,000-strand wisp dragged by pointer events: ms from each move to its strands on the GPU. */
    editUpdate(moves: number): Promise<{ times: number[]; strands: number }>;
    /** Frame and pass times of the hair shown now (see renderBench). */
    render(frames: number, withBaselines: boolean, fullOnly?: boolean): Record<string, number>;
  };
}

declare global {
  interface Window {
    __hair?: StudioTestHandle;
  }
}

export function testHandleEnabled(): boolean {
  return import.meta.env.DEV || import.meta.env.MODE === 'test';
}

export function installTestHandle(
  ready: Promise<void>,
  studio: () => Studio | null,
  bootError: () => string | null,
  documents: () => Documents | null,
  interchange: () => Interchange | null,
  scalpPainting: () => ScalpPainting | null = () => null,
): void {
  const painting = (): ScalpPainting => {
    const p = scalpPainting();
    if (!p) throw new Error('the head is not an imported one: there is no scalp to paint');
    return p;
  };
  const exchange = (): Interchange => {
    const i = interchange();
    if (!i) throw new Error(bootError() ?? 'the studio has not started');
    return i;
  };
  const docs = (): Documents => {
    const d = documents();
    if (!d) throw new Error(bootError() ?? 'the studio has not started');
    return d;
  };
  const need = (): Studio => {
    const s = studio();
    if (!s) throw new Error(bootError() ?? 'the studio has not started');
    return s;
  };
  let mainThread: HairGenerator | null = null;
  window.__hair = {
    ready,
    whenIdle: () => studio()?.idle.whenIdle() ?? Promise.resolve(),
    state: () => studio()?.state() ?? null,
    bootError,
    glError: () => need().viewport.renderer.getContext().getError(),
    setView: (name) => need().setView(name),
    setScalpTint: (on) => need().setScalpTint(on),
    style: () => need().store.current,
    openStyle: (doc) => {
      const s = need();
      const result = validateStyle(doc, s.head);
      if (!result.ok) return result.error.message;
      const d = documents();
      if (d) void d.open(result.style, 'file', false);
      else s.openStyle(result.style);
      return null;
    },
    setHair: (params) => {
      need().session.apply('Hair', (d) => setHairParams(d, { params }));
    },
    setWispParams: (wispId, params) => {
      need().session.apply('Wisp', (d) => setWispParams(d, { wispId: wispId as WispId, params }));
    },
    wispPositions: (wispId) => {
      const positions = need().scene.hair.wispPositions(wispId);
      return positions ? Array.from(positions) : null;
    },
    wispPositionsOnMainThread: (wispId) => {
      const s = need();
      const style = s.store.current;
      const wisp = style.wisps.find((w) => w.id === wispId);
      if (!wisp) throw new Error(`no wisp ${wispId}`);
      mainThread ??= new HairGenerator(s.head);
      mainThread.setRootSettings({ density: style.density, densityScale: style.hair.densityScale, seed: style.hair.seed });
      return Array.from(mainThread.generateWisp(wisp, style.hair).positions);
    },
    crashWorker: () => need().hairClient.crashWorker(),
    workerRestarts: () => need().hairClient.restarts,
    documents: {
      link: () => docs().link(),
      unsaved: () => docs().unsaved,
      whenSaved: () => docs().autosaver.whenSaved(),
      steps: () => {
        const snapshot = need().session.history.snapshot();
        return { undo: snapshot.undo.length, redo: snapshot.redo.length };
      },
    },
    interchange: {
      groom: () => {
        const g = exchange().groom.state;
        if (!g) return null;
        return {
          file: g.file,
          format: g.summary.format,
          strands: g.summary.strandCount,
          points: g.summary.pointCount,
          unit: g.placement.unit,
          up: g.placement.up,
          turn: g.placement.turn,
          scale: g.placement.scale,
          offset: [...g.placement.offset] as [number, number, number],
          drawnStrands: need().scene.hair.strandCount(GROOM_KEY),
          drawnBounds: (() => {
            const box = need().scene.hair.wispBox(GROOM_KEY);
            return box ? { min: box.min.toArray(), max: box.max.toArray() } : null;
          })(),
          styledShown: g.styledShown,
        };
      },
      placeGroom: (scale, offset) => exchange().groom.place({ scale, offset }),
      orientGroom: (up, turn) => exchange().groom.orient(up as GroomUp, turn),
      showStyled: (on) => exchange().groom.showStyled(on),
    },
    scalp: {
      paint: (point, radiusMm, erase) => {
        const p = painting();
        p.radius = radiusMm / 1000;
        p.erase = erase;
        p.paint(point);
        return p.scalpTriangles();
      },
      apply: () => painting().applyHere(),
    },
    render: renderTestHandle(need),
    editor: editorTestHandle(need),
    bench: {
      headBuild: benchHeadBuild,
      firstFrameAt: () => studio()?.viewport.frames.firstFrameAt ?? null,
      wispRoundtrip: (runs) => benchWispRoundtrip(need().head, runs),
      editUpdate: (moves) => benchEditUpdate(need(), moves),
      render: (frames, withBaselines, fullOnly) => benchRender(need(), frames, withBaselines, fullOnly),
    },
  };
}
