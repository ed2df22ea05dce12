/// <reference lib="webworker" />
// The groom worker: a thin shell around GroomService (reads, places and
// writes strand files off the main thread). Replies transfer their buffers.
import { GroomService } from './GroomService';
import type { GroomRequest } from './groomProtocol';

declare const self: DedicatedWorkerGlobalScope;

const service = new GroomService((reply, transfer) => self.postMessage(reply, transfer));
self.onmessage = (event: MessageEvent<GroomRequest>) => service.handle(event.data);
