import { beforeAll, describe, expect, it } from 'vitest';
import { IdleTracker } from '../../src/app/IdleTracker';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import { emptyStyle, type HairStyle, type WispId } from '../../src/model/HairStyle';
import { createWisp, deleteWisp, moveControlPoint, setHairParams } from '../../src/model/ops';
import { HairClient, type ArrivedStrands } from '../../src/worker/HairClient';
import type { HairReply, HairRequest } from '../../src/worker/protocol';

let head: HeadMesh;
let style: HairStyle;

beforeAll(() => {
  head = buildMannequinHead();
  style = emptyStyle(head, 'three wisps');
  for (const start of [0, 7000, 14000]) style = createWisp(style, { head, triangles: Array.from(head.scalpTriangles.subarray(start, start + 30)) });
});

/** A client with no Worker available (as in Node): it falls back to the same service on this thread. */
function client() {
  const idle = new IdleTracker();
  const arrived: Array<[WispId, ArrivedStrands | null]> = [];
  const c = new HairClient(head, idle, (id, strands) => arrived.push([id, strands]));
  return { c, idle, arrived };
}

describe('the hair client', () => {
  it('falls back to this thread when there are no workers, and asks for every wisp at first', async () => {
    const { c, idle, arrived } = client();
    expect(c.inWorker).toBe(false);
    c.update(style);
    await idle.whenIdle();
    expect(arrived.map(([id]) => id).sort()).toEqual(style.wisps.map((w) => w.id).sort());
    expect(arrived.every(([, s]) => s !== null && s.strandCount > 0)).toBe(true);
  });

  it('asks again only for the wisps whose objects changed', async () => {
    const { c, idle, arrived } = client();
    c.update(style);
    await idle.whenIdle();
    arrived.length = 0;
    const w = style.wisps[1]!;
    const moved = moveControlPoint(style, { wispId: w.id, index: 2, position: [0.01, 0.12, -0.02] });
    c.update(moved);
    await idle.whenIdle();
    expect(arrived.map(([id]) => id)).toEqual([w.id]);
    // The same style again: nothing to do.
    arrived.length = 0;
    c.update(moved);
    await idle.whenIdle();
    expect(arrived).toEqual([]);
  });

  it('regrows everything when the roots or points per strand change, and removes deleted wisps at once', async () => {
    const { c, idle, arrived } = client();
    c.update(style);
    await idle.whenIdle();
    arrived.length = 0;
    c.update(setHairParams(style, { params: { pointsPerStrand: 12 } }));
    await idle.whenIdle();
    expect(arrived.length).toBe(3);
    expect(arrived.every(([, s]) => s!.pointsPerStrand === 12)).toBe(true);
    arrived.length = 0;
    const gone = style.wisps[0]!.id;
    c.update(deleteWisp(setHairParams(style, { params: { pointsPerStrand: 12 } }), { wispId: gone }));
    expect(arrived).toEqual([[gone, null]]);
    await idle.whenIdle();
  });

  it('drops a late reply to an older request for the same wisp', () => {
    // A transport that holds requests until the test answers them, in any order.
    const sent: HairRequest[] = [];
    let receive: (reply: HairReply) => void = () => undefined;
    const arrived: Array<[WispId, ArrivedStrands | null]> = [];
    const c = new HairClient(head, new IdleTracker(), (id, s) => arrived.push([id, s]), undefined, (r) => {
      receive = r;
      return { post: (request) => sent.push(request), terminate: () => undefined, inWorker: true };
    });
    const w = style.wisps[2]!;
    c.update(style);
    const second = moveControlPoint(style, { wispId: w.id, index: 2, position: [0.03, 0.1, -0.05] });
    c.update(second);
    const generates = sent.filter((r): r is Extract<HairRequest, { type: 'generate' }> => r.type === 'generate');
    expect(generates.map((r) => r.wisps.map((x) => x.id))).toEqual([style.wisps.map((x) => x.id), [w.id]]);
    const reply = (requestId: number, wispId: WispId, marker: number): void =>
      receive({ type: 'wisp', requestId, wispId, positions: new Float32Array([marker, 0, 0]), strandCount: 1, pointsPerStrand: 1 });
    // The newer request is answered first; then the old one's reply for w arrives late.
    reply(2, w.id, 2);
    reply(1, w.id, 1);
    reply(1, style.wisps[0]!.id, 1);
    expect(arrived.map(([id, s]) => [id, s!.positions[0]])).toEqual([
      [w.id, 2],
      [style.wisps[0]!.id, 1],
    ]);
  });
});
