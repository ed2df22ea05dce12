import type { IdleTracker } from '../app/IdleTracker';
import type { HeadMesh } from '../geometry/head/HeadMesh';
import type { RootSettings } from '../model/HairGenerator';
import type { HairStyle, Wisp, WispId } from '../model/HairStyle';
import { HairService } from './HairService';
import type { HairReply, HairRequest } from './protocol';

/** A wisp's hair as it arrives: positions plus layout, or null when the wisp is gone. */
export interface ArrivedStrands {
  readonly positions: Float32Array;
  readonly strandCount: number;
  readonly pointsPerStrand: number;
}

export type StrandsListener = (wispId: WispId, strands: ArrivedStrands | null) => void;

/**
 * The main thread's side of hair generation. Given each new style it asks
 * for exactly the wisps whose objects changed (all of them when the roots
 * or points per strand change), tags every request, and hands on only the
 * newest result per wisp: a late reply to an old request is dropped.
 */
export class HairClient {
  private readonly post: (request: HairRequest) => void;
  private readonly worker: Worker | null;
  private nextRequestId = 1;
  private readonly newestRequest = new Map<WispId, number>();
  private readonly pendingEnds = new Map<number, () => void>();
  private sentWisps = new Map<WispId, Wisp>();
  private sentRoots: RootSettings | null = null;
  private sentPointsPerStrand = 0;
  /** Generation time of the latest finished request, ms (in the worker). */
  lastMilliseconds = 0;
  /** Whether generation runs in a worker (false: the main-thread fallback). */
  readonly inWorker: boolean;

  constructor(
    head: HeadMesh,
    private readonly idle: IdleTracker,
    private readonly listener: StrandsListener,
    private readonly onError: (message: string) => void = (message) => console.error(message),
  ) {
    let worker: Worker | null = null;
    try {
      worker = new Worker(new URL('./hair.worker.ts', import.meta.url), { type: 'module' });
    } catch {
      worker = null;
    }
    this.worker = worker;
    this.inWorker = worker !== null;
    if (worker) {
      worker.onmessage = (event: MessageEvent<HairReply>) => this.receive(event.data);
      worker.onerror = (event) => {
        this.onError(`hair worker failed: ${event.message}`);
        for (const end of this.pendingEnds.values()) end();
        this.pendingEnds.clear();
      };
      this.post = (request) => worker.postMessage(request);
    } else {
      // No workers (or blocked): the same service on this thread, still asynchronous.
      const service = new HairService((reply) => this.receive(reply));
      this.post = (request) => service.handle(request);
    }
    this.post({ type: 'head', head });
  }

  /** Sends what changed between the last style and this one. */
  update(style: HairStyle): void {
    const roots: RootSettings = { density: style.density, densityScale: style.hair.densityScale, seed: style.hair.seed };
    const rootsChanged =
      !this.sentRoots ||
      this.sentRoots.density !== roots.density ||
      this.sentRoots.densityScale !== roots.densityScale ||
      this.sentRoots.seed !== roots.seed;
    const everything = rootsChanged || style.hair.pointsPerStrand !== this.sentPointsPerStrand;
    if (rootsChanged) this.post({ type: 'roots', settings: roots });

    const current = new Map<WispId, Wisp>();
    const changed: Wisp[] = [];
    for (const wisp of style.wisps) {
      current.set(wisp.id, wisp);
      if (everything || this.sentWisps.get(wisp.id) !== wisp) changed.push(wisp);
    }
    for (const id of this.sentWisps.keys()) {
      if (current.has(id)) continue;
      this.newestRequest.delete(id);
      this.listener(id, null);
    }
    this.sentWisps = current;
    this.sentRoots = roots;
    this.sentPointsPerStrand = style.hair.pointsPerStrand;
    if (changed.length === 0) return;

    const requestId = this.nextRequestId++;
    for (const wisp of changed) this.newestRequest.set(wisp.id, requestId);
    this.pendingEnds.set(requestId, this.idle.begin());
    this.post({
      type: 'generate',
      requestId,
      hair: { pointsPerStrand: style.hair.pointsPerStrand, seed: style.hair.seed },
      wisps: changed,
    });
  }

  dispose(): void {
    this.worker?.terminate();
    for (const end of this.pendingEnds.values()) end();
    this.pendingEnds.clear();
  }

  private receive(reply: HairReply): void {
    switch (reply.type) {
      case 'wisp':
        if (this.newestRequest.get(reply.wispId) !== reply.requestId) return; // stale
        this.listener(reply.wispId, reply);
        return;
      case 'done':
        this.lastMilliseconds = reply.milliseconds;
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
