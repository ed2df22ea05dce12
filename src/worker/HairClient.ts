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

/** Where requests go and replies come from. */
export interface HairTransport {
  readonly post: (request: HairRequest) => void;
  readonly terminate: () => void;
  readonly inWorker: boolean;
}

/**
 * The real hair worker, or where workers are unavailable (or blocked) the
 * same service on this thread, still answering asynchronously.
 */
export function connectHairService(receive: (reply: HairReply) => void, onFailure: (message: string) => void): HairTransport {
  let worker: Worker | null = null;
  try {
    worker = new Worker(new URL('./hair.worker.ts', import.meta.url), { type: 'module' });
  } catch {
    worker = null;
  }
  if (worker) {
    const w = worker;
    w.onmessage = (event: MessageEvent<HairReply>) => receive(event.data);
    w.onerror = (event) => onFailure(`hair worker failed: ${event.message}`);
    return { post: (request) => w.postMessage(request), terminate: () => w.terminate(), inWorker: true };
  }
  const service = new HairService(receive);
  return { post: (request) => service.handle(request), terminate: () => undefined, inWorker: false };
}

/**
 * The main thread's side of hair generation. Given each new style it asks
 * for exactly the wisps whose objects changed (all of them when the roots
 * or points per strand change), tags every request, and hands on only the
 * newest result per wisp: a late reply to an old request is dropped.
 */
export class HairClient {
  private readonly transport: HairTransport;
  private nextRequestId = 1;
  private readonly newestRequest = new Map<WispId, number>();
  private readonly pendingEnds = new Map<number, () => void>();
  private sentWisps = new Map<WispId, Wisp>();
  private sentRoots: RootSettings | null = null;
  private sentPointsPerStrand = 0;

  constructor(
    head: HeadMesh,
    private readonly idle: IdleTracker,
    private readonly listener: StrandsListener,
    private readonly onError: (message: string) => void = (message) => console.error(message),
    connect: typeof connectHairService = connectHairService,
  ) {
    this.transport = connect(
      (reply) => this.receive(reply),
      (message) => {
        this.onError(message);
        for (const end of this.pendingEnds.values()) end();
        this.pendingEnds.clear();
      },
    );
    this.post({ type: 'head', head });
  }

  /** Whether generation runs in a worker (false: the main-thread fallback). */
  get inWorker(): boolean {
    return this.transport.inWorker;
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
    this.transport.terminate();
    for (const end of this.pendingEnds.values()) end();
    this.pendingEnds.clear();
  }

  private post(request: HairRequest): void {
    this.transport.post(request);
  }

  private receive(reply: HairReply): void {
    switch (reply.type) {
      case 'wisp':
        if (this.newestRequest.get(reply.wispId) !== reply.requestId) return; // stale
        this.listener(reply.wispId, reply);
        return;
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
