import type { HeadMesh } from '../geometry/head/HeadMesh';
import type { HairStyle, WispId } from '../model/HairStyle';
import { drawnTaper, type Modifier } from '../model/modifiers';
import type { HairStrands, WispStrandData } from '../render/hair/HairStrands';
import { HairClient } from '../worker/HairClient';
import type { IdleTracker } from './IdleTracker';
import type { StyleStore } from './StyleStore';

/** Strands drawn beside the styled wisps under their own key (an imported groom): what the groom import may do with the hair. */
export interface ExtraStrands {
  /** Draws these strands under `key` (null removes them). */
  draw(key: WispId, strands: WispStrandData | null): void;
  /** Shows only the strands under `key`, or (null) everything. */
  showOnly(key: WispId | null): void;
  strandCount(key: WispId): number;
  /** Bounds of the strands under `key` as drawn, m, or null. */
  bounds(key: WispId): { min: [number, number, number]; max: [number, number, number] } | null;
  /** Draws the strands under `key` this many times as wide as the style's strands (1: as wide), tapering alike. */
  setWidthScale(key: WispId, scale: number): void;
}

/**
 * The hair flow, owned in one place: each new style in the store goes to
 * the hair client, which asks the worker for exactly the wisps that
 * changed; their strands arrive here, go into the GPU buffers, and a frame
 * is asked for. Colour, strand width and each wisp's taper (how its
 * strands are drawn, not grown) go straight to the renderer.
 *
 * While an edit is drawn at preview quality (setPreview), only the preview
 * strands of a reshaped wisp are grown; when it ends the rest are grown and
 * the preview is held (holdPreview) until they have arrived, so full
 * quality never shows strands of the shape before the stroke.
 */
export class HairFlow implements ExtraStrands {
  private readonly client: HairClient;
  private readonly arrivals = new Set<(wispId: WispId) => void>();
  /** Per wisp, the stack its taper was last read from: stacks are immutable, so an unchanged one is the same array. */
  private readonly taperFrom = new Map<WispId, readonly Modifier[]>();
  private previewing = false;

  constructor(
    head: HeadMesh,
    store: StyleStore,
    private readonly hair: HairStrands,
    idle: IdleTracker,
    private readonly requestFrame: () => void,
    report: (message: string) => void,
    private readonly holdPreview: (on: boolean) => void = () => undefined,
  ) {
    this.client = new HairClient(
      head,
      idle,
      (wispId, strands) => {
        if (!hair.setWisp(wispId, strands)) return;
        for (const listener of this.arrivals) listener(wispId);
        requestFrame();
      },
      (message) => {
        console.error(message);
        report(message);
      },
    );
    store.subscribe((style) => this.show(style));
    this.show(store.current);
  }

  /**
   * An edit is drawn at preview quality (on) or no longer (off): while on,
   * reshaped wisps grow only their preview strands; going off grows the
   * rest, holding the preview until they are in.
   */
  setPreview(on: boolean): void {
    if (on === this.previewing) return;
    this.previewing = on;
    if (on) return;
    this.holdPreview(true);
    this.client.endPreview(() => this.holdPreview(false));
  }

  /** Stops the hair workers (the studio is taken down). */
  dispose(): void {
    this.client.dispose();
  }

  /** Told as each wisp's new strands (or imported strands, under their key) reach the renderer (the status bar, benchmarks). */
  onStrands(listener: (wispId: WispId) => void): () => void {
    this.arrivals.add(listener);
    return () => this.arrivals.delete(listener);
  }

  /** Whether the hair grows in a worker (false: the main-thread fallback after repeated crashes). */
  get inWorker(): boolean {
    return this.client.inWorker;
  }

  /** Hair workers started again after a crash. */
  get restarts(): number {
    return this.client.restarts;
  }

  /** Tests only: the worker dies as a crashed one does. */
  crashWorker(): void {
    this.client.crashWorker();
  }

  /** What is drawn now: wisps (and imported strands), strands, points. */
  counts(): { wisps: number; strands: number; points: number } {
    return this.hair.counts();
  }

  /** The generated points of one wisp as drawn (xyz, m), or null. */
  wispPositions(wispId: WispId): Float32Array | null {
    return this.hair.wispPositions(wispId);
  }

  /** Of a strand's length, the part toward the tip over which it tapers as drawn. */
  get tipFraction(): number {
    return this.hair.tipFraction;
  }

  setWidthScale(key: WispId, scale: number): void {
    const tip = this.hair.tipFraction;
    this.hair.setWispTaper(key, scale === 1 ? null : [[0, scale], [1, scale * tip]]);
    this.requestFrame();
  }

  draw(key: WispId, strands: WispStrandData | null): void {
    this.hair.setWisp(key, strands);
    // Imported strands count as drawn hair too (the status line's strand count).
    for (const listener of this.arrivals) listener(key);
    this.requestFrame();
  }

  showOnly(key: WispId | null): void {
    this.hair.setShown(key === null ? null : (k) => k === key);
    this.requestFrame();
  }

  strandCount(key: WispId): number {
    return this.hair.strandCount(key);
  }

  bounds(key: WispId): { min: [number, number, number]; max: [number, number, number] } | null {
    const box = this.hair.wispBox(key);
    return box ? { min: box.min.toArray(), max: box.max.toArray() } : null;
  }

  private show(style: HairStyle): void {
    // The workers first: they grow the hair while the rest of the change is seen to here.
    this.client.update(style, this.previewing);
    this.hair.setColour(style.hair.colour);
    this.hair.setStrandWidth(style.hair.strandWidth);
    this.showTapers(style);
    this.requestFrame();
  }

  /** Each wisp's taper, read again only where its modifier stack is a new array; wisps gone lose theirs. */
  private showTapers(style: HairStyle): void {
    const seen = this.taperFrom;
    if (seen.size > style.wisps.length || style.wisps.some((w) => !seen.has(w.id))) {
      const ids = new Set(style.wisps.map((w) => w.id));
      for (const id of [...seen.keys()]) {
        if (ids.has(id)) continue;
        this.hair.setWispTaper(id, null);
        seen.delete(id);
      }
    }
    for (const wisp of style.wisps) {
      if (seen.get(wisp.id) === wisp.modifiers) continue;
      seen.set(wisp.id, wisp.modifiers);
      this.hair.setWispTaper(wisp.id, drawnTaper(wisp.modifiers));
    }
  }
}
