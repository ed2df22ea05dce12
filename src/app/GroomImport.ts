import type { HeadMesh } from '../geometry/head/HeadMesh';
import { GROOM_LIMITS, grouped } from '../io/groom/Groom';
import { GROOM_UNITS, fitGroomToHead, framePlacement, sameFrameAsHead, type GroomPlacement, type GroomUp, type PlacementTarget } from '../io/groom/groomPlacement';
import { showProblem } from '../ui/Dialogs';
import { download } from '../ui/download';
import { GroomPanel } from '../ui/GroomPanel';
import { GroomClient } from '../worker/GroomClient';
import type { GroomSummary } from '../worker/groomProtocol';
import { coveringWidthScale, DRAWN_WIDTH_SCALE, rootDensity } from '../io/groom/groomCoverage';
import type { HairStyle, Vec3 } from '../model/HairStyle';
import { followGuides } from '../model/ops';
import { GROOM_KEY } from './groomFiles';
import type { KeptGroomFile, KeptGroomView } from '../io/groom/keptGroom';
import type { GroomKeeping } from './GroomKeeper';
import type { ExtraStrands } from './HairFlow';
import type { IdleTracker } from './IdleTracker';
import type { StyleStore } from './StyleStore';

/** What the groom import works with: the head, where its panel goes, the style's points per strand, the drawn strands, and how to say things. */
export interface GroomImportHost {
  readonly head: HeadMesh;
  readonly panels: HTMLElement;
  readonly store: Pick<StyleStore, 'current' | 'subscribe'>;
  readonly hair: ExtraStrands;
  readonly idle: IdleTracker;
  readonly notify: (message: string) => void;
  /** Takes down the last message (a progress message that a failure ends). */
  readonly clearNotice: () => void;
  /** An imported head's transform from its file to the head frame (column-major 4x4), or null on the mannequin. */
  readonly headFrame: readonly number[] | null;
  /** Edits the style as one undo step; false (the session has said why) when the edit is refused. */
  readonly applyEdit: (label: string, edit: (style: HairStyle) => HairStyle) => boolean;
  /** cm²: the Fill size, which wisps grown from the groom take. */
  readonly wispArea: () => number;
  /** Where the groom is kept for the next visit (absent: it is not kept). */
  readonly keeping?: GroomKeeping;
}

/** What is imported now, for the test handle and the panel. */
export interface ImportedGroomState {
  readonly file: string;
  readonly summary: GroomSummary;
  /** The first point of every strand, file units (placement is fitted to them). */
  readonly roots: Float32Array;
  readonly placement: GroomPlacement;
  readonly styledShown: boolean;
  /** Strands per cm² over the scalp its roots cover (0 until drawn). */
  readonly density: number;
  /** How many times the style's strand width it is drawn (chosen from its density, or by the user). */
  readonly widthScale: number;
  /** Whether the user set the width (it is then kept when the groom is placed again). */
  readonly widthChosen: boolean;
}

/**
 * An imported groom (.hair, .tfx, .data, .bin, strand .ply) shown on the head beside the styled
 * wisps, or instead of them, drawn by the same renderer. The file is read and
 * resampled in a worker; placement is fitted to the head and adjustable; the
 * file's own numbers are what export writes. A bad file says what is wrong
 * and leaves the studio as it was.
 */
/** A groom file as the worker read it. */
type ReadGroom = { readonly summary: GroomSummary; readonly roots: Float32Array };

/** Strands of a groom that Grow follow hairs shapes wisps from, at most (an even sample of a bigger groom). */
const MAX_GUIDES = 4000;

export class GroomImport {
  private readonly client = new GroomClient();
  private current: ImportedGroomState | null = null;
  private panel: GroomPanel | null = null;
  private placing: Promise<void> = Promise.resolve();
  /** The strands as last drawn on the head (placed, resampled): what Grow follow hairs follows. */
  private placed: { positions: Float32Array; strandCount: number; pointsPerStrand: number } | null = null;
  private pointsPerStrand = 0;

  private readonly head: HeadMesh;

  constructor(private readonly host: GroomImportHost) {
    this.head = host.head;
    // A new number of points per strand starts the renderer afresh: draw the groom again to match.
    host.store.subscribe((style) => {
      if (this.current && style.hair.pointsPerStrand !== this.pointsPerStrand) void this.place(this.current.placement);
    });
  }

  get state(): ImportedGroomState | null {
    return this.current;
  }

  /** Imports a strand file; resolves whether it was shown. */
  async importFile(file: File): Promise<boolean> {
    const end = this.host.idle.begin();
    try {
      if (file.size > GROOM_LIMITS.fileBytes) {
        return this.refuse(`${file.name} is ${grouped(file.size)} bytes; the studio reads strand files of at most ${grouped(GROOM_LIMITS.fileBytes)}.`);
      }
      const progress = (stage: string, fraction: number): void => this.host.notify(`Importing ${file.name}: ${stage} ${Math.round(fraction * 100)} %`);
      progress('loading', 0);
      const bytes = new Uint8Array(await file.arrayBuffer());
      const read = await this.client.read(bytes, file.name, progress);
      if (!read.ok) return this.refuse(read.message);
      this.host.keeping?.keepFile(file);
      const { placement } = await this.show(file.name, read, null, progress);
      const unit = placement.frame ? 'placed in the head’s frame (both files come from one scene)' : placement.unit === 'fitted' ? `scaled by ${placement.scale.toPrecision(3)} to a head's size` : `read in ${placement.unit}`;
      const drawn = this.current;
      const wider = drawn && drawn.widthScale > 1 ? `; ${drawn.density.toFixed(1)} strands per cm², so drawn ${drawn.widthScale.toFixed(1)} times as wide to cover like a full head (Drawn width in the Groom panel)` : '';
      const guides = read.summary.guides > 0 ? ` (${grouped(read.summary.guides)} of them guides)` : '';
      this.host.notify(`Imported ${file.name}: ${grouped(read.summary.strandCount)} strands${guides}, ${unit}${wider}.`);
      return true;
    } finally {
      end();
    }
  }

  /** Turns the groom to another up axis or turn and fits it to the head again (keeping its scale). */
  async orient(up: GroomUp, turn: number): Promise<void> {
    const current = this.current;
    if (!current) return;
    const { scale, unit } = current.placement;
    await this.place(fitGroomToHead(current.roots, current.summary.bounds, current.summary.hang, this.target(), { up, turn, scale, unit }));
    this.showPanel();
  }

  /** Places the groom anew (scale per file unit, offset in metres) and draws it. */
  async place(placement: Partial<GroomPlacement>, progress?: (stage: string, fraction: number) => void): Promise<void> {
    const current = this.current;
    if (!current) return;
    // A new placement drops the old frame unless it brings one (a nudge in the head's frame does: see nudge).
    const { frame: _previous, ...kept } = current.placement;
    const next: GroomPlacement = { ...kept, ...placement };
    this.current = { ...current, placement: next };
    const P = this.host.store.current.hair.pointsPerStrand;
    const end = this.host.idle.begin();
    // One placement at a time, in order: the last one asked for is what shows.
    this.placing = this.placing.then(async () => {
      try {
        const placed = await this.client.place(next, P, progress);
        if (this.current?.file !== current.file) return;
        this.pointsPerStrand = P;
        this.host.hair.draw(GROOM_KEY, placed);
        this.placed = placed;
        this.coverScalp(placed.positions, placed.pointsPerStrand);
        this.keep();
      } catch (error) {
        this.host.notify(`The groom could not be drawn: ${error instanceof Error ? error.message : String(error)}`);
      } finally {
        end();
      }
    });
    await this.placing;
  }

  /**
   * Scale and offset as the panel gives them. In the head's frame they
   * adjust that frame (the offset is its shift; the scale grows it about
   * the head frame's origin), so a nudge does not throw away the frame's
   * turn; otherwise they replace the fitted ones.
   */
  async nudge(scale: number, offset: [number, number, number]): Promise<void> {
    const current = this.current;
    if (!current) return;
    const { frame, scale: was, unit } = current.placement;
    if (!frame) return this.place({ scale, offset, unit: scale === was ? unit : 'fitted' });
    const k = was > 0 ? scale / was : 1;
    const next = frame.map((v, i) => (i < 12 && i % 4 !== 3 ? v * k : v));
    [next[12], next[13], next[14]] = offset;
    return this.place({ ...framePlacement(next, unit) });
  }

  /** In the head's frame (when the head was imported and the groom shares its file's frame), or fitted to the head by guesses. */
  async sameFrame(on: boolean): Promise<void> {
    const current = this.current;
    if (!current) return;
    const frame = this.host.headFrame;
    if (on && frame) {
      await this.place(framePlacement(frame, current.placement.unit));
      // Chosen by hand for a groom whose roots do not lie on the head in its frame: it lands wherever its file put it, maybe far off.
      if (!sameFrameAsHead(current.roots, this.target())) {
        this.host.notify(
          'In the head’s frame this groom’s roots do not lie on the head: the two files do not seem to come from one scene, so the groom may be far from the head or out of view. Untick Same frame as the head to fit it by guesses again.',
        );
      }
    } else await this.place(fitGroomToHead(current.roots, current.summary.bounds, current.summary.hang, { scalp: scalpBounds(this.head), distance: this.head.distance }));
    this.showPanel();
  }

  /** Shows the styled wisps beside the groom, or the groom alone. */
  showStyled(on: boolean): void {
    if (!this.current) return;
    this.current = { ...this.current, styledShown: on };
    this.host.hair.showOnly(on ? null : GROOM_KEY);
    this.keep();
  }

  /** Downloads the groom as `.hair`, written from the file's own numbers (not the placed ones). */
  async exportHair(): Promise<void> {
    if (!this.current) return;
    const bytes = await this.client.exportHair();
    download(new Blob([bytes as Uint8Array<ArrayBuffer>], { type: 'application/octet-stream' }), this.current.file.replace(/\.[^.]*$/, '') + '.hair');
  }

  /**
   * Draws the groom as wide as covers the scalp like a real head's 150
   * strands per cm² (see groomCoverage), from where its roots now lie,
   * unless the user chose a width.
   */
  private coverScalp(positions: Float32Array, pointsPerStrand: number): void {
    const current = this.current;
    if (!current) return;
    const strands = Math.floor(positions.length / (3 * pointsPerStrand));
    const roots = new Float32Array(strands * 3);
    for (let s = 0; s < strands; s++) roots.set(positions.subarray(s * pointsPerStrand * 3, s * pointsPerStrand * 3 + 3), s * 3);
    const density = rootDensity(roots);
    const widthScale = current.widthChosen ? current.widthScale : coveringWidthScale(density);
    this.current = { ...current, density, widthScale };
    this.host.hair.setWidthScale(GROOM_KEY, widthScale);
  }

  /**
   * Grow follow hairs: wisps of the studio's model over the scalp the
   * groom's roots cover, shaped from its strands as placed (a sample of at
   * most MAX_GUIDES of them), one undo step. A groom of guides alone then
   * becomes a full head of hair, styled and exported like any style.
   */
  growFollowHairs(): boolean {
    const placed = this.placed;
    if (!this.current || !placed) return false;
    const P = placed.pointsPerStrand;
    const strands = placed.strandCount;
    const every = Math.max(1, Math.ceil(strands / MAX_GUIDES));
    const guides: Vec3[][] = [];
    for (let s = 0; s < strands; s += every) {
      const guide: Vec3[] = [];
      for (let k = 0; k < P; k++) {
        const o = (s * P + k) * 3;
        guide.push([placed.positions[o]!, placed.positions[o + 1]!, placed.positions[o + 2]!]);
      }
      guides.push(guide);
    }
    const before = this.host.store.current.wisps.length;
    const grown = this.host.applyEdit('Grow follow hairs', (style) => followGuides(style, { head: this.head, guides, wispArea: this.host.wispArea() }));
    if (!grown) return false;
    const made = this.host.store.current.wisps.length - before;
    this.showStyled(true);
    const shaped = guides.length < strands ? `${grouped(guides.length)} of its ${grouped(strands)} strands` : `its ${grouped(strands)} strands`;
    this.host.notify(
      made > 0
        ? `Grew ${grouped(made)} ${made === 1 ? 'wisp' : 'wisps'} on the bare scalp under the groom, shaped from ${shaped} (scalp that has wisps already keeps them); Remove groom to see them alone.`
        : 'The scalp under the groom has wisps already: nothing was grown.',
    );
    return made > 0;
  }

  /** The user's own drawn width, micrometres (the style's strand width times a scale). */
  setDrawnWidth(micrometres: number): void {
    const current = this.current;
    if (!current || !(micrometres > 0)) return;
    const [least, most] = DRAWN_WIDTH_SCALE;
    const widthScale = Math.min(most, Math.max(least, (micrometres * 1e-6) / this.host.store.current.hair.strandWidth));
    this.current = { ...current, widthScale, widthChosen: true };
    this.host.hair.setWidthScale(GROOM_KEY, widthScale);
    this.keep();
  }

  remove(): void {
    if (!this.current) return;
    this.host.keeping?.forget();
    this.current = null;
    this.placed = null;
    this.host.hair.showOnly(null);
    this.host.hair.setWidthScale(GROOM_KEY, 1);
    this.host.hair.draw(GROOM_KEY, null);
    this.panel?.dispose();
    this.panel = null;
  }

  /**
   * Brings back the groom kept from the last visit, shown as it was left
   * (on another head, fitted to this one afresh); resolves whether it was
   * shown. A kept file that no longer reads is let go, with a message: the
   * style is untouched either way.
   */
  async restore(kept: KeptGroomFile, view: KeptGroomView | null): Promise<boolean> {
    const end = this.host.idle.begin();
    const letGo = (why: string): false => {
      this.host.keeping?.forget();
      this.host.notify(`The groom ${kept.name} kept from your last visit could not be shown again (${why}); it is no longer kept. Your style is unchanged.`);
      return false;
    };
    try {
      const bytes = new Uint8Array(await kept.blob.arrayBuffer());
      const read = await this.client.read(bytes, kept.name);
      if (!read.ok) return letGo(read.message);
      const { here } = await this.show(kept.name, read, view);
      if (this.current?.file !== kept.name || !this.placed) return false;
      this.host.notify(`Brought back the groom ${kept.name} from your last visit${here ? '' : ', fitted to this head'}.`);
      return true;
    } catch (error) {
      return letGo(error instanceof Error ? error.message : String(error));
    } finally {
      end();
    }
  }

  /**
   * Shows a groom just read: placed and viewed as `view` left it where that
   * was on this head, else fitted to the head and shown beside the style;
   * drawn, with its panel. Resolves the placement and whether it is `view`'s.
   */
  private async show(file: string, read: ReadGroom, view: KeptGroomView | null, progress?: (stage: string, fraction: number) => void): Promise<{ placement: GroomPlacement; here: boolean }> {
    const here = view !== null && view.headId === this.head.id;
    const placement = here ? view.placement : fitGroomToHead(read.roots, read.summary.bounds, read.summary.hang, this.target());
    const styledShown = view?.styledShown ?? true;
    this.current = { file, summary: read.summary, roots: read.roots, placement, styledShown, density: 0, widthScale: view?.widthScale ?? 1, widthChosen: view?.widthChosen ?? false };
    await this.place(placement, progress);
    if (this.current?.file === file) {
      this.showPanel();
      if (!styledShown) this.host.hair.showOnly(GROOM_KEY);
    }
    return { placement, here };
  }

  /** Tells the keeper how the groom is shown now. */
  private keep(): void {
    const current = this.current;
    if (!current) return;
    const { placement, widthScale, widthChosen, styledShown } = current;
    this.host.keeping?.keepView({ headId: this.head.id, placement, widthScale, widthChosen, styledShown });
  }

  private target(): PlacementTarget {
    return { scalp: scalpBounds(this.head), distance: this.head.distance, ...(this.host.headFrame ? { headFrame: this.host.headFrame } : {}) };
  }

  private async refuse(message: string): Promise<false> {
    this.host.clearNotice();
    await showProblem('The groom could not be imported', `${message} Your style is unchanged.`);
    return false;
  }

  private showPanel(): void {
    const current = this.current!;
    this.panel?.dispose();
    const { placement, summary } = current;
    this.panel = new GroomPanel(
      this.host.panels,
      {
        file: current.file,
        strands: summary.strandCount,
        points: summary.pointCount,
        units: placement.unit === 'fitted' ? `no known unit (× ${placement.scale.toPrecision(3)})` : `${placement.unit} (× ${GROOM_UNITS[placement.unit]})`,
        scale: placement.scale,
        offsetX: placement.offset[0] * 1000,
        offsetY: placement.offset[1] * 1000,
        offsetZ: placement.offset[2] * 1000,
        showStyled: current.styledShown,
        up: placement.up,
        turn: placement.turn,
        sameFrame: placement.frame !== undefined,
        headFrame: this.host.headFrame !== null,
        drawnWidth: Math.round(current.widthScale * this.host.store.current.hair.strandWidth * 1e6),
        density: current.density,
      },
      {
        place: (scale, offset) => void this.nudge(scale, offset),
        sameFrame: (on) => void this.sameFrame(on),
        drawnWidth: (micrometres) => this.setDrawnWidth(micrometres),
        growFollowHairs: () => void this.growFollowHairs(),
        orient: (up, turn) => void this.orient(up, turn),
        showStyled: (on) => this.showStyled(on),
        exportHair: () => void this.exportHair(),
        remove: () => this.remove(),
      },
    );
  }
}

/** Bounds of the head's scalp (its triangles' centres), metres. */
function scalpBounds(head: HeadMesh): { min: [number, number, number]; max: [number, number, number] } {
  const min: [number, number, number] = [Infinity, Infinity, Infinity];
  const max: [number, number, number] = [-Infinity, -Infinity, -Infinity];
  const c = head.topology.centroids;
  for (const t of head.scalpTriangles) {
    for (let k = 0; k < 3; k++) {
      min[k] = Math.min(min[k]!, c[t * 3 + k]!);
      max[k] = Math.max(max[k]!, c[t * 3 + k]!);
    }
  }
  return { min, max };
}
