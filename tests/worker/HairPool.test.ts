import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import { emptyStyle, type HairStyle, type Wisp } from '../../src/model/HairStyle';
import { createWisp } from '../../src/model/ops';
import { hairWorkerCount, poolHairServices, splitWisps } from '../../src/worker/HairPool';
import { HairService } from '../../src/worker/HairService';
import type { ConnectHairService, HairPlace } from '../../src/worker/HairTransport';
import type { HairReply, HairRequest } from '../../src/worker/protocol';

type Generate = Extract<HairRequest, { type: 'generate' }>;

let head: HeadMesh;
let style: HairStyle;

beforeAll(() => {
  head = buildMannequinHead();
  style = emptyStyle(head, 'five wisps');
  const patches: Array<[number, number]> = [[0, 30], [4000, 10], [8000, 20], [12000, 5], [16000, 25]];
  for (const [start, size] of patches) style = createWisp(style, { head, triangles: Array.from(head.scalpTriangles.subarray(start, start + size)) });
});

interface Fake {
  readonly sent: HairRequest[];
  readonly reply: (reply: HairReply) => void;
  readonly fail: (message: string) => void;
  terminated: boolean;
}

/** Services that answer only when the test says so. */
function fakes(inWorker = true) {
  const services: Fake[] = [];
  const connect: ConnectHairService = (reply, fail, place: HairPlace = 'worker') => {
    const f: Fake = { sent: [], reply, fail, terminated: false };
    services.push(f);
    return {
      post: (r) => f.sent.push(r),
      terminate: () => {
        f.terminated = true;
      },
      inWorker: inWorker && place === 'worker',
    };
  };
  return { services, connect };
}

const generates = (f: Fake): Generate[] => f.sent.filter((r): r is Generate => r.type === 'generate');

function wispReply(requestId: number, wisp: Wisp, marker: number): HairReply {
  return { type: 'wisp', requestId, wispId: wisp.id, positions: new Float32Array([marker]), strandCount: 1, pointsPerStrand: 1, previewCount: 0, part: 'all' };
}

function request(requestId: number, wisps: readonly Wisp[]): Generate {
  return { type: 'generate', requestId, hair: { pointsPerStrand: 8, seed: 1 }, wisps, part: 'all' };
}

/** What the client was handed, as short strings: "w:<id>" per wisp, "done:<request>", "error:<request>". */
function received() {
  const log: string[] = [];
  const receive = (r: HairReply): void => {
    log.push(r.type === 'wisp' ? `w:${r.wispId}` : `${r.type}:${r.requestId}`);
  };
  return { log, receive };
}

describe('splitWisps', () => {
  it('places every wisp once, the same way every time, with the triangles balanced', () => {
    const shares = splitWisps(style.wisps, 2);
    expect(shares.flat().map((w) => w.id).sort()).toEqual(style.wisps.map((w) => w.id).sort());
    expect(splitWisps(style.wisps, 2)).toEqual(shares);
    const loads = shares.map((s) => s.reduce((sum, w) => sum + w.triangles.length, 0));
    // 30, 25, 20, 10, 5 triangles: largest first onto the lighter share gives 45 and 45.
    expect(loads).toEqual([45, 45]);
  });

  it('hands one wisp to one share and leaves the rest empty', () => {
    const shares = splitWisps(style.wisps.slice(0, 1), 3);
    expect(shares.map((s) => s.length)).toEqual([1, 0, 0]);
  });
});

describe('hairWorkerCount', () => {
  it('runs one worker a core, at least one and at most four', () => {
    expect([undefined, 0, 1, 2, 3, 8, 64].map(hairWorkerCount)).toEqual([1, 1, 1, 2, 3, 4, 4]);
  });
});

describe('poolHairServices', () => {
  it('sends head, roots and density edits to every service and splits the wisps of a generate', () => {
    const { services, connect } = fakes();
    const { receive } = received();
    const pool = poolHairServices(connect, 2)(receive, () => {});
    pool.post({ type: 'head', head });
    pool.post({ type: 'roots', settings: { density: style.density, densityScale: 1, seed: 1 } });
    pool.post(request(1, style.wisps));
    expect(services.map((s) => s.sent[0]!.type)).toEqual(['head', 'head']);
    expect(services.map((s) => s.sent[1]!.type)).toEqual(['roots', 'roots']);
    const [a, b] = services.map((s) => generates(s)[0]!.wisps.map((w) => w.id));
    expect([...a!, ...b!].sort()).toEqual(style.wisps.map((w) => w.id).sort());
    expect(a!.length).toBeGreaterThan(0);
    expect(b!.length).toBeGreaterThan(0);
  });

  it('hands replies on in the order one service gives them, whichever service answers first', () => {
    const { services, connect } = fakes();
    const { log, receive } = received();
    const pool = poolHairServices(connect, 2)(receive, () => {});
    pool.post(request(1, style.wisps));
    pool.post(request(2, style.wisps.slice(0, 2)));
    const [first, second] = services;
    // The second service answers both requests before the first says anything.
    for (const r of generates(second!)) {
      for (const w of r.wisps) second!.reply(wispReply(r.requestId, w, 0));
      second!.reply({ type: 'done', requestId: r.requestId, milliseconds: 1 });
    }
    // The request lists the first service's largest wisp first: nothing can be handed on yet.
    expect(log).toEqual([]);
    for (const r of generates(first!)) {
      for (const w of r.wisps) first!.reply(wispReply(r.requestId, w, 0));
      first!.reply({ type: 'done', requestId: r.requestId, milliseconds: 1 });
    }
    const ids = style.wisps.map((w) => w.id);
    expect(log).toEqual([...ids.map((id) => `w:${id}`), 'done:1', ...ids.slice(0, 2).map((id) => `w:${id}`), 'done:2']);
  });

  it('leaves out a wisp its service skipped, and reports an error once the request is over', () => {
    const { services, connect } = fakes();
    const { log, receive } = received();
    const pool = poolHairServices(connect, 2)(receive, () => {});
    pool.post(request(7, style.wisps));
    const [a, b] = services.map((s) => generates(s)[0]!);
    // The first skips all its wisps (a newer request asked again); the second fails after one wisp.
    services[0]!.reply({ type: 'done', requestId: 7, milliseconds: 0 });
    const listedFirst = style.wisps.find((w) => b!.wisps.includes(w))!;
    services[1]!.reply(wispReply(7, listedFirst, 0));
    expect(log).toEqual([`w:${listedFirst.id}`]);
    services[1]!.reply({ type: 'error', requestId: 7, message: 'boom' });
    expect(log).toEqual([`w:${listedFirst.id}`, 'error:7']);
    expect(a!.wisps.length).toBeGreaterThan(0);
  });

  it('reports any service failing, and nothing after it is terminated', () => {
    const { services, connect } = fakes();
    const { log, receive } = received();
    const failures: string[] = [];
    const pool = poolHairServices(connect, 3)(receive, (m) => failures.push(m));
    pool.post(request(1, style.wisps));
    services[2]!.fail('hair worker failed: it stopped');
    expect(failures).toEqual(['hair worker failed: it stopped']);
    pool.terminate();
    expect(services.every((s) => s.terminated)).toBe(true);
    for (const s of services) for (const r of generates(s)) s.reply({ type: 'done', requestId: r.requestId, milliseconds: 0 });
    expect(log).toEqual([]);
    expect(failures.length).toBe(1);
  });

  it('runs one service on this thread where workers cannot start', () => {
    const { services, connect } = fakes(false);
    const pool = poolHairServices(connect, 4)(() => {}, () => {});
    expect(pool.inWorker).toBe(false);
    // The one it tried, terminated, and the one it kept.
    expect(services.length).toBe(2);
    expect(services[0]!.terminated).toBe(true);
    expect(services[1]!.terminated).toBe(false);
  });

  it('grows the same strands, handed on in the same order, as one service', () => {
    const run = (size: number, order: (n: number) => number[]): Array<[string, number, number[]]> => {
      const pending: Array<() => void> = [];
      const connect: ConnectHairService = (reply) => {
        const service = new HairService(
          (r) => reply(r),
          (drain) => pending.push(drain),
        );
        return { post: (r) => service.handle(r), terminate: () => {}, inWorker: true };
      };
      const out: Array<[string, number, number[]]> = [];
      const pool = poolHairServices(connect, size)(
        (r) => {
          if (r.type === 'wisp') out.push([r.wispId, r.requestId, Array.from(r.positions.subarray(0, 12))]);
          else out.push([r.type, r.requestId, []]);
        },
        () => {},
      );
      pool.post({ type: 'head', head });
      pool.post({ type: 'roots', settings: { density: style.density, densityScale: style.hair.densityScale, seed: style.hair.seed } });
      pool.post(request(1, style.wisps));
      pool.post(request(2, [style.wisps[3]!, style.wisps[0]!]));
      for (const i of order(pending.length)) pending[i]!();
      // What the client keeps: a wisp's reply to the newest request that asked for it (one service skips the older ones; a pool may grow them on another service, and the client drops them).
      const newest = new Map<string, number>([[style.wisps[3]!.id, 2], [style.wisps[0]!.id, 2]]);
      return out.filter(([id, requestId]) => id === 'done' || requestId === (newest.get(id) ?? 1));
    };
    const one = run(1, (n) => [...Array(n).keys()]);
    const two = run(2, (n) => [...Array(n).keys()].reverse());
    expect(one.length).toBeGreaterThan(style.wisps.length);
    expect(two).toEqual(one);
  });
});
