import { beforeAll, describe, expect, it } from 'vitest';
import { IdleTracker } from '../../src/app/IdleTracker';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import { rootCount, rootDither } from '../../src/geometry/roots/rootCount';
import { HairGenerator } from '../../src/model/HairGenerator';
import { emptyStyle, type HairStyle, type WispId } from '../../src/model/HairStyle';
import { createWisp, deleteWisp, moveControlPoint, setDensity, setHairParams } from '../../src/model/ops';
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

/** A client that has grown the whole style (its arrivals then cleared), and the style with wisp 1's third control point moved. */
async function grownThenReshaped() {
  const grown = client();
  grown.c.update(style);
  await grown.idle.whenIdle();
  grown.arrived.length = 0;
  const w = style.wisps[1]!;
  return { ...grown, w, moved: moveControlPoint(style, { wispId: w.id, index: 2, position: [0.01, 0.12, -0.02] }) };
}

/** A client whose transport keeps every request and answers none. */
function recording() {
  const sent: HairRequest[] = [];
  const c = new HairClient(head, new IdleTracker(), () => undefined, undefined, () => ({
    post: (request) => sent.push(request),
    terminate: () => undefined,
    inWorker: true,
  }));
  return { c, sent };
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
    const { c, idle, arrived, w, moved } = await grownThenReshaped();
    c.update(moved);
    await idle.whenIdle();
    expect(arrived.map(([id]) => id)).toEqual([w.id]);
    // The same style again: nothing to do.
    arrived.length = 0;
    c.update(moved);
    await idle.whenIdle();
    expect(arrived).toEqual([]);
  });

  it('sends all the root settings and regrows everything when the seed or density scale changes', () => {
    const { c, sent } = recording();
    c.update(style);
    for (const params of [{ densityScale: 0.7 }, { seed: 42 }]) {
      sent.length = 0;
      const next = setHairParams(style, { params });
      c.update(next);
      expect(sent.map((r) => r.type)).toEqual(['roots', 'generate']);
      expect(sent[0]).toEqual({ type: 'roots', settings: { density: next.density, densityScale: next.hair.densityScale, seed: next.hair.seed } });
      expect((sent[1] as Extract<HairRequest, { type: 'generate' }>).wisps).toEqual(next.wisps);
    }
  });

  it('regrows everything when the points per strand change, and removes deleted wisps at once', async () => {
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
      receive({ type: 'wisp', requestId, wispId, positions: new Float32Array([marker, 0, 0]), strandCount: 1, pointsPerStrand: 1, previewCount: 0, part: 'all' });
    // The newer request is answered first; then the old one's reply for w arrives late.
    reply(2, w.id, 2);
    reply(1, w.id, 1);
    reply(1, style.wisps[0]!.id, 1);
    expect(arrived.map(([id, s]) => [id, s!.positions[0]])).toEqual([
      [w.id, 2],
      [style.wisps[0]!.id, 1],
    ]);
  });

  it('after a density dab on one wisp’s triangles tells the worker those densities and asks for exactly that wisp', async () => {
    const w = style.wisps[1]!;
    const triangles = w.triangles.slice(5, 25);
    const painted = setDensity(style, { head, triangles, density: 240 });
    const { c, sent } = recording();
    c.update(style);
    sent.length = 0;
    c.update(painted);
    expect(sent.map((r) => r.type)).toEqual(['density', 'generate']);
    const density = sent[0] as Extract<HairRequest, { type: 'density' }>;
    expect(Array.from(density.edit.triangles)).toEqual([...triangles].sort((a, b) => a - b));
    expect(Array.from(density.edit.densities)).toEqual(triangles.map(() => 240));
    expect((sent[1] as Extract<HairRequest, { type: 'generate' }>).wisps).toEqual([w]);

    // Through the real service: only that wisp arrives, grown as a generator told the whole new map grows it.
    const real = client();
    real.c.update(style);
    await real.idle.whenIdle();
    real.arrived.length = 0;
    real.c.update(painted);
    await real.idle.whenIdle();
    expect(real.arrived.map(([id]) => id)).toEqual([w.id]);
    const fresh = new HairGenerator(head);
    fresh.setRootSettings({ density: painted.density, densityScale: painted.hair.densityScale, seed: painted.hair.seed });
    expect(real.arrived[0]![1]!.positions).toEqual(fresh.generateWisp(w, painted.hair).positions);
  });

  it('asks for no wisp when a density edit changes no wisp’s root count', () => {
    const { c, sent } = recording();
    c.update(style);
    sent.length = 0;
    // Off every wisp: the worker learns the density, nothing grows again.
    const owned = new Set(style.wisps.flatMap((w) => w.triangles));
    const bare = Array.from(head.scalpTriangles).filter((t) => !owned.has(t)).slice(0, 20);
    const offWisps = setDensity(style, { head, triangles: bare, density: 300 });
    c.update(offWisps);
    expect(sent.map((r) => r.type)).toEqual(['density']);
    // On a wisp, by too little to change its triangle's count.
    sent.length = 0;
    const t = style.wisps[0]!.triangles[3]!;
    const same = (d: number) => rootCount(d * 1e4, head.topology.areas[t]!, rootDither(t));
    const nudge = [150.5, 149.5, 151, 149].find((d) => same(d) === same(150))!;
    c.update(setDensity(offWisps, { head, triangles: [t], density: nudge }));
    expect(sent.map((r) => r.type)).toEqual(['density']);
  });

  it('while the preview is drawn asks for only the preview strands of a reshaped wisp, and for its others when the preview ends', async () => {
    const { c, idle, arrived, w, moved } = await grownThenReshaped();
    c.update(moved, true);
    await idle.whenIdle();
    const fresh = new HairGenerator(head);
    fresh.setRootSettings({ density: style.density, densityScale: style.hair.densityScale, seed: style.hair.seed });
    const full = fresh.generateWisp(moved.wisps[1]!, moved.hair);
    expect(arrived.map(([id, s]) => [id, s!.part, s!.strandCount])).toEqual([[w.id, 'preview', full.previewCount]]);
    expect(arrived[0]![1]!.positions).toEqual(full.positions.slice(0, full.previewCount * full.pointsPerStrand * 3));
    arrived.length = 0;
    let done = false;
    c.endPreview(() => (done = true));
    expect(done).toBe(false);
    await idle.whenIdle();
    expect(done).toBe(true);
    expect(arrived.map(([id, s]) => [id, s!.part])).toEqual([[w.id, 'all']]);
    expect(arrived[0]![1]!.positions).toEqual(full.positions);
    // Nothing grown alone since: the next end has nothing to do and says so at once.
    done = false;
    c.endPreview(() => (done = true));
    expect(done).toBe(true);
  });

  it('grows a new wisp, or one with other triangles, in full even while the preview is drawn', () => {
    const { c, sent } = recording();
    c.update(style);
    sent.length = 0;
    const w = style.wisps[0]!;
    const regrown = { ...style, wisps: style.wisps.map((x) => (x === w ? { ...w, triangles: w.triangles.slice(1) } : x)) };
    const added = createWisp(regrown, { head, triangles: Array.from(head.scalpTriangles.subarray(3000, 3020)) });
    c.update(added, true);
    const generates = sent.filter((r): r is Extract<HairRequest, { type: 'generate' }> => r.type === 'generate');
    expect(generates.map((r) => [r.part, r.wisps.map((x) => x.id)])).toEqual([['all', [w.id, added.wisps[3]!.id]]]);
  });

  it('hands on a full reply asked before a preview of the same wisp, and drops a preview a later full request covers', () => {
    let receive: (reply: HairReply) => void = () => undefined;
    const arrived: Array<[WispId, string]> = [];
    const c = new HairClient(head, new IdleTracker(), (id, s) => arrived.push([id, s!.part]), undefined, (r) => {
      receive = r;
      return { post: () => undefined, terminate: () => undefined, inWorker: true };
    });
    const w = style.wisps[0]!;
    c.update(style); // request 1: all three, in full
    const a = moveControlPoint(style, { wispId: w.id, index: 2, position: [0.03, 0.1, -0.05] });
    c.update(a, true); // request 2: w's preview
    const reply = (requestId: number, part: 'all' | 'preview'): void =>
      receive({ type: 'wisp', requestId, wispId: w.id, positions: new Float32Array(3), strandCount: 1, pointsPerStrand: 1, previewCount: 1, part });
    reply(1, 'all');
    reply(2, 'preview');
    c.endPreview(); // request 3: w in full
    const b = moveControlPoint(a, { wispId: w.id, index: 2, position: [0.031, 0.1, -0.05] });
    c.update(b, true); // request 4: w's preview again
    c.update(style); // request 5: w in full (a cancelled stroke, say)
    reply(4, 'preview');
    reply(3, 'all');
    reply(5, 'all');
    expect(arrived).toEqual([
      [w.id, 'all'],
      [w.id, 'preview'],
      [w.id, 'all'],
    ]);
  });
});
