import type { Wisp, WispId } from '../model/HairStyle';
import { connectHairService, type ConnectHairService, type HairTransport } from './HairTransport';
import type { HairReply, HairRequest } from './protocol';

type Generate = Extract<HairRequest, { type: 'generate' }>;
type WispReply = Extract<HairReply, { type: 'wisp' }>;

/** One generate request as the pool split it, until every wisp in it is answered or skipped. */
interface SplitRequest {
  readonly requestId: number;
  /** The wisps in the order the request listed them: the order their replies are handed on. */
  readonly order: readonly WispId[];
  /** Per wisp, the service it went to. */
  readonly owner: ReadonlyMap<WispId, number>;
  /** Services with a share of this request that have not said done. */
  readonly working: Set<number>;
  readonly replies: Map<WispId, WispReply>;
  next: number;
  milliseconds: number;
  error: string | null;
}

/**
 * Shares generate requests' wisps among `shares` services by a greedy
 * balance of their triangles (the roots they grow scale with them),
 * largest first; the same wisps always split the same way.
 */
export function splitWisps(wisps: readonly Wisp[], shares: number): Wisp[][] {
  const out: Wisp[][] = Array.from({ length: shares }, () => []);
  const load = new Array<number>(shares).fill(0);
  const bySize = wisps.map((wisp, index) => ({ wisp, index })).sort((a, b) => b.wisp.triangles.length - a.wisp.triangles.length || a.index - b.index);
  for (const { wisp } of bySize) {
    let least = 0;
    for (let s = 1; s < shares; s++) if (load[s]! < load[least]!) least = s;
    out[least]!.push(wisp);
    load[least]! += Math.max(1, wisp.triangles.length);
  }
  return out;
}

/**
 * How many hair workers to run: one per core, up to four. The main thread
 * mostly waits while the hair grows (a brush dab, a full regrow), so even
 * on two cores a second worker halves the wait; past four the head and
 * root field each worker keeps cost more memory than the split saves.
 */
export function hairWorkerCount(cores: number | undefined): number {
  return Math.max(1, Math.min(4, Math.floor(cores ?? 1)));
}

/**
 * Several hair services behind one transport. Head, roots and density
 * edits go to every service; each generate request's wisps are split among
 * them, and their replies are handed on in exactly the order one service
 * would give (request by request, wisp by wisp as listed, a wisp the
 * service skipped for a newer request left out), so the strand slots, and
 * the pictures, come out the same as with one worker. Any service's failure
 * is the pool's: the client replaces the whole pool.
 */
export function poolHairServices(connect: ConnectHairService, size: number): ConnectHairService {
  return (receive, onFailure, place = 'worker') => {
    if (size <= 1 || place === 'main-thread') return connect(receive, onFailure, place);
    const queue: SplitRequest[] = [];
    let live = true;

    const flush = (): void => {
      while (queue.length > 0) {
        const front = queue[0]!;
        while (front.next < front.order.length) {
          const id = front.order[front.next]!;
          const reply = front.replies.get(id);
          if (reply) receive(reply);
          else if (front.working.has(front.owner.get(id)!)) return; // still to come
          front.replies.delete(id);
          front.next++;
        }
        if (front.working.size > 0) return;
        queue.shift();
        receive(
          front.error === null
            ? { type: 'done', requestId: front.requestId, milliseconds: front.milliseconds }
            : { type: 'error', requestId: front.requestId, message: front.error },
        );
      }
    };

    const fromService = (service: number, reply: HairReply): void => {
      if (!live) return;
      const request = queue.find((r) => r.requestId === reply.requestId);
      if (!request) return;
      if (reply.type === 'wisp') request.replies.set(reply.wispId, reply);
      else {
        request.working.delete(service);
        if (reply.type === 'done') request.milliseconds = Math.max(request.milliseconds, reply.milliseconds);
        else request.error ??= reply.message;
      }
      flush();
    };

    const failed = (message: string): void => {
      if (live) onFailure(message);
    };

    const services: HairTransport[] = [];
    for (let s = 0; s < size; s++) {
      const service = connect((reply) => fromService(s, reply), failed, place);
      if (!service.inWorker) {
        // No workers here: one service on this thread, not several taking turns.
        for (const started of services) started.terminate();
        service.terminate();
        return connect(receive, onFailure, 'main-thread');
      }
      services.push(service);
    }

    const generate = (request: Generate): void => {
      const shares = splitWisps(request.wisps, services.length);
      const owner = new Map<WispId, number>();
      const working = new Set<number>();
      shares.forEach((share, s) => {
        if (share.length === 0) return;
        working.add(s);
        for (const wisp of share) owner.set(wisp.id, s);
      });
      queue.push({
        requestId: request.requestId,
        order: request.wisps.map((w) => w.id),
        owner,
        working,
        replies: new Map(),
        next: 0,
        milliseconds: 0,
        error: null,
      });
      shares.forEach((share, s) => {
        if (share.length > 0) services[s]!.post({ ...request, wisps: share });
      });
    };

    return {
      post: (request) => {
        if (request.type === 'generate') generate(request);
        else for (const service of services) service.post(request);
      },
      terminate: () => {
        live = false;
        for (const service of services) service.terminate();
      },
      inWorker: true,
      crash: () => services[0]!.crash?.(),
    };
  };
}

/** The studio's hair services: a pool of workers sized to this machine (one service on this thread where workers cannot start). */
export const connectHairWorkers: ConnectHairService = (receive, onFailure, place) =>
  poolHairServices(connectHairService, hairWorkerCount(globalThis.navigator?.hardwareConcurrency))(receive, onFailure, place);
