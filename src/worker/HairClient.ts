import type { HeadMesh } from '../geometry/head/HeadMesh';
import { densityChanges } from '../model/density';
import { recountedTriangles, type RootSettings, type WispPart } from '../model/HairGenerator';
import type { DensityMap, HairParams, HairStyle, Wisp, WispId } from '../model/HairStyle';
import { connectHairWorkers } from './HairPool';
import type { ConnectHairService, HairPlace, HairTransport } from './HairTransport';
import type { HairReply, HairRequest } from './protocol';
import { RestartLimit } from './RestartLimit';
import type { WorkTracker } from './WorkTracker';

/** A wisp's hair as it arrives: positions plus layout, or null when the wisp is gone. */
export interface ArrivedStrands {
  readonly positions: Float32Array;
  readonly strandCount: number;
  readonly pointsPerStrand: number;
  /** The wisp's preview strands lead its strands: this many. */
  readonly previewCount: number;
  /** 'preview': these are the leading preview strands only; the others are as they were. */
  readonly part: WispPart;
}

export type StrandsListener = (wispId: WispId, strands: ArrivedStrands | null) => void;

/** Generation settings that every wisp request carries. */
type SentHair = Pick<HairParams, 'pointsPerStrand' | 'seed'>;

/**
 * The main thread's side of hair generation. Given each new style it asks
 * for exactly the wisps whose objects changed, plus, after a density-map
 * edit, those owning a triangle whose root count it changes (all of them
 * when the seed, density scale or points per strand change); it tags every
 * request and hands on only the newest result per wisp: a late reply to an
 * old request is dropped.
 *
 * While an edit draws only the preview strands (`update(style, true)`), it
 * asks for only those of a changed wisp whose roots stay as they were (same
 * triangles, same root counts): a quarter of the work for every dab. The
 * others follow in full when the preview ends (`endPreview`).
 *
 * It remembers what it last sent (head, roots, every wisp) so that when the
 * worker crashes it can start a new one and ask it for the whole latest
 * style: the hair on screen stays until the new strands replace it.
 */
export class HairClient {
  private transport: HairTransport;
  /** Bumped with every transport: callbacks of an older (dead) one are ignored. */
  private generation = 0;
  private restartCount = 0;
  private nextRequestId = 1;
  /** Per wisp, the newest request for all its strands, and for its preview strands (only when newer than that). */
  private readonly newestFull = new Map<WispId, number>();
  /** Its keys are the wisps whose preview strands were grown to a shape the rest have not been (endPreview grows them in full). */
  private readonly newestPreview = new Map<WispId, number>();
  private readonly pendingEnds = new Map<number, () => void>();
  private sentWisps = new Map<WispId, Wisp>();
  private sentRoots: RootSettings | null = null;
  private sentHair: SentHair | null = null;

  constructor(
    private readonly head: HeadMesh,
    private readonly idle: WorkTracker,
    private readonly listener: StrandsListener,
    private readonly onError: (message: string) => void = (message) => console.error(message),
    private readonly connect: ConnectHairService = connectHairWorkers,
    private readonly restartLimit = new RestartLimit(),
  ) {
    this.transport = this.open('worker');
  }

  /** Whether generation runs in a worker (false: the main-thread fallback). */
  get inWorker(): boolean {
    return this.transport.inWorker;
  }

  /** Workers started again after a crash. */
  get restarts(): number {
    return this.restartCount;
  }

  /** Tests only: the worker dies as a crashed one does (nothing happens on the main-thread fallback). */
  crashWorker(): void {
    this.transport.crash?.();
  }

  /**
   * Sends what changed between the last style and this one; `preview`:
   * only the preview strands are drawn now, so a changed wisp whose roots
   * stay grows only those.
   */
  update(style: HairStyle, preview = false): void {
    const roots: RootSettings = { density: style.density, densityScale: style.hair.densityScale, seed: style.hair.seed };
    const sent = this.sentRoots;
    // A new seed moves every root, a new scale recounts every triangle: the worker gets everything.
    const allRoots = !sent || sent.densityScale !== roots.densityScale || sent.seed !== roots.seed;
    let recounted: Uint8Array | null = null;
    if (allRoots) this.post({ type: 'roots', settings: roots });
    else if (sent.density !== roots.density) recounted = this.sendDensity(sent.density, roots.density, roots.densityScale);
    const everything = allRoots || style.hair.pointsPerStrand !== this.sentHair?.pointsPerStrand;

    const current = new Map<WispId, Wisp>();
    const changed: Wisp[] = [];
    const reshaped: Wisp[] = [];
    for (const wisp of style.wisps) {
      current.set(wisp.id, wisp);
      const sentWisp = this.sentWisps.get(wisp.id);
      const recount = recounted !== null && wisp.triangles.some((t) => recounted[t] === 1);
      if (everything || recount) changed.push(wisp);
      else if (sentWisp === wisp) continue;
      // Same triangles, same counts: the same roots, so the same strand slots and the same preview strands.
      else if (preview && sentWisp !== undefined && sameTriangles(sentWisp.triangles, wisp.triangles)) reshaped.push(wisp);
      else changed.push(wisp);
    }
    for (const id of this.sentWisps.keys()) {
      if (current.has(id)) continue;
      this.newestFull.delete(id);
      this.newestPreview.delete(id);
      this.listener(id, null);
    }
    this.sentWisps = current;
    this.sentRoots = roots;
    this.sentHair = { pointsPerStrand: style.hair.pointsPerStrand, seed: style.hair.seed };
    this.generate(changed, 'all');
    this.generate(reshaped, 'preview');
  }

  /**
   * The preview is over: grows in full every wisp whose preview strands
   * were grown alone; `done` is told once they have all arrived (at once
   * when there are none), so that the studio draws every strand only when
   * every strand has its new shape.
   */
  endPreview(done: () => void = () => undefined): void {
    const wisps = [...this.newestPreview.keys()].map((id) => this.sentWisps.get(id)).filter((w): w is Wisp => w !== undefined);
    if (wisps.length === 0) return done();
    this.generate(wisps, 'all', done);
  }

  /**
   * Tells the worker the new densities of the triangles a density edit
   * changed; returns a mark per head triangle whose root count changed (the
   * wisps owning one must grow again), or null when none did.
   */
  private sendDensity(before: DensityMap, after: DensityMap, densityScale: number): Uint8Array | null {
    const changes = densityChanges(this.head, before, after);
    if (changes.triangles.length === 0) return null;
    this.post({ type: 'density', edit: { triangles: changes.triangles, densities: changes.after } });
    const recounted = recountedTriangles(this.head, densityScale, changes);
    if (recounted.length === 0) return null;
    const marks = new Uint8Array(this.head.indices.length / 3);
    for (const t of recounted) marks[t] = 1;
    return marks;
  }

  dispose(): void {
    this.generation++;
    this.transport.terminate();
    for (const end of this.pendingEnds.values()) end();
    this.pendingEnds.clear();
  }

  /** A new transport, told the head and the roots it needs before any wisp. */
  private open(place: HairPlace): HairTransport {
    const generation = ++this.generation;
    const transport = this.connect(
      (reply) => {
        if (generation === this.generation) this.receive(reply);
      },
      (message) => {
        if (generation === this.generation) this.recover(message);
      },
      place,
    );
    transport.post({ type: 'head', head: this.head });
    if (this.sentRoots) transport.post({ type: 'roots', settings: this.sentRoots });
    return transport;
  }

  /**
   * The worker failed: what it was working on is lost with it. Start another
   * (past the restart limit, the service on this thread) and ask it for
   * every wisp of the latest style.
   */
  private recover(message: string): void {
    this.transport.terminate();
    const place: HairPlace = this.restartLimit.take() ? 'worker' : 'main-thread';
    if (place === 'worker') this.restartCount++;
    const unfinished = [...this.pendingEnds.values()];
    this.pendingEnds.clear();
    this.transport = this.open(place);
    this.onError(
      place === 'worker'
        ? `${message}; started it again and regrowing the hair`
        : `${message}; it failed too often, so the hair now grows on the main thread (slower)`,
    );
    this.generate([...this.sentWisps.values()], 'all');
    // Ended after the new request began, so the studio never looks idle in between.
    for (const end of unfinished) end();
  }

  /** Asks for `part` of `wisps`' strands; `then` runs when the request is over (answered, failed or lost), just before the studio may look idle. */
  private generate(wisps: Wisp[], part: WispPart, then?: () => void): void {
    if (wisps.length === 0 || !this.sentHair) {
      then?.();
      return;
    }
    const requestId = this.nextRequestId++;
    for (const wisp of wisps) {
      if (part === 'all') {
        this.newestFull.set(wisp.id, requestId);
        this.newestPreview.delete(wisp.id);
      } else {
        this.newestPreview.set(wisp.id, requestId);
      }
    }
    const end = this.idle.begin();
    this.pendingEnds.set(
      requestId,
      then
        ? () => {
            then();
            end();
          }
        : end,
    );
    this.post({ type: 'generate', requestId, hair: this.sentHair, wisps, part });
  }

  private post(request: HairRequest): void {
    this.transport.post(request);
  }

  private receive(reply: HairReply): void {
    switch (reply.type) {
      case 'wisp': {
        // Stale: a newer request of the same part, or (a preview) a newer full one, will answer for this wisp.
        const newest = reply.part === 'all' ? this.newestFull : this.newestPreview;
        if (newest.get(reply.wispId) !== reply.requestId) return;
        this.listener(reply.wispId, reply);
        return;
      }
      case 'done':
        this.finish(reply.requestId);
        return;
      case 'error':
        this.onError(`hair generation failed: ${reply.message}`);
        this.finish(reply.requestId);
        return;
    }
  }

  private finish(requestId: number): void {
    this.pendingEnds.get(requestId)?.();
    this.pendingEnds.delete(requestId);
  }
}

/** Whether two triangle lists are the same list (an op that leaves a wisp's triangles alone keeps the array). */
function sameTriangles(a: readonly number[], b: readonly number[]): boolean {
  if (a === b) return true;
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}
