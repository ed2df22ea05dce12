import type { CameraViewName } from '../render/cameraViews';
import { HairGenerator } from '../model/HairGenerator';
import type { HairParams, HairStyle, WispId, WispParams } from '../model/HairStyle';
import { setHairParams, setWispParams } from '../model/ops';
import { validateStyle } from '../model/validateStyle';
import { benchHeadBuild, benchWispRoundtrip } from './bench/benchInPage';
import { benchBrushDab, type BrushDabRun } from './bench/brushBench';
import { benchDensityDab } from './bench/densityBench';
import { benchEditUpdate } from './bench/editBench';
import { benchModifierDrag } from './bench/modifierBench';
import { renderBench as benchRender } from './bench/renderBench';
import { benchSelectFrame, type SelectFrameRun } from './bench/selectBench';
import { editorTestHandle, type EditorTestHandle } from './editorTestHandle';
import type { GroomUp } from '../io/groom/groomPlacement';
import { GROOM_KEY } from '../app/groomFiles';
import { renderTestHandle, type RenderTestHandle } from './renderTestHandle';
import type { Studio, StudioState } from '../app/Studio';

/**
 * `window.__hair`, present in development and test builds only: the browser
 * tests drive and read the studio through it instead of sleeping.
 */
export interface StudioTestHandle {
  /** Settles when the latest boot has finished (with or without a studio). */
  readonly ready: Promise<void>;
  /** Studios started on this page (a move to another head starts a new one, without loading the page). */
  readonly starts: number;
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
  /** The wisps whose new strands reached the renderer since the last call, in order of arrival (the first call starts listening and returns []). */
  takeStrandArrivals(): string[];
  /** Kills the hair worker and reports it failed, as the browser reports a crashed worker (no-op on the main-thread fallback). */
  crashWorker(): void;
  /** Hair workers started again after a crash. */
  workerRestarts(): number;
  /** Files, links and the kept session. */
  readonly documents: {
    /** The share link of the current style. */
    link(): Promise<string>;
    /** Whether the current style has changes not saved to a file. */
    unsaved(): boolean;
    /** Resolves once every committed change is written to the browser's storage. */
    whenSaved(): Promise<void>;
    /** The undo and redo steps held now, and the label of the step Undo would take back. */
    steps(): { undo: number; redo: number; undoLabel: string | null };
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
      /** Strands per cm² over the scalp the roots cover, and how many times the style's width they are drawn. */
      density: number;
      widthScale: number;
      /** Bounds of the strands as drawn (placed on the head), metres. */
      drawnBounds: { min: [number, number, number]; max: [number, number, number] } | null;
    } | null;
    /** Places the imported groom anew (scale per file unit, offset in metres); resolves when drawn. */
    placeGroom(scale: number, offset: readonly [number, number, number]): Promise<void>;
    /** Turns the imported groom to another file up axis ('+y', '-z', …) and turn (degrees), fitted again. */
    orientGroom(up: string, turn: number): Promise<void>;
    /** Shows the styled wisps beside the groom, or the groom alone. */
    showStyled(on: boolean): Promise<void>;
  };
  /** Painting the scalp of an imported head. */
  readonly scalp: {
    /** Paints (or erases) under a brush of `radiusMm` at a head point, as a drag there would. */
    paint(point: [number, number, number], radiusMm: number, erase: boolean): number;
    /** Keeps the painted scalp (the studio starts again on it); false with a message when the style would not fit it. */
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
    modifierDrag(moves: number): Promise<{ times: number[]; strands: number }>;
    /** Density dabs by pointer events on the style shown, and whole-scalp density changes, through the worker to the GPU: times in ms. */
    densityDab(dabs: number, regens: number): Promise<{ dab: number[]; full: number[]; strands: number }>;
    /** Scalp-tool clicks on the style shown, pointer event to frame done, against full redraws of the same view: times in ms. */
    selectFrame(clicks: number, fulls: number): Promise<SelectFrameRun>;
    /** Comb dabs touching about ten wisps of the style shown, pointer event to strands on the GPU: times in ms. */
    brushDab(dabs: number): Promise<BrushDabRun>;
    /** Frame and pass times of the hair shown now (see renderBench). */
    render(frames: number, withBaselines: boolean, fullOnly?: boolean): Record<string, number>;
  };
}

declare global {
  interface Window {
    __hair?: StudioTestHandle;
  }
}

/** Puts the handle on `window.__hair` (main.ts loads this module in development and test builds only). */
export function installTestHandle(boot: { ready(): Promise<void>; starts(): number }, studio: () => Studio | null, bootError: () => string | null): void {
  const need = (): Studio => {
    const s = studio();
    if (!s) throw new Error(bootError() ?? 'the studio has not started');
    return s;
  };
  const importedHead = (): Studio => {
    const s = need();
    if (!s.headRecord) throw new Error('the head is not an imported one: there is no scalp to paint');
    return s;
  };
  let mainThread: HairGenerator | null = null;
  let arrivals: string[] | null = null;
  window.__hair = {
    get ready() {
      return boot.ready();
    },
    get starts() {
      return boot.starts();
    },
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
      void s.documents.open(result.style, 'file', false);
      return null;
    },
    setHair: (params) => {
      need().session.apply('Hair', (d) => setHairParams(d, { params }));
    },
    setWispParams: (wispId, params) => {
      need().session.apply('Wisp', (d) => setWispParams(d, { wispId: wispId as WispId, params }));
    },
    wispPositions: (wispId) => {
      const positions = need().hair.wispPositions(wispId as WispId);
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
    takeStrandArrivals: () => {
      if (!arrivals) {
        arrivals = [];
        need().hair.onStrands((wispId) => arrivals!.push(wispId));
      }
      return arrivals.splice(0);
    },
    crashWorker: () => need().hair.crashWorker(),
    workerRestarts: () => need().hair.restarts,
    documents: {
      link: () => need().documents.link(),
      unsaved: () => need().documents.unsaved,
      whenSaved: () => need().documents.autosaver.whenSaved(),
      steps: () => {
        const snapshot = need().session.history.snapshot();
        return { undo: snapshot.undo.length, redo: snapshot.redo.length, undoLabel: snapshot.undo.at(-1)?.label ?? null };
      },
    },
    interchange: {
      groom: () => {
        const g = need().interchange.groom;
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
          drawnStrands: need().hair.strandCount(GROOM_KEY),
          drawnBounds: need().hair.bounds(GROOM_KEY),
          styledShown: g.styledShown,
          density: g.density,
          widthScale: g.widthScale,
        };
      },
      placeGroom: async (scale, offset) => (await need().interchange.grooms()).place({ scale, offset }),
      orientGroom: async (up, turn) => (await need().interchange.grooms()).orient(up as GroomUp, turn),
      showStyled: async (on) => (await need().interchange.grooms()).showStyled(on),
    },
    scalp: {
      paint: (point, radiusMm, erase) => {
        const mask = importedHead().editor.scalpMask;
        mask.radius = radiusMm / 1000;
        mask.erase = erase;
        mask.paint(point);
        return mask.scalpTriangles();
      },
      apply: () => {
        const s = importedHead();
        return s.heads.applyScalp(s.headRecord!, s.editor.scalpMask, s.store.current);
      },
    },
    render: renderTestHandle(need),
    editor: editorTestHandle(need),
    bench: {
      headBuild: benchHeadBuild,
      firstFrameAt: () => studio()?.viewport.frames.firstFrameAt ?? null,
      wispRoundtrip: (runs) => benchWispRoundtrip(need().head, runs),
      editUpdate: (moves) => benchEditUpdate(need(), moves),
      modifierDrag: (moves) => benchModifierDrag(need(), moves),
      densityDab: (dabs, regens) => benchDensityDab(need(), dabs, regens),
      selectFrame: (clicks, fulls) => benchSelectFrame(need(), clicks, fulls),
      brushDab: (dabs) => benchBrushDab(need(), dabs),
      render: (frames, withBaselines, fullOnly) => benchRender(need(), frames, withBaselines, fullOnly),
    },
  };
}
