import { headFingerprint } from '../geometry/head/headFingerprint';
import { headKey, type HeadMesh } from '../geometry/head/HeadMesh';
import type { Distribution, HairStyle } from '../model/HairStyle';
import { setWispParams } from '../model/ops';
import type { PresetEntry } from '../io/presets';
import type { CameraViewName } from '../render/cameraViews';
import { StudioScene, type RenderSettings } from '../render/StudioScene';
import { loadRenderPreferences, saveRenderPreferences } from '../io/renderPreferences';
import { RenderPanel } from '../ui/RenderPanel';
import { Viewport } from '../render/Viewport';
import { StatusBar } from '../ui/StatusBar';
import { Toolbar } from '../ui/Toolbar';
import { HairClient } from '../worker/HairClient';
import { IdleTracker } from './IdleTracker';
import { StyleStore } from './StyleStore';

export interface StudioElements {
  readonly viewport: HTMLElement;
  readonly toolbar: HTMLElement;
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

/** What the studio needs from outside to switch styles. */
export interface StudioOptions {
  readonly presets: readonly PresetEntry[];
  /** Opens a built-in style by id (the studio shows it when it arrives). */
  readonly openPreset: (id: string) => void;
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
  private readonly status: StatusBar;
  private presetId = '';

  constructor(
    elements: StudioElements,
    readonly head: HeadMesh,
    style: HairStyle,
    private readonly options: StudioOptions,
  ) {
    this.viewport = new Viewport(elements.viewport, this.idle);
    this.scene = new StudioScene(this.viewport, head);
    this.scene.apply(loadRenderPreferences());
    this.renderPanel = new RenderPanel(elements.panels, this.scene.settings, (changes) => this.setRenderSettings(changes));
    this.viewport.afterDraw.push(() => this.showRenderStats());

    this.store = new StyleStore(style);
    this.hairClient = new HairClient(head, this.idle, (wispId, strands) => {
      this.scene.hair.setWisp(wispId, strands);
      this.showStatus();
      this.viewport.frames.request();
    });

    this.toolbar = new Toolbar(elements.toolbar, 'Hair Studio', [
      {
        kind: 'choice',
        id: 'style',
        label: 'Style',
        title: 'Open a built-in style',
        options: () => [
          ...(this.presetId === '' ? [{ value: '', label: this.store.current.name || 'Untitled' }] : []),
          ...this.options.presets.map((p) => ({ value: p.id, label: p.name })),
        ],
        value: () => this.presetId,
        choose: (id) => this.options.openPreset(id),
      },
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
        label: 'Scalp',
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

    this.status = new StatusBar(elements.status);
    this.store.subscribe((next) => this.showStyle(next));
    this.showStyle(style);
  }

  /** Replaces the whole style (opening a preset or a file). `presetId` names a built-in one. */
  openStyle(style: HairStyle, presetId = ''): void {
    this.presetId = presetId;
    this.store.set(style);
    this.toolbar.refresh();
  }

  /** The offset distribution every wisp uses, or 'mixed'. */
  distribution(): Distribution | 'mixed' {
    const kinds = new Set(this.store.current.wisps.map((w) => w.params.distribution));
    return kinds.size === 1 ? [...kinds][0]! : kinds.size === 0 ? 'linear-offset' : 'mixed';
  }

  /** Sets the offset distribution of every wisp (one new document). */
  setDistribution(distribution: Distribution): void {
    let style = this.store.current;
    for (const wisp of style.wisps) style = setWispParams(style, { wispId: wisp.id, params: { distribution } });
    this.store.set(style);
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
      gpuMemory: `${(memory.bytes / 1048576).toFixed(1)} MB, ${memory.perPoint.toFixed(1)} B/point`,
      timing: `${timing}${this.viewport.timer.onGpu ? ' (GPU)' : ' (CPU)'}`,
    });
  }

  private showStatus(): void {
    const { head } = this;
    const counts = this.scene.hair.counts();
    const segments = counts.points - counts.strands;
    const style = this.store.current;
    this.status.show(
      `${style.name || 'Untitled'} · ${style.wisps.length} wisps · ${counts.strands.toLocaleString('en')} strands, ` +
        `${segments.toLocaleString('en')} segments · mannequin, ${(head.indices.length / 3).toLocaleString('en')} triangles`,
    );
  }
}
