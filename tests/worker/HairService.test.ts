import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import { HairGenerator } from '../../src/model/HairGenerator';
import { emptyStyle, type HairStyle } from '../../src/model/HairStyle';
import { createWisp, moveControlPoint } from '../../src/model/ops';
import { HairService } from '../../src/worker/HairService';
import type { HairReply } from '../../src/worker/protocol';

let head: HeadMesh;
let style: HairStyle;

beforeAll(() => {
  head = buildMannequinHead();
  style = emptyStyle(head, 'two wisps');
  style = createWisp(style, { head, triangles: Array.from(head.scalpTriangles.subarray(0, 40)) });
  style = createWisp(style, { head, triangles: Array.from(head.scalpTriangles.subarray(9000, 9040)) });
});

/** A service whose scheduled work runs when the test says so. */
function service() {
  const replies: Array<{ reply: HairReply; transfer: Transferable[] }> = [];
  let pending: (() => void) | null = null;
  const s = new HairService(
    (reply, transfer) => replies.push({ reply, transfer }),
    (run) => {
      pending = run;
    },
  );
  s.handle({ type: 'head', head });
  s.handle({ type: 'roots', settings: { density: style.density, densityScale: style.hair.densityScale, seed: style.hair.seed } });
  return { s, replies, run: () => pending?.() };
}

describe('the hair service', () => {
  it('answers a request with each wisp’s strands, transferred, then done', () => {
    const { s, replies, run } = service();
    s.handle({ type: 'generate', requestId: 1, hair: style.hair, wisps: style.wisps });
    run();
    const wisps = replies.filter((r) => r.reply.type === 'wisp');
    expect(wisps.map((r) => r.reply.type === 'wisp' && r.reply.wispId)).toEqual(style.wisps.map((w) => w.id));
    for (const { reply, transfer } of wisps) {
      if (reply.type !== 'wisp') continue;
      expect(transfer).toEqual([reply.positions.buffer]);
      expect(reply.positions.length).toBe(reply.strandCount * reply.pointsPerStrand * 3);
    }
    expect(replies.at(-1)!.reply).toMatchObject({ type: 'done', requestId: 1 });
  });

  it('gives the same bytes as the generator on this thread', () => {
    const { s, replies, run } = service();
    s.handle({ type: 'generate', requestId: 1, hair: style.hair, wisps: style.wisps });
    run();
    const local = new HairGenerator(head);
    local.setRootSettings({ density: style.density, densityScale: style.hair.densityScale, seed: style.hair.seed });
    for (const { reply } of replies) {
      if (reply.type !== 'wisp') continue;
      const wisp = style.wisps.find((w) => w.id === reply.wispId)!;
      expect(reply.positions).toEqual(local.generateWisp(wisp, style.hair).positions);
    }
  });

  it('skips a wisp that a later queued request asks for again (a drag sends many)', () => {
    const { s, replies, run } = service();
    const wisp = style.wisps[0]!;
    const moved = moveControlPoint(style, { wispId: wisp.id, index: 2, position: [0.02, 0.1, -0.05] });
    s.handle({ type: 'generate', requestId: 1, hair: style.hair, wisps: style.wisps });
    s.handle({ type: 'generate', requestId: 2, hair: style.hair, wisps: [moved.wisps[0]!] });
    run();
    const answered = replies.map((r) => (r.reply.type === 'wisp' ? `${r.reply.requestId}:${r.reply.wispId}` : `${r.reply.type}:${r.reply.requestId}`));
    expect(answered).toEqual([`1:${style.wisps[1]!.id}`, 'done:1', `2:${wisp.id}`, 'done:2']);
  });

  it('reports a failure as an error reply, not a crash', () => {
    const replies: HairReply[] = [];
    let pending: (() => void) | null = null;
    const s = new HairService((reply) => replies.push(reply), (run) => (pending = run));
    s.handle({ type: 'generate', requestId: 5, hair: style.hair, wisps: style.wisps });
    pending!();
    expect(replies).toEqual([{ type: 'error', requestId: 5, message: 'the hair service has no head yet' }]);
  });
});
