import GUI from 'lil-gui';
import { GROOM_UPS, type GroomUp } from '../io/groom/groomPlacement';

/** What the imported-groom panel shows and lets the user change. */
export interface GroomPanelModel {
  readonly file: string;
  readonly strands: number;
  readonly points: number;
  /** The unit the file was taken to be in, and the scale that gave, e.g. "mm (× 0.001)". */
  readonly units: string;
  scale: number;
  offsetX: number;
  offsetY: number;
  offsetZ: number;
  showStyled: boolean;
  up: GroomUp;
  /** Degrees about the head's vertical. */
  turn: number;
  /** Placed by the imported head's own transform (head and groom from one scene). */
  sameFrame: boolean;
  /** Whether there is an imported head whose frame the groom could share. */
  readonly headFrame: boolean;
  /** Micrometres the strands are drawn wide (set from the groom's density, changeable). */
  drawnWidth: number;
  /** Strands per cm² over the scalp its roots cover. */
  readonly density: number;
}

export interface GroomPanelActions {
  readonly place: (scale: number, offset: [number, number, number]) => void;
  readonly orient: (up: GroomUp, turn: number) => void;
  readonly sameFrame: (on: boolean) => void;
  readonly drawnWidth: (micrometres: number) => void;
  readonly growFollowHairs: () => void;
  readonly showStyled: (on: boolean) => void;
  readonly exportHair: () => void;
  readonly remove: () => void;
}

/** The imported groom's panel (lil-gui): what was read, how it is placed on the head, and what to do with it. */
export class GroomPanel {
  private readonly gui: GUI;

  constructor(container: HTMLElement, model: GroomPanelModel, actions: GroomPanelActions) {
    this.gui = new GUI({ container, title: 'Imported groom' });
    this.gui.domElement.id = 'groom-panel';
    // First in the column, where it is seen right after an import.
    container.prepend(this.gui.domElement);
    const shown = { ...model, exportHair: actions.exportHair, remove: actions.remove };
    this.gui.add(shown, 'file').name('File').disable();
    this.gui.add({ strands: `${shown.strands.toLocaleString('en')} strands, ${shown.points.toLocaleString('en')} points` }, 'strands').name('Holds').disable();
    this.gui.add(shown, 'units').name('Read as').disable();
    // A head and a groom from one scene keep their files' relative place: the groom takes the head's own transform.
    const frame = this.gui.add(shown, 'sameFrame').name('Same frame as the head').onChange((on: boolean) => actions.sameFrame(on));
    frame.domElement.title = shown.headFrame ? 'Place the groom by the transform that placed the imported head (for a groom made on this head)' : 'Import the head the groom was made on to place the groom in its frame';
    if (!shown.headFrame) frame.disable();
    // Files come from y-up and z-up tools alike; the guess is that hair hangs from its roots.
    this.gui.add(shown, 'up', GROOM_UPS).name('Up axis (file)').onChange(() => actions.orient(shown.up, shown.turn));
    this.gui.add(shown, 'turn', { '0°': 0, '90°': 90, '180°': 180, '270°': 270 }).name('Turn').onChange(() => actions.orient(shown.up, Number(shown.turn)));
    const place = (): void => actions.place(shown.scale, [shown.offsetX / 1000, shown.offsetY / 1000, shown.offsetZ / 1000]);
    // Scale per file unit, and offsets in millimetres: what a user nudges by hand.
    this.gui.add(shown, 'scale', shown.scale / 10, shown.scale * 10).name('Scale').onFinishChange(place);
    // Shown to a tenth of a millimetre (not as 135.33662218651327); each slider reaches 300 mm either side of where the groom is.
    for (const [key, axis] of [['offsetX', 'x'], ['offsetY', 'y'], ['offsetZ', 'z']] as const) {
      shown[key] = Math.round(shown[key] * 10) / 10;
      const reach = 300 + Math.ceil(Math.abs(shown[key]) / 100) * 100;
      this.gui.add(shown, key, -reach, reach, 0.1).name(`Offset ${axis} (mm)`).onFinishChange(place);
    }
    // A groom of fewer strands than a real head is drawn wider, so it covers like one (150 strands per cm²).
    const width = this.gui.add(shown, 'drawnWidth', 5, 8000, 1).name('Drawn width (µm)').onFinishChange((v: number) => actions.drawnWidth(v));
    width.domElement.title = `${shown.density.toFixed(1)} strands per cm² over the scalp its roots cover: drawn ${shown.drawnWidth} µm wide so that it covers like a real head's 150 per cm². The file's own widths are kept for export.`;
    this.gui.add(shown, 'showStyled').name('Styled hair shown').onChange((on: boolean) => actions.showStyled(on));
    const grow = this.gui.add({ grow: actions.growFollowHairs }, 'grow').name('Grow follow hairs');
    grow.domElement.title = 'Cover the scalp under the groom with wisps of the Fill size, shaped from its strands: a groom of guides becomes a full head of hair you can style and export';
    this.gui.add(shown, 'exportHair').name('Export as .hair (file numbers)');
    this.gui.add(shown, 'remove').name('Remove groom');
  }

  dispose(): void {
    this.gui.destroy();
  }
}
