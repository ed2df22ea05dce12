/// <reference lib="webworker" />
// The hair worker: a thin shell around HairService (which the main thread
// can also run by itself). Replies transfer their position buffers.
import { HairService } from './HairService';
import type { HairRequest } from './protocol';

declare const self: DedicatedWorkerGlobalScope;

const service = new HairService((reply, transfer) => self.postMessage(reply, transfer));
self.onmessage = (event: MessageEvent<HairRequest>) => service.handle(event.data);
