import { headFingerprint } from '../geometry/head/headFingerprint';
import { headKey, type HeadMesh } from '../geometry/head/HeadMesh';
import type { Distribution, HairStyle } from '../model/HairStyle';
import { setWispParams } from '../model/ops';
import type { CameraViewName } from '../render/cameraViews';
import { StudioScene, type RenderSettings } from '../render/StudioScene';
import { loadRenderPreferences, saveRenderPreferences } from '../io/renderPreferences';
import { RenderPanel } from '../ui/RenderPanel';
import { Viewport } from '../render/Viewport';
import { StatusBar } from '../ui/StatusBar';
import { Toolbar, type ToolbarItem } from '../ui/Toolbar';
import { HairClient } from '../worker/HairClient';
import { Editor } from '../editor/Editor';
import { AXIS_NAMES, EditorState } from '../editor/EditorState';
import { EditSession } from '../editor/EditSession';
import type { HistorySnapshot } from '../editor/History';
import { densityAt } from '../model/density';
import { renameStyle, setDensity, setHairParams } from '../model/ops';
import { EditorOverlay } from '../render/EditorOverlay';
import { HelpOverlay } from '../ui/HelpOverlay';
import { Notice } from '../ui/Notice';
import { WispPanel } from '../ui/WispPanel';
import { editCommands } from './editCommands';
import { IdleTracker } from './IdleTracker';
import { StyleStore } from './StyleStore';

export interface StudioElements {
  readonly viewport: HTMLElement;
  readonly toolbar: HTMLElement;
  /** The styling tools' bar. */
  readonly tools: HTMLElement;
  readonly status: HTMLElement;
  readonly panels: HTMLElement;
}

/** What the studio shows right now, in plain data (read by the UI and by tests). */
export interface StudioState {
  readonly head: {
    readonly key: string;
    /** headFingerprint(): equal wherever the same head version is built. */
    readonly fingerprint: string;
    readonly vertices: number;
    readonly triangles: number;
    readonly scalpTriangles: number;
  };
  readonly style: { readonly name: string; readonly wisps: number };
  readonly hair: { readonly wisps: number; readonly strands: number; readonly points: number; readonly inWorker: boolean };
  readonly scalpTint: boolean;
  readonly camera: { position: [number, number, number]; target: [number, number, number] };
  readonly frames: number;
}

/** What the studio gets from outside. */
export interface StudioOptions {
  /** The file commands (open, save, share) that lead the top toolbar. */
  readonly documentItems: readonly ToolbarItem[];
}

/** The studio: a head with hair in a viewport, and the commands that act on what is shown. */
export class Studio {
  readonly idle = new IdleTracker();
  readonly viewport: Viewport;
  readonly store: StyleStore;
  readonly hairClient: HairClient;
  readonly scene: StudioScene;
  private readonly renderPanel: RenderPanel;
  private readonly toolbar: Toolbar;
  readonly editorState = new EditorState();
  readonly session: EditSession;
  readonly editor: Editor;
  readonly notice: Notice;
  private readonly toolsBar: Toolbar;
  private readonly wispPanel: WispPanel;
  private readonly help: HelpOverlay;
  private readonly overlay = new EditorOverlay();
  private readonly status: StatusBar;
  /** Called as each wisp's new strands reach the renderer (benchmarks wait on it). */
  readonly strandsArrived = new Set<(wispId: string) => void>();

  /** Where the panels (render, wisp, imported things) stack. */
  readonly panelsElement: HTMLElement;

  constructor(
    elements: StudioElements,
    readonly head: HeadMesh,
    style: HairStyle,
    options: StudioOptions,
  ) {
    this.panelsElement = elements.panels;
    this.viewport = new Viewport(elements.viewport, this.idle);
    this.scene = new StudioScene(this.viewport, head);
    this.scene.apply(loadRenderPreferences());
    this.renderPanel = new RenderPanel(elements.panels, this.scene.settings, (changes) => this.setRenderSettings(changes));
    this.viewport.afterDraw.push(() => this.showRenderStats());

    this.store = new StyleStore(style);
    this.notice = new Notice(elements.viewport.parentElement ?? elements.viewport);
    this.viewport.contextLost.push(() => this.notice.show('The graphics context was lost; the view comes back when the browser restores it. Your style is kept.'));
    this.viewport.contextRestored.push(() => this.notice.show('The view is back.'));
    this.session = new EditSession(this.store, head, this.editorState, (m) => this.notice.show(m));
    this.viewport.scene.add(this.overlay.group);
    this.editor = new Editor(head, this.editorState, this.session, {
      container: elements.viewport,
      canvas: this.viewport.renderer.domElement,
      camera: this.viewport.camera,
      headModel: this.scene.headModel,
      overlay: this.overlay,
      redraw: () => this.viewport.frames.request(),
      setInteracting: (on) => this.scene.setInteracting(on),
    }, (m) => this.notice.show(m));
    this.viewport.beforeDraw.push(() => this.overlay.fitToCamera(this.viewport.camera, this.viewport.renderer.domElement.clientHeight || 1));
    // The gizmo's arrows keep their screen length as the camera moves.
    this.viewport.controls.addEventListener('change', () => {
      if (this.editorState.point !== null) this.editor.refresh();
    });
    this.hairClient = new HairClient(head, this.idle, (wispId, strands) => {
      this.scene.hair.setWisp(wispId, strands);
      for (const listener of this.strandsArrived) listener(wispId);
      this.showStatus();
      this.viewport.frames.request();
    }, (message) => {
      console.error(message);
      this.notice.show(message);
    });

    this.toolbar = new Toolbar(elements.toolbar, 'Hair Studio', [
      ...options.documentItems,
      'separator',
      {
        kind: 'choice',
        id: 'distribution',
        label: 'Offsets',
        title: "How member strands spread around each wisp's key strand: the paper's offsets keep a wisp's shape, Choe & Ko's make curved wisps wavy",
        options: () => [
          ...(this.distribution() === 'mixed' ? [{ value: 'mixed', label: 'Mixed' }] : []),
          { value: 'linear-offset', label: 'Linear (paper)' },
          { value: 'choe-ko', label: 'Choe & Ko' },
        ],
        value: () => this.distribution(),
        choose: (value) => {
          if (value === 'linear-offset' || value === 'choe-ko') this.setDistribution(value);
        },
      },
      'separator',
      {
        id: 'scalp',
        label: 'Tint',
        title: 'Tint the scalp: the triangles hair can grow on',
        key: 't',
        run: () => this.setScalpTint(!this.scene.headModel.showsScalp),
        pressed: () => this.scene.headModel.showsScalp,
      },
      {
        id: 'hair',
        label: 'Hair',
        title: 'Show or hide the hair',
        key: 'h',
        run: () => this.setHairVisible(!this.scene.hair.visible),
        pressed: () => this.scene.hair.visible,
      },
      'separator',
      { id: 'view-front', label: 'Front', title: 'View the head from the front', key: '1', run: () => this.setView('front') },
      { id: 'view-side', label: 'Side', title: 'View the head from its left side', key: '3', run: () => this.setView('side') },
      { id: 'view-back', label: 'Back', title: 'View the head from behind', key: '9', run: () => this.setView('back') },
      { id: 'view-top', label: 'Top', title: 'View the head from above', key: '7', run: () => this.setView('top') },
    ]);

    this.help = new HelpOverlay(elements.viewport.parentElement ?? elements.viewport, () => [...this.toolbar.shortcuts(), ...this.toolsBar.shortcuts()]);
    this.toolsBar = new Toolbar(elements.tools, 'Styling', editCommands(this.editor, () => this.help.toggle(), (m) => this.notice.show(m)));
    this.wispPanel = new WispPanel(elements.panels, {
      begin: (label) => this.session.begin(label),
      end: () => this.session.commit(),
      setWisp: (params) => {
        const ids = [...this.editorState.wisps];
        this.session.update((d) => ids.reduce((s, wispId) => setWispParams(s, { wispId, params }), d), ids);
      },
      setWispDensity: (density) => {
        const ids = new Set(this.editorState.wisps);
        this.session.update((d) => {
          const triangles = d.wisps.filter((w) => ids.has(w.id)).flatMap((w) => w.triangles);
          return triangles.length ? setDensity(d, { head, triangles, density }) : d;
        });
      },
      setHair: (params) => this.session.update((d) => setHairParams(d, { params })),
      rename: (name) => this.session.update((d) => renameStyle(d, { name })),
      setBrush: ({ radius, density }) => {
        if (radius !== undefined) this.editorState.brushRadius = radius;
        if (density !== undefined) this.editorState.brushDensity = density;
        this.editorState.changed();
      },
    });
    this.editorState.subscribe(() => this.showSelection());

    this.status = new StatusBar(elements.status);
    // The styling bar hangs just below the top bar, which wraps to more rows in narrow windows.
    const studio = elements.toolbar.parentElement;
    if (studio && typeof ResizeObserver !== 'undefined') {
      new ResizeObserver(() => studio.style.setProperty('--toolbar-bottom', `${elements.toolbar.offsetTop + elements.toolbar.offsetHeight}px`)).observe(elements.toolbar);
    }
    this.store.subscribe((next) => this.showStyle(next));
    this.showStyle(style);
  }

  /** Replaces the whole style (opening a preset or a file): undo starts again from it. */
  openStyle(style: HairStyle): void {
    this.store.set(style);
    this.session.reset(style);
    this.toolbar.refresh();
  }

  /** The work kept from last time, with its undo and redo steps. */
  restoreHistory(snapshot: HistorySnapshot<HairStyle>): void {
    this.session.restore(snapshot);
    this.toolbar.refresh();
  }


  /** The offset distribution every wisp uses, or 'mixed'. */
  distribution(): Distribution | 'mixed' {
    const kinds = new Set(this.store.current.wisps.map((w) => w.params.distribution));
    return kinds.size === 1 ? [...kinds][0]! : kinds.size === 0 ? 'linear-offset' : 'mixed';
  }

  /** Sets the offset distribution of every wisp (one new document). */
  setDistribution(distribution: Distribution): void {
    this.session.apply('Offset distribution', (style) => {
      for (const wisp of style.wisps) style = setWispParams(style, { wispId: wisp.id, params: { distribution } });
      return style;
    });
    this.toolbar.refresh();
  }

  /** Changes how the hair is drawn, and remembers it for next time. */
  setRenderSettings(changes: Partial<RenderSettings>): void {
    this.scene.apply(changes);
    saveRenderPreferences(this.scene.settings);
  }

  setScalpTint(on: boolean): void {
    this.scene.headModel.setScalpTint(on);
    this.toolbar.refresh();
    this.viewport.frames.request();
  }

  setHairVisible(on: boolean): void {
    this.scene.hair.visible = on;
    this.toolbar.refresh();
    this.viewport.frames.request();
  }

  setView(name: CameraViewName): void {
    this.viewport.setView(name);
  }

  state(): StudioState {
    const counts = this.scene.hair.counts();
    return {
      head: {
        key: headKey(this.head),
        fingerprint: headFingerprint(this.head),
        vertices: this.head.positions.length / 3,
        triangles: this.head.indices.length / 3,
        scalpTriangles: this.head.scalpTriangles.length,
      },
      style: { name: this.store.current.name, wisps: this.store.current.wisps.length },
      hair: { ...counts, inWorker: this.hairClient.inWorker },
      scalpTint: this.scene.headModel.showsScalp,
      camera: this.viewport.cameraState(),
      frames: this.viewport.frames.frames,
    };
  }

  private showStyle(style: HairStyle): void {
    this.toolbar.refresh();
    this.showSelection();
    this.scene.hair.setColour(style.hair.colour);
    this.scene.hair.setStrandWidth(style.hair.strandWidth);
    this.hairClient.update(style);
    this.showStatus();
    this.viewport.frames.request();
  }

  private showRenderStats(): void {
    const counts = this.scene.hair.counts();
    const memory = this.scene.hairMemory();
    const timing = [...this.viewport.timer.latest()].map(([name, ms]) => `${name} ${ms.toFixed(1)}`).join(', ');
    this.renderPanel.showStats({
      strands: counts.strands.toLocaleString('en'),
      segments: (counts.points - counts.strands).toLocaleString('en'),
      drawnAs: this.scene.hair.primitive === 'lines' ? 'lines (under a pixel wide)' : 'ribbons',
      gpuMemory: `${(memory.bytes / 1048576).toFixed(1)} MB, ${memory.perPoint.toFixed(1)} B/point`,
      timing: `${timing}${this.viewport.timer.onGpu ? ' (GPU)' : ' (CPU)'}`,
    });
  }

  /** The selection changed (or the document under it): overlay, panels, toolbar, status. */
  private showSelection(): void {
    this.editor.refresh();
    this.toolsBar.refresh();
    const style = this.store.current;
    const first = this.editorState.wisp ? style.wisps.find((w) => w.id === this.editorState.wisp) : undefined;
    this.wispPanel.show({
      wisp: first ? { ...first.params, density: densityAt(style.density, first.triangles[0]!) } : null,
      hair: style.hair,
      name: style.name,
      brush: { radius: this.editorState.brushRadius, density: this.editorState.brushDensity },
    });
    this.showStatus();
  }

  /** What is selected, in words: shown in the status bar. */
  selectionSummary(): string {
    const s = this.editorState;
    const tool = { style: 'Style', comb: 'Comb', scalp: 'Scalp', density: 'Density brush' }[s.tool];
    const parts = [`${tool} tool`];
    if (s.wisps.length === 1) parts.push(`wisp ${s.wisps[0]}`);
    else if (s.wisps.length > 1) parts.push(`${s.wisps.length} wisps`);
    if (s.point !== null) parts.push(`point ${s.point} · moves along the ${AXIS_NAMES[s.axis]}`);
    if (s.triangles.size > 0) parts.push(`${s.triangles.size} triangles selected`);
    if (s.symmetry) parts.push('symmetry on');
    return parts.join(' · ');
  }

  private showStatus(): void {
    const { head } = this;
    const counts = this.scene.hair.counts();
    const segments = counts.points - counts.strands;
    const style = this.store.current;
    this.status.show(
      `${this.selectionSummary()} — ${style.name || 'Untitled'} · ${style.wisps.length} wisps · ${counts.strands.toLocaleString('en')} strands, ` +
        `${segments.toLocaleString('en')} segments · ${head.id}, ${(head.indices.length / 3).toLocaleString('en')} triangles`,
    );
  }
}
