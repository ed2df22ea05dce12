import GUI from 'lil-gui';
import { HEAD_ADJUST_LIMITS, type HeadAdjust } from '../geometry/head/headAdjust';
import { SIGNED_AXES, TURNS, type HeadOrientation } from '../geometry/head/headOrientation';

/** What the Head panel shows about an imported head. */
export interface HeadPanelInfo {
  readonly file: string;
  readonly triangles: number;
  readonly scalpTriangles: number;
  /** Mirror on, or why it is off. */
  readonly mirror: string;
  readonly scale: number;
  /** How the file's axes were stood up. */
  readonly orientation: HeadOrientation;
  /** The person's size and shift on top of the placement found. */
  readonly adjust: HeadAdjust;
}

/** What the panel shows as it changes: the painted scalp, and whether its brush is on. */
export interface HeadPanelSource {
  scalpTriangles(): number;
  painting(): boolean;
  subscribe(listener: () => void): () => void;
}

export interface HeadPanelActions {
  readonly paint: (on: boolean) => void;
  readonly brush: (radiusMm: number, erase: boolean) => void;
  readonly apply: () => void;
  readonly discard: () => void;
  readonly mannequin: () => void;
  /** Stands the file's axes up another way (another head: the studio moves to it); resolves whether it moved (not when the person kept their style). */
  readonly orient: (orientation: HeadOrientation) => Promise<boolean>;
  /** Sizes or shifts the head (another head: the studio moves to it); resolves whether it moved. */
  readonly adjust: (adjust: HeadAdjust) => Promise<boolean>;
}

/** The imported head's panel (lil-gui): what it is, and painting its scalp. */
export class HeadPanel {
  private readonly gui: GUI;
  private readonly model: { paint: boolean; radius: number; erase: boolean; scalp: string };

  constructor(container: HTMLElement, info: HeadPanelInfo, source: HeadPanelSource, actions: HeadPanelActions) {
    this.gui = new GUI({ container, title: 'Head' });
    this.gui.domElement.id = 'head-panel';
    container.prepend(this.gui.domElement);
    const scalpText = (triangles: number): string => `${triangles.toLocaleString('en')} triangles`;
    this.model = { paint: source.painting(), radius: 12, erase: false, scalp: scalpText(info.scalpTriangles) };
    this.gui.add({ file: info.file }, 'file').name('Mesh').disable();
    this.gui.add({ size: `${info.triangles.toLocaleString('en')} triangles, × ${info.scale.toPrecision(3)} m/unit` }, 'size').name('Holds').disable();
    // Near the top: below, the scalp painting and an imported groom's panel can push it out of view.
    this.gui.add({ mannequin: actions.mannequin }, 'mannequin').name('Back to the mannequin');
    // The file's up axis and turn, found from its shape (crown, face, mirror plane): changed here when the guess is wrong.
    const orientation = { up: info.orientation.up, turn: String(info.orientation.turn) };
    // Where the studio did not move (the person kept their style, or it failed), the controls go back to the head shown.
    const back = (values: Record<string, unknown>, was: Record<string, unknown>) => (moved: boolean) => {
      if (moved) return;
      Object.assign(values, was);
      for (const controller of this.gui.controllersRecursive()) controller.updateDisplay();
    };
    const orient = () =>
      void actions.orient({ up: orientation.up, turn: Number(orientation.turn) as HeadOrientation['turn'] }).then(back(orientation, { up: info.orientation.up, turn: String(info.orientation.turn) }));
    this.gui.add(orientation, 'up', SIGNED_AXES).name('Up axis (file)').onChange(orient);
    this.gui.add(orientation, 'turn', Object.fromEntries(TURNS.map((t) => [`${t}°`, String(t)]))).name('Turn').onChange(orient);
    // Size and shift on top of the fit found (cranium width, mirror plane): for a head placed too big, too low or too far back.
    // Applied when a value is set (Enter, or the slider let go), not at every step: each is another head.
    const { minSize, maxSize, maxShift } = HEAD_ADJUST_LIMITS;
    // Shown on the steps kept (a tenth of a per cent, a tenth of a millimetre), not as 110.00000000000001.
    const tenths = (value: number): number => Math.round(value * 10) / 10;
    const placed = { size: tenths(info.adjust.size * 100), raise: tenths(info.adjust.raise * 1000), forward: tenths(info.adjust.forward * 1000) };
    const shownPlace = { ...placed };
    const adjust = () => void actions.adjust({ size: placed.size / 100, raise: placed.raise / 1000, forward: placed.forward / 1000 }).then(back(placed, shownPlace));
    this.gui.add(placed, 'size', minSize * 100, maxSize * 100, 0.1).name('Size (%)').onFinishChange(adjust);
    this.gui.add(placed, 'raise', -maxShift * 1000, maxShift * 1000, 0.1).name('Raise (mm)').onFinishChange(adjust);
    this.gui.add(placed, 'forward', -maxShift * 1000, maxShift * 1000, 0.1).name('Forward (mm)').onFinishChange(adjust);
    const mirror = this.gui.add({ mirror: info.mirror }, 'mirror').name('Mirror').disable();
    mirror.domElement.title = info.mirror;
    const scalp = this.gui.add(this.model, 'scalp').name('Scalp').disable();
    const paint = this.gui.add(this.model, 'paint').name('Paint the scalp').onChange((on: boolean) => actions.paint(on));
    this.gui.add(this.model, 'radius', 2, 40, 1).name('Brush (mm)').onChange(() => actions.brush(this.model.radius, this.model.erase));
    this.gui.add(this.model, 'erase').name('Erase').onChange(() => actions.brush(this.model.radius, this.model.erase));
    this.gui.add({ apply: actions.apply }, 'apply').name('Apply the painted scalp');
    this.gui.add({ discard: actions.discard }, 'discard').name('Discard the painting');
    // Another tool chosen by key, or a stroke painted: the panel follows.
    source.subscribe(() => {
      this.model.scalp = scalpText(source.scalpTriangles());
      this.model.paint = source.painting();
      scalp.updateDisplay();
      paint.updateDisplay();
    });
  }
}
