import { HairGenerator } from '../model/HairGenerator';
import type { WispId } from '../model/HairStyle';
import type { HairReply, HairRequest } from './protocol';

type Generate = Extract<HairRequest, { type: 'generate' }>;

/**
 * Answers hair requests: holds the head and generator, applies root
 * settings and density edits as they come (an edit recounts only its
 * triangles, so a queued request for a wisp it does not touch grows the
 * same hair before or after it), queues generate requests and, when it gets
 * to them, skips every wisp that a later queued request grows again in full
 * or at least as far (a drag sends many; only the newest shape matters). A
 * full request is not skipped for a later preview: its strands past the
 * preview are still wanted, as the hair drawn when the stroke ends.
 */
export class HairService {
  private generator: HairGenerator | null = null;
  private readonly queue: Generate[] = [];
  private scheduled = false;

  constructor(
    private readonly post: (reply: HairReply, transfer: Transferable[]) => void,
    private readonly schedule: (run: () => void) => void = (run) => setTimeout(run, 0),
  ) {}

  handle(request: HairRequest): void {
    switch (request.type) {
      case 'head':
        this.generator = new HairGenerator(request.head);
        return;
      case 'roots':
        this.need().setRootSettings(request.settings);
        return;
      case 'density':
        // Recounts the edited triangles only; queued requests for other wisps keep their roots.
        this.need().applyDensity(request.edit);
        return;
      case 'generate':
        this.queue.push(request);
        if (!this.scheduled) {
          this.scheduled = true;
          this.schedule(() => this.drain());
        }
        return;
    }
  }

  private drain(): void {
    this.scheduled = false;
    const pending = this.queue.splice(0);
    // The newest request for each wisp wins (a full one over any before it, a preview over previews); older ones are answered "done" without work.
    const newestFull = new Map<WispId, number>();
    const newest = new Map<WispId, number>();
    for (const request of pending) {
      for (const wisp of request.wisps) {
        newest.set(wisp.id, request.requestId);
        if (request.part === 'all') newestFull.set(wisp.id, request.requestId);
      }
    }
    for (const request of pending) {
      const start = performance.now();
      try {
        const generator = this.need();
        for (const wisp of request.wisps) {
          const wanted = request.part === 'all' ? newestFull.get(wisp.id) : newest.get(wisp.id);
          if (wanted !== request.requestId) continue;
          const strands = generator.generateWisp(wisp, request.hair, request.part);
          this.post(
            {
              type: 'wisp',
              requestId: request.requestId,
              wispId: wisp.id,
              positions: strands.positions,
              strandCount: strands.strandCount,
              pointsPerStrand: strands.pointsPerStrand,
              previewCount: strands.previewCount,
              part: strands.part,
            },
            [strands.positions.buffer],
          );
        }
        this.post({ type: 'done', requestId: request.requestId, milliseconds: performance.now() - start }, []);
      } catch (error) {
        this.post({ type: 'error', requestId: request.requestId, message: error instanceof Error ? error.message : String(error) }, []);
      }
    }
  }

  private need(): HairGenerator {
    if (!this.generator) throw new Error('the hair service has no head yet');
    return this.generator;
  }
}
