import { HairService } from './HairService';
import type { HairReply, HairRequest } from './protocol';

/** Where requests go and replies come from. */
export interface HairTransport {
  readonly post: (request: HairRequest) => void;
  readonly terminate: () => void;
  readonly inWorker: boolean;
  /**
   * Tests only: kills the worker and reports it as the browser reports a
   * crashed one (an `error` event on the Worker object). The worker's own
   * protocol has no such message on purpose. Absent on the main thread.
   */
  readonly crash?: () => void;
}

/** Where hair is generated: in a worker, or (the fallback) on this thread. */
export type HairPlace = 'worker' | 'main-thread';

export type ConnectHairService = (receive: (reply: HairReply) => void, onFailure: (message: string) => void, place?: HairPlace) => HairTransport;

/**
 * The real hair worker, or where workers are unavailable (or blocked, or
 * `place` asks for it) the same service on this thread, still answering
 * asynchronously.
 */
export const connectHairService: ConnectHairService = (receive, onFailure, place = 'worker') => {
  const worker = place === 'worker' ? startWorker() : null;
  if (worker) {
    worker.onmessage = (event: MessageEvent<HairReply>) => receive(event.data);
    worker.onerror = (event) => {
      // Handled here (the client restarts the worker), so not reported again as an uncaught error.
      event.preventDefault();
      onFailure(`hair worker failed: ${event.message || 'it stopped'}`);
    };
    worker.onmessageerror = () => onFailure('hair worker failed: a reply could not be read');
    return {
      post: (request) => worker.postMessage(request),
      terminate: () => worker.terminate(),
      inWorker: true,
      crash: () => {
        worker.terminate();
        worker.dispatchEvent(new ErrorEvent('error', { message: 'crashed (test)', cancelable: true }));
      },
    };
  }
  // After terminate() a queued drain may still answer; nobody is listening any more.
  let live = true;
  const service = new HairService((reply) => {
    if (live) receive(reply);
  });
  return {
    post: (request) => service.handle(request),
    terminate: () => {
      live = false;
    },
    inWorker: false,
  };
};

function startWorker(): Worker | null {
  try {
    return new Worker(new URL('./hair.worker.ts', import.meta.url), { type: 'module' });
  } catch {
    return null;
  }
}
