import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { writeHair } from '../../src/io/groom/writeHair';
import type { GroomReply } from '../../src/worker/groomProtocol';
import { GroomService } from '../../src/worker/GroomService';

function service(): { service: GroomService; replies: GroomReply[] } {
  const replies: GroomReply[] = [];
  return { service: new GroomService((reply) => replies.push(reply)), replies };
}

/** Two strands of 3 and 2 points, in mm. */
function smallHair(): Uint8Array {
  return writeHair({ strandCount: 2, firstPoint: Uint32Array.from([0, 3, 5]), points: Float32Array.from([0, 100, 0, 0, 50, 0, 0, 0, 0, 10, 100, 0, 10, 20, 0]) });
}

describe('GroomService', () => {
  it('reads a file, reports how the hair hangs, places it and writes the file’s own numbers back', () => {
    const { service: s, replies } = service();
    const bytes = smallHair();
    s.handle({ type: 'read', requestId: 1, bytes: bytes.slice(), fileName: 'two.hair' });
    const read = replies.find((r) => r.type === 'read');
    expect(read && read.type === 'read' && read.summary).toMatchObject({ format: 'hair', strandCount: 2, pointCount: 5 });
    if (read?.type !== 'read') throw new Error('no read reply');
    expect(read.summary.hang[1]).toBeCloseTo(-90, 5);
    expect(Array.from(read.roots)).toEqual([0, 100, 0, 10, 100, 0]);
    s.handle({ type: 'place', requestId: 2, placement: { scale: 0.001, offset: [0, 0.1, 0], up: '+y', turn: 0 }, pointsPerStrand: 4 });
    const placed = replies.find((r) => r.type === 'placed');
    if (placed?.type !== 'placed') throw new Error('no placed reply');
    expect(placed.positions.length).toBe(2 * 4 * 3);
    expect(placed.positions[1]).toBeCloseTo(0.2, 6);
    s.handle({ type: 'export', requestId: 3 });
    const exported = replies.find((r) => r.type === 'exported');
    if (exported?.type !== 'exported') throw new Error('no exported reply');
    expect(Array.from(exported.bytes)).toEqual(Array.from(bytes));
  });

  it('answers a bad file with the reader’s message and keeps the groom it had', () => {
    const { service: s, replies } = service();
    s.handle({ type: 'read', requestId: 1, bytes: smallHair(), fileName: 'two.hair' });
    s.handle({ type: 'read', requestId: 2, bytes: smallHair().slice(0, 140), fileName: 'cut.hair' });
    const error = replies.find((r) => r.type === 'error');
    expect(error?.type === 'error' && error.message).toMatch(/bytes/);
    s.handle({ type: 'export', requestId: 3 });
    expect(replies.at(-1)?.type).toBe('exported');
  });

  const data = resolve(process.cwd(), '../shared/data/hair/Bangs_100.hair');
  it.skipIf(!existsSync(data))('re-exports the real Bangs_100.hair byte for byte', () => {
    const { service: s, replies } = service();
    const bytes = new Uint8Array(readFileSync(data));
    s.handle({ type: 'read', requestId: 1, bytes: bytes.slice(), fileName: 'Bangs_100.hair' });
    s.handle({ type: 'export', requestId: 2 });
    const exported = replies.find((r) => r.type === 'exported');
    expect(exported?.type === 'exported' && Buffer.from(exported.bytes).equals(Buffer.from(bytes))).toBe(true);
  });
});
