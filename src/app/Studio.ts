import { headFingerprint } from '../geometry/head/headFingerprint';
import { pointBounds } from '../io/groom/groomBounds';
import { headKey, type HeadMesh } from '../geometry/head/HeadMesh';
import type { HairStyle, WispId } from '../model/HairStyle';
import type { HeadRecord } from '../io/head/headRecord';
import type { LocalStore } from '../io/localStore';
import type { PresetEntry } from '../io/presets';
import type { SavedSession } from '../io/savedSession';
import type { CameraViewName } from '../render/cameraViews';
import { NO_FLOAT_TARGETS } from '../render/colourTargets';
import { EditorOverlay } from '../render/EditorOverlay';
import { loadRenderPreferences, saveRenderPreferences } from '../render/renderPreferences';
import { StudioScene, type RenderSettings } from '../render/StudioScene';
import { Viewport } from '../render/Viewport';
import { Editor } from '../editor/Editor';
import { EditorState } from '../editor/EditorState';
import { EditSession } from '../editor/EditSession';
import { rememberToolPreferences } from '../editor/toolPreferences';
import { HelpOverlay } from '../ui/HelpOverlay';
import { Notice } from '../ui/Notice';
import { RenderPanel, type RenderStats } from '../ui/RenderPanel';
import { StatusBar } from '../ui/StatusBar';
import { Toolbar } from '../ui/Toolbar';
import { ModifierStackPanel } from '../ui/ModifierStackPanel';
import { keepWheelForScrolling } from '../ui/panelWheel';
import { WispPanel } from '../ui/WispPanel';
import { Documents } from './Documents';
import { editCommands } from './editCommands';
import { FileDrop } from './FileDrop';
import { GroomKeeper } from './GroomKeeper';
import { HairFlow } from './HairFlow';
import type { LoadedHead } from './HeadLibrary';
import { HeadSwitch } from './HeadSwitch';
import { IdleTracker } from './IdleTracker';
import { showImportedHead } from './ImportedHeadPanel';
import { Interchange } from './Interchange';
import { gpuMemoryText, statusText } from './statusText';
import { StyleStore } from './StyleStore';
import { viewCommands } from './viewCommands';
import { modifierPanelActions, modifierPanelSource } from './modifierPanelWiring';
import { wispPanelActions, wispPanelSource } from './wispPanelWiring';

export interface StudioElements {
  /** The whole studio (files dropped anywhere on it open). */
  readonly root: HTMLElement;
  readonly viewport: HTMLElement;
  readonly toolbar: HTMLElement;
  /** The styling tools' bar. */
  readonly tools: HTMLElement;
  readonly status: HTMLElement;
  readonly panels: HTMLElement;
}

/** What the studio starts with: the head, the first style, the built-in styles, the browser's storage and the work kept there. */
export interface StudioStart {
  readonly loaded: LoadedHead;
  readonly initial: HairStyle;
  readonly presets: readonly PresetEntry[];
  readonly localStore: LocalStore;
  readonly restored: SavedSession | null;
  /**
   * Starts the studio again from the work kept in the browser (after it
   * moved to another head or scalp): by default the page loads again; the
   * app builds a new studio in its place instead.
   */
  readonly restart?: () => void;
}

/** What the studio shows right now, in plain data (read by the tests). */
export interface StudioState {
  readonly head: {
    readonly key: string;
    /** headFingerprint(): equal wherever the same head version is built. */
    readonly fingerprint: string;
    readonly vertices: number;
    readonly triangles: number;
    readonly scalpTriangles: number;
    /** m: the head's extent along x, y and z. */
    readonly size: readonly [number, number, number];
  };
  readonly style: { readonly name: string; readonly wisps: number };
  readonly hair: { readonly wisps: number; readonly strands: number; readonly points: number; readonly inWorker: boolean };
  readonly scalpTint: boolean;
  readonly camera: { position: [number, number, number]; target: [number, number, number] };
  readonly frames: number;
}

/**
 * The composition root: builds every part of the studio once and wires
 * them in their constructors, each part given the narrow interface it needs
 * (request a frame, say something, open a style) rather than the others'
 * insides. Nothing is patched on afterwards.
 */
export class Studio {
  readonly head: HeadMesh;
  /** The imported head's record (null on the mannequin). */
  readonly headRecord: HeadRecord | null;
  readonly idle = new IdleTracker();
  readonly viewport: Viewport;
  readonly scene: StudioScene;
  readonly store: StyleStore;
  readonly hair: HairFlow;
  readonly editorState = new EditorState();
  readonly session: EditSession;
  readonly editor: Editor;
  readonly notice: Notice;
  readonly documents: Documents;
  readonly heads: HeadSwitch;
  readonly interchange: Interchange;
  /** Ends every listener the studio put on the window, the page and the elements it was given (see dispose). */
  private readonly lifetime = new AbortController();
  private readonly teardown: Array<() => void> = [];

  constructor(elements: StudioElements, start: StudioStart) {
    const head = (this.head = start.loaded.head);
    this.headRecord = start.loaded.record;
    const overlayParent = elements.viewport.parentElement ?? elements.viewport;
    const signal = this.lifetime.signal;
    this.keepElementsOf(elements, overlayParent);
    const notify = (message: string): void => this.notice.show(message);
    const requestFrame = (): void => this.viewport.frames.request();

    this.viewport = new Viewport(elements.viewport, this.idle);
    this.scene = new StudioScene(this.viewport, head);
    this.scene.apply(loadRenderPreferences());
    this.notice = new Notice(overlayParent);
    this.viewport.contextLost.push(() => notify('The graphics context was lost; the view comes back when the browser restores it. Your style is kept.'));
    this.viewport.contextRestored.push(() => notify('The view is back.'));

    this.store = new StyleStore(start.initial);
    this.hair = new HairFlow(head, this.store, this.scene.hair, this.idle, requestFrame, notify, (on) => this.scene.holdPreview(on));
    this.session = new EditSession(this.store, head, this.editorState, notify);

    const canvas = this.viewport.renderer.domElement;
    // The brush and Fill settings of last time, and from now on remembered as they change.
    rememberToolPreferences(this.editorState);
    const overlay = new EditorOverlay(this.viewport.camera, () => canvas.clientHeight || 1);
    this.viewport.scene.add(overlay.group);
    this.viewport.beforeDraw.push(() => overlay.fitToCamera());
    this.editor = new Editor(
      head,
      this.editorState,
      this.session,
      {
        container: elements.viewport,
        canvas,
        camera: this.viewport.camera,
        handles: overlay,
        marks: this.scene.headModel,
        redraw: requestFrame,
        setInteracting: (on) => {
          // Growing only the preview strands while the preview is drawn; the hair flow holds it at the end until the rest are grown.
          this.hair.setPreview(on);
          this.scene.setInteracting(on);
        },
        wispBounds: (wispId) => this.hair.bounds(wispId as WispId),
        signal,
      },
      notify,
    );
    // The gizmo's arrows keep their screen length as the camera moves (a cut plane's handles their distance apart).
    this.viewport.controls.addEventListener('change', () => {
      if (this.editorState.point !== null || this.editor.cutPlane() !== null) this.editor.refresh();
    });

    this.documents = new Documents(
      {
        head,
        store: this.store,
        history: this.session.history,
        openStyle: (style) => this.session.open(style),
        restoreHistory: (snapshot) => this.session.restore(snapshot),
        notify,
        idle: this.idle,
        signal,
      },
      start.presets,
      start.localStore,
      start.restored,
    );
    const documents = this.documents;
    this.heads = new HeadSwitch(
      {
        unsaved: () => documents.unsaved,
        history: () => this.session.history.snapshot(),
        keepAndStop: (session) => documents.autosaver.replaceAndStop(session),
      },
      start.localStore,
      start.restart,
    );
    this.interchange = new Interchange({
      head,
      headFrame: start.loaded.report?.matrix ?? null,
      applyEdit: (label, edit) => this.session.apply(label, edit),
      wispArea: () => this.editorState.fillArea,
      panels: elements.panels,
      store: this.store,
      hair: this.hair,
      idle: this.idle,
      notify,
      clearNotice: () => this.notice.clear(),
      canvasSize: () => ({ width: canvas.width, height: canvas.height }),
      renderPng: async (request) => (await import('../render/exportPng')).renderViewToPng(this.viewport, request),
      switchHead: (imported) => this.heads.moveTo(imported.head, imported.record, imported.record.name),
      keeping: new GroomKeeper(start.localStore, notify, this.idle),
    });
    const interchange = this.interchange;
    // The groom imported on the last visit comes back with the work.
    void interchange.restoreKeptGroom(GroomKeeper.load(start.localStore));
    new FileDrop(
      elements.root,
      [
        { takes: (file) => interchange.takes(file), open: (file) => interchange.importFile(file) },
        { takes: () => true, open: (file) => documents.openFile(file) },
      ],
      signal,
    );

    // Toolbars and panels follow the document and the selection themselves.
    const changes = (listener: () => void): void => {
      this.store.subscribe(listener);
      this.editorState.subscribe(listener);
    };
    const topBar = new Toolbar(
      elements.toolbar,
      'Hair Studio',
      [
        ...documents.toolbarItems(),
        ...interchange.toolbarItems(),
        ...viewCommands({
          style: () => this.store.current,
          apply: (label, edit) => this.session.apply(label, edit),
          scalpTinted: () => this.scene.headModel.showsScalp,
          setScalpTint: (on) => this.setScalpTint(on),
          hairShown: () => this.scene.hair.visible,
          setHairShown: (on) => this.setHairVisible(on),
          setView: (name) => this.setView(name),
        }),
      ],
      changes,
      signal,
    );
    const help: HelpOverlay = new HelpOverlay(overlayParent, () => [...topBar.shortcuts(), ...stylingBar.shortcuts()], signal);
    const stylingBar = new Toolbar(elements.tools, 'Styling', editCommands(this.editor, () => help.toggle(), notify), changes, signal);

    keepWheelForScrolling(elements.panels);
    new RenderPanel(
      elements.panels,
      this.scene.settings,
      { read: () => this.renderStats(), subscribe: (listener) => this.onFrame(listener) },
      (c) => this.setRenderSettings(c),
      this.scene.shadowsAvailable ? null : NO_FLOAT_TARGETS,
    );
    new WispPanel(elements.panels, wispPanelSource(this.session, this.editorState), wispPanelActions(this.session, this.editorState, head), [
      (folder) => new ModifierStackPanel(folder, modifierPanelSource(this.session, this.editorState), modifierPanelActions(this.session, this.editorState, this.editor, notify)),
    ]);
    showImportedHead(elements.panels, start.loaded, this.editor, this.heads, () => this.store.current, notify);
    new StatusBar(elements.status, {
      text: () => statusText(this.editorState, this.store.current, this.hair.counts(), head, this.headRecord?.name ?? head.id),
      subscribe: (listener) => {
        const a = this.store.subscribe(listener);
        const b = this.editorState.subscribe(listener);
        const c = this.hair.onStrands(listener);
        return () => [a, b, c].forEach((off) => off());
      },
    });

    // The view and the styling bar start just below the top bar, which wraps to more rows in narrow windows.
    const barBottom = (): void => elements.root.style.setProperty('--toolbar-bottom', `${elements.toolbar.offsetTop + elements.toolbar.offsetHeight}px`);
    barBottom();
    if (typeof ResizeObserver !== 'undefined') {
      const observer = new ResizeObserver(barBottom);
      observer.observe(elements.toolbar);
      this.teardown.push(() => observer.disconnect());
    }
  }

  /**
   * Takes the studio down, so that another can be built in its place on the
   * same page (another head): its listeners end, its workers stop, its GL
   * context goes, and the elements it built leave the page. The work is
   * kept in the browser before this (HeadSwitch), as before a reload.
   */
  dispose(): void {
    this.lifetime.abort();
    this.viewport.frames.suspend();
    this.hair.dispose();
    this.scene.hair.dispose();
    this.viewport.dispose();
    for (const step of this.teardown.splice(0).reverse()) step();
  }

  /** What dispose() clears: the bars and panels it fills, and whatever it adds beside the view. */
  private keepElementsOf(elements: StudioElements, overlayParent: HTMLElement): void {
    const filled = [elements.toolbar, elements.tools, elements.status, elements.panels];
    const before = new Map([elements.root, overlayParent].map((parent) => [parent, new Set(parent.children)]));
    this.teardown.push(() => {
      for (const element of filled) element.replaceChildren();
      for (const [parent, kept] of before) for (const child of [...parent.children]) if (!kept.has(child) && !filled.includes(child as HTMLElement)) child.remove();
      elements.root.style.removeProperty('--toolbar-bottom');
    });
  }

  /** Changes how the hair is drawn, and remembers it for next time. */
  setRenderSettings(changes: Partial<RenderSettings>): void {
    this.scene.apply(changes);
    saveRenderPreferences(this.scene.settings);
  }

  setScalpTint(on: boolean): void {
    this.scene.headModel.setScalpTint(on);
    // The editor marks the wisps' triangles while the scalp is tinted.
    this.editor.refresh();
    this.viewport.frames.request();
  }

  setHairVisible(on: boolean): void {
    this.scene.hair.visible = on;
    this.viewport.frames.request();
  }

  setView(name: CameraViewName): void {
    this.viewport.setView(name);
  }

  state(): StudioState {
    const counts = this.hair.counts();
    return {
      head: {
        key: headKey(this.head),
        fingerprint: headFingerprint(this.head),
        vertices: this.head.positions.length / 3,
        triangles: this.head.indices.length / 3,
        scalpTriangles: this.head.scalpTriangles.length,
        size: headExtent(this.head.positions),
      },
      style: { name: this.store.current.name, wisps: this.store.current.wisps.length },
      hair: { ...counts, inWorker: this.hair.inWorker },
      scalpTint: this.scene.headModel.showsScalp,
      camera: this.viewport.cameraState(),
      frames: this.viewport.frames.frames,
    };
  }

  /** Told after every frame drawn. */
  private onFrame(listener: () => void): () => void {
    this.viewport.afterDraw.push(listener);
    return () => {
      const at = this.viewport.afterDraw.indexOf(listener);
      if (at >= 0) this.viewport.afterDraw.splice(at, 1);
    };
  }

  private renderStats(): RenderStats {
    const counts = this.hair.counts();
    const memory = this.scene.hairMemory();
    const timing = [...this.viewport.timer.latest()].map(([name, ms]) => `${name} ${ms.toFixed(1)}`).join(', ');
    return {
      strands: counts.strands.toLocaleString('en'),
      segments: (counts.points - counts.strands).toLocaleString('en'),
      drawnAs: this.scene.hair.primitive === 'lines' ? 'lines (under a pixel wide)' : 'ribbons',
      gpuMemory: gpuMemoryText(memory),
      timing: `${timing}${this.viewport.timer.onGpu ? ' (GPU)' : ' (CPU)'}`,
    };
  }
}

/** m: how far the head reaches along x, y and z. */
function headExtent(positions: Float32Array): [number, number, number] {
  const box = pointBounds(positions);
  return box ? [box.max[0] - box.min[0], box.max[1] - box.min[1], box.max[2] - box.min[2]] : [0, 0, 0];
}
