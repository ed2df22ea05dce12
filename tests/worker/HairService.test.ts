import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import { HairGenerator } from '../../src/model/HairGenerator';
import { densityChanges } from '../../src/model/density';
import { emptyStyle, type HairStyle } from '../../src/model/HairStyle';
import { createWisp, moveControlPoint, setDensity } from '../../src/model/ops';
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
    s.handle({ type: 'generate', requestId: 1, hair: style.hair, wisps: style.wisps, part: 'all' });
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
    s.handle({ type: 'generate', requestId: 1, hair: style.hair, wisps: style.wisps, part: 'all' });
    run();
    const local = new HairGenerator(head);
    local.setRootSettings({ density: style.density, densityScale: style.hair.densityScale, seed: style.hair.seed });
    for (const { reply } of replies) {
      if (reply.type !== 'wisp') continue;
      const wisp = style.wisps.find((w) => w.id === reply.wispId)!;
      expect(reply.positions).toEqual(local.generateWisp(wisp, style.hair).positions);
    }
  });

  it('takes a density edit for some triangles and grows what a generator told the whole new map grows', () => {
    const { s, replies, run } = service();
    s.handle({ type: 'generate', requestId: 1, hair: style.hair, wisps: style.wisps, part: 'all' });
    run();
    const first = new Map(replies.map(({ reply }) => [reply.type === 'wisp' ? reply.wispId : '', reply.type === 'wisp' ? reply.positions : null]));
    replies.length = 0;
    const painted = setDensity(style, { head, triangles: style.wisps[0]!.triangles.slice(0, 20), density: 320 });
    const changes = densityChanges(head, style.density, painted.density);
    // A request for the other wisp, queued before the edit, is answered after it: its roots are the same either way.
    s.handle({ type: 'generate', requestId: 2, hair: style.hair, wisps: [style.wisps[1]!], part: 'all' });
    s.handle({ type: 'density', edit: { triangles: changes.triangles, densities: changes.after } });
    s.handle({ type: 'generate', requestId: 3, hair: style.hair, wisps: [style.wisps[0]!], part: 'all' });
    run();
    const local = new HairGenerator(head);
    local.setRootSettings({ density: painted.density, densityScale: painted.hair.densityScale, seed: painted.hair.seed });
    const wisps = replies.flatMap(({ reply }) => (reply.type === 'wisp' ? [reply] : []));
    expect(wisps.map((r) => r.wispId)).toEqual([style.wisps[1]!.id, style.wisps[0]!.id]);
    expect(wisps[0]!.positions).toEqual(first.get(style.wisps[1]!.id));
    for (const reply of wisps) expect(reply.positions).toEqual(local.generateWisp(style.wisps.find((w) => w.id === reply.wispId)!, style.hair).positions);
    expect(wisps[1]!.strandCount).toBeGreaterThan(first.get(style.wisps[0]!.id)!.length / (3 * style.hair.pointsPerStrand));
  });

  it('skips a wisp that a later queued request asks for again (a drag sends many)', () => {
    const { s, replies, run } = service();
    const wisp = style.wisps[0]!;
    const moved = moveControlPoint(style, { wispId: wisp.id, index: 2, position: [0.02, 0.1, -0.05] });
    s.handle({ type: 'generate', requestId: 1, hair: style.hair, wisps: style.wisps, part: 'all' });
    s.handle({ type: 'generate', requestId: 2, hair: style.hair, wisps: [moved.wisps[0]!], part: 'all' });
    run();
    const answered = replies.map((r) => (r.reply.type === 'wisp' ? `${r.reply.requestId}:${r.reply.wispId}` : `${r.reply.type}:${r.reply.requestId}`));
    expect(answered).toEqual([`1:${style.wisps[1]!.id}`, 'done:1', `2:${wisp.id}`, 'done:2']);
  });

  it('keeps a full request for a wisp that a later preview asks for (its other strands are still wanted), and skips a preview a later full one covers', () => {
    const { s, replies, run } = service();
    const wisp = style.wisps[0]!;
    const moved = moveControlPoint(style, { wispId: wisp.id, index: 2, position: [0.02, 0.1, -0.05] });
    const again = moveControlPoint(moved, { wispId: wisp.id, index: 2, position: [0.021, 0.1, -0.05] });
    s.handle({ type: 'generate', requestId: 1, hair: style.hair, wisps: [wisp], part: 'all' });
    s.handle({ type: 'generate', requestId: 2, hair: style.hair, wisps: [moved.wisps[0]!], part: 'preview' });
    s.handle({ type: 'generate', requestId: 3, hair: style.hair, wisps: [again.wisps[0]!], part: 'preview' });
    s.handle({ type: 'generate', requestId: 4, hair: style.hair, wisps: [style.wisps[1]!], part: 'preview' });
    s.handle({ type: 'generate', requestId: 5, hair: style.hair, wisps: [style.wisps[1]!], part: 'all' });
    run();
    const answered = replies.map((r) => (r.reply.type === 'wisp' ? `${r.reply.requestId}:${r.reply.part}` : `${r.reply.type}:${r.reply.requestId}`));
    expect(answered).toEqual(['1:all', 'done:1', 'done:2', '3:preview', 'done:3', 'done:4', '5:all', 'done:5']);
    // The preview is the leading strands of what a full request grows for that shape.
    const local = new HairGenerator(head);
    local.setRootSettings({ density: style.density, densityScale: style.hair.densityScale, seed: style.hair.seed });
    const full = local.generateWisp(again.wisps[0]!, style.hair);
    const preview = replies.find((r) => r.reply.type === 'wisp' && r.reply.requestId === 3)!.reply as Extract<HairReply, { type: 'wisp' }>;
    expect(preview.strandCount).toBe(full.previewCount);
    expect(preview.positions).toEqual(full.positions.slice(0, full.previewCount * full.pointsPerStrand * 3));
  });

  it('reports a failure as an error reply, not a crash', () => {
    const replies: HairReply[] = [];
    let pending: (() => void) | null = null;
    const s = new HairService((reply) => replies.push(reply), (run) => (pending = run));
    s.handle({ type: 'generate', requestId: 5, hair: style.hair, wisps: style.wisps, part: 'all' });
    pending!();
    expect(replies).toEqual([{ type: 'error', requestId: 5, message: 'the hair service has no head yet' }]);
  });
});
