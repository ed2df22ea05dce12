import GUI from 'lil-gui';

/** The anti-aliasing modes the panel offers (the renderer's; the app's wiring checks they agree). */
export type AntiAliasing = 'none' | 'box' | 'gaussian' | 'fxaa' | 'ssaa2' | 'ssaa2-gaussian' | 'msaa4';

/** The render settings the panel shows and changes. */
export interface RenderPanelSettings {
  readonly shading: 'kajiya-kay' | 'marschner';
  readonly shadows: boolean;
  readonly placement: 'uniform' | 'deep';
  readonly build: 'mrt' | 'four-pass';
  readonly antiAliasing: AntiAliasing;
  /** Radians. */
  readonly keyLight: { readonly azimuth: number; readonly elevation: number };
}

/** Where the statistics come from: read after every frame drawn. */
export interface RenderStatsSource {
  read(): RenderStats;
  subscribe(listener: () => void): () => void;
}

/** Numbers the stats folder shows (read after every frame). */
export interface RenderStats {
  strands: string;
  segments: string;
  /** How the strands are drawn now: ribbons, or 1-pixel lines when all are under a pixel wide. */
  drawnAs: string;
  gpuMemory: string;
  timing: string;
}

const AA_LABELS: Record<string, AntiAliasing> = {
  None: 'none',
  'Box filter': 'box',
  'Gaussian filter': 'gaussian',
  FXAA: 'fxaa',
  '2× supersampling': 'ssaa2',
  '2× supersampling + Gaussian': 'ssaa2-gaussian',
  'MSAA 4×': 'msaa4',
};

const DEGREES = 180 / Math.PI;

/**
 * The render panel (lil-gui): the shading model, shadows, their layers, anti-aliasing, the key
 * light's direction, and live statistics. It only reads and reports
 * settings; the studio applies them.
 */
export class RenderPanel {
  private readonly gui: GUI;
  private readonly model: {
    shading: RenderPanelSettings['shading'];
    shadows: boolean;
    placement: string;
    build: string;
    antiAliasing: AntiAliasing;
    azimuth: number;
    elevation: number;
  };
  private readonly stats: RenderStats = { strands: '', segments: '', drawnAs: '', gpuMemory: '', timing: '' };
  private readonly statControllers: Array<{ updateDisplay(): unknown }> = [];

  /** `shadowsUnavailable`: why this GPU draws no shadows (null where it does): the shadow controls are then shown off and disabled, with the reason. */
  constructor(
    container: HTMLElement,
    settings: RenderPanelSettings,
    stats: RenderStatsSource,
    onChange: (changes: Partial<RenderPanelSettings>) => void,
    shadowsUnavailable: string | null = null,
  ) {
    this.gui = new GUI({ container, title: 'Render' });
    this.gui.domElement.id = 'render-panel';
    // On a narrow window the panel starts folded, leaving the view to the head.
    if (window.innerWidth < 800) this.gui.close();
    this.model = {
      shading: settings.shading,
      shadows: settings.shadows && shadowsUnavailable === null,
      placement: settings.placement,
      build: settings.build,
      antiAliasing: settings.antiAliasing,
      azimuth: Math.round(settings.keyLight.azimuth * DEGREES),
      elevation: Math.round(settings.keyLight.elevation * DEGREES),
    };
    const light = (): void =>
      onChange({ keyLight: { azimuth: this.model.azimuth / DEGREES, elevation: this.model.elevation / DEGREES } });
    this.gui
      .add(this.model, 'shading', { 'Kajiya-Kay': 'kajiya-kay', 'Marschner (physically based)': 'marschner' })
      .name('Shading')
      .onChange((v: RenderPanelSettings['shading']) => onChange({ shading: v }));
    this.gui.add(this.model, 'antiAliasing', AA_LABELS).name('Anti-aliasing').onChange((v: AntiAliasing) => onChange({ antiAliasing: v }));
    const shadowFolder = this.gui.addFolder('Shadows');
    const shadowControls = [
      shadowFolder.add(this.model, 'shadows').name('Self-shadowing').onChange((v: boolean) => onChange({ shadows: v })),
      shadowFolder
        .add(this.model, 'placement', { 'Opacity maps': 'uniform', 'Deep opacity maps': 'deep' })
        .name('Layers')
        .onChange((v: RenderPanelSettings['placement']) => onChange({ placement: v })),
      shadowFolder
        .add(this.model, 'build', { 'One pass (MRT)': 'mrt', 'Four passes': 'four-pass' })
        .name('16 layers in')
        .onChange((v: RenderPanelSettings['build']) => onChange({ build: v })),
    ];
    if (shadowsUnavailable !== null) {
      for (const control of shadowControls) control.disable();
      const note = document.createElement('p');
      note.className = 'panel-note';
      note.textContent = shadowsUnavailable;
      shadowFolder.$children.prepend(note);
    }
    const lightFolder = this.gui.addFolder('Key light');
    lightFolder.add(this.model, 'azimuth', -180, 180, 1).name('Around (°)').onChange(light);
    lightFolder.add(this.model, 'elevation', -30, 89, 1).name('Height (°)').onChange(light);
    const statsFolder = this.gui.addFolder('Statistics');
    // Refreshed by showStats() after each frame: lil-gui's listen() would poll every animation frame.
    this.statControllers.push(
      statsFolder.add(this.stats, 'strands').name('Strands').disable(),
      statsFolder.add(this.stats, 'segments').name('Segments').disable(),
      statsFolder.add(this.stats, 'drawnAs').name('Drawn as').disable(),
      statsFolder.add(this.stats, 'gpuMemory').name('Hair GPU memory').disable(),
      statsFolder.add(this.stats, 'timing').name('ms per pass').disable(),
    );
    stats.subscribe(() => {
      Object.assign(this.stats, stats.read());
      for (const controller of this.statControllers) controller.updateDisplay();
    });
  }

  dispose(): void {
    this.gui.destroy();
  }
}
