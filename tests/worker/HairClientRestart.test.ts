import { beforeAll, describe, expect, it } from 'vitest';
import { IdleTracker } from '../../src/app/IdleTracker';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import { HairGenerator } from '../../src/model/HairGenerator';
import { emptyStyle, type HairStyle, type WispId } from '../../src/model/HairStyle';
import { createWisp, deleteWisp, moveControlPoint, setDensity, setHairParams } from '../../src/model/ops';
import { HairClient, type ArrivedStrands } from '../../src/worker/HairClient';
import { connectHairService, type ConnectHairService, type HairPlace } from '../../src/worker/HairTransport';
import type { HairReply, HairRequest } from '../../src/worker/protocol';
import { RestartLimit } from '../../src/worker/RestartLimit';

type Generate = Extract<HairRequest, { type: 'generate' }>;

let head: HeadMesh;
let style: HairStyle;

beforeAll(() => {
  head = buildMannequinHead();
  style = emptyStyle(head, 'four wisps');
  for (const start of [0, 5000, 10000, 15000]) style = createWisp(style, { head, triangles: Array.from(head.scalpTriangles.subarray(start, start + 20)) });
});

/** One started transport as the fake sees it: what it was sent, and its two callbacks. */
interface FakeWorker {
  readonly place: HairPlace;
  readonly sent: HairRequest[];
  readonly reply: (reply: HairReply) => void;
  readonly fail: (message: string) => void;
  terminated: boolean;
}

/**
 * Workers that answer only when the test says so. The main-thread fallback
 * is the real service on this thread, so the hair it grows can be checked.
 */
function fakeWorkers() {
  const workers: FakeWorker[] = [];
  const connect: ConnectHairService = (reply, fail, place = 'worker') => {
    if (place === 'main-thread') return connectHairService(reply, fail, 'main-thread');
    const w: FakeWorker = { place, sent: [], reply, fail, terminated: false };
    workers.push(w);
    const terminate = (): void => {
      w.terminated = true;
    };
    return { post: (r) => w.sent.push(r), terminate, inWorker: true };
  };
  return { workers, connect };
}

function generates(w: FakeWorker): Generate[] {
  return w.sent.filter((r): r is Generate => r.type === 'generate');
}

/** Answers a generate request with one marker point per wisp, then done. */
function answer(w: FakeWorker, request: Generate, marker: number): void {
  for (const wisp of request.wisps) {
    w.reply({ type: 'wisp', requestId: request.requestId, wispId: wisp.id, positions: new Float32Array([marker, 0, 0]), strandCount: 1, pointsPerStrand: 1, previewCount: 0, part: 'all' });
  }
  w.reply({ type: 'done', requestId: request.requestId, milliseconds: 0 });
}

function studio(limit = new RestartLimit()) {
  const idle = new IdleTracker();
  const arrived: Array<[WispId, ArrivedStrands | null]> = [];
  const reports: string[] = [];
  const fake = fakeWorkers();
  const client = new HairClient(head, idle, (id, s) => arrived.push([id, s]), (m) => reports.push(m), fake.connect, limit);
  return { client, idle, arrived, reports, ...fake };
}

describe('the hair client when its worker crashes', () => {
  it('starts a new worker and sends it the head, the roots and every wisp of the latest style', async () => {
    const { client, idle, arrived, reports, workers } = studio();
    // Three updates: the first answered, the last two still in flight when the worker dies.
    client.update(style);
    answer(workers[0]!, generates(workers[0]!)[0]!, 1);
    const moved = moveControlPoint(style, { wispId: style.wisps[1]!.id, index: 2, position: [0.01, 0.12, -0.02] });
    client.update(moved);
    const latest = setHairParams(deleteWisp(moved, { wispId: moved.wisps[0]!.id }), { params: { densityScale: 0.5 } });
    client.update(latest);
    expect(idle.busy).toBe(true);
    arrived.length = 0;

    workers[0]!.fail('hair worker failed: boom');
    expect(workers[0]!.terminated).toBe(true);
    expect(workers).toHaveLength(2);
    const second = workers[1]!;
    expect(second.place).toBe('worker');
    expect(second.sent.map((r) => r.type)).toEqual(['head', 'roots', 'generate']);
    expect(second.sent[0]).toEqual({ type: 'head', head });
    expect(second.sent[1]).toEqual({ type: 'roots', settings: { density: latest.density, densityScale: 0.5, seed: latest.hair.seed } });
    const regrow = generates(second)[0]!;
    // The very wisp objects of the latest style, every one of them.
    expect(regrow.wisps).toEqual(latest.wisps);
    regrow.wisps.forEach((w, i) => expect(w).toBe(latest.wisps[i]));
    expect(regrow.hair).toEqual({ pointsPerStrand: latest.hair.pointsPerStrand, seed: latest.hair.seed });
    expect(client.inWorker).toBe(true);
    expect(client.restarts).toBe(1);
    expect(reports).toEqual(['hair worker failed: boom; started it again and regrowing the hair']);

    // The studio waits for the new worker, not for the dead one's work.
    expect(idle.busy).toBe(true);
    answer(second, regrow, 2);
    await idle.whenIdle();
    expect(arrived.map(([id, s]) => [id, s!.positions[0]])).toEqual(latest.wisps.map((w) => [w.id, 2]));

    // Later edits go to the new worker alone.
    const edited = moveControlPoint(latest, { wispId: latest.wisps[0]!.id, index: 1, position: [0.02, 0.11, -0.01] });
    client.update(edited);
    expect(generates(second).at(-1)!.wisps.map((w) => w.id)).toEqual([latest.wisps[0]!.id]);
    expect(generates(workers[0]!)).toHaveLength(3);
  });

  it('after density edits sent as changes, gives a restarted worker the latest density map in full', async () => {
    const { client, idle, arrived, workers } = studio();
    client.update(style);
    answer(workers[0]!, generates(workers[0]!)[0]!, 1);
    const w = style.wisps[2]!;
    const once = setDensity(style, { head, triangles: w.triangles.slice(0, 10), density: 220 });
    const twice = setDensity(once, { head, triangles: w.triangles.slice(5, 15), density: 90 });
    client.update(once);
    client.update(twice);
    const first = workers[0]!;
    expect(first.sent.map((r) => r.type)).toEqual(['head', 'roots', 'generate', 'density', 'generate', 'density', 'generate']);
    expect(generates(first).slice(1).map((r) => r.wisps.map((x) => x.id))).toEqual([[w.id], [w.id]]);

    first.fail('hair worker failed: boom');
    const second = workers[1]!;
    expect(second.sent.map((r) => r.type)).toEqual(['head', 'roots', 'generate']);
    expect(second.sent[1]).toEqual({ type: 'roots', settings: { density: twice.density, densityScale: twice.hair.densityScale, seed: twice.hair.seed } });
    expect(generates(second)[0]!.wisps).toEqual(twice.wisps);
    arrived.length = 0;
    answer(second, generates(second)[0]!, 2);
    await idle.whenIdle();
    expect(arrived.map(([id, s]) => [id, s!.positions[0]])).toEqual(twice.wisps.map((x) => [x.id, 2]));
  });

  it('ignores whatever the dead worker still says', async () => {
    const { client, idle, arrived, reports, workers } = studio();
    client.update(style);
    const dead = workers[0]!;
    const lost = generates(dead)[0]!;
    dead.fail('hair worker failed: boom');
    const regrow = generates(workers[1]!)[0]!;
    // Late replies from the dead one, even under the new request's id, and a second failure report.
    answer(dead, lost, 1);
    answer(dead, regrow, 1);
    dead.fail('hair worker failed: a reply could not be read');
    expect(arrived).toEqual([]);
    expect(idle.busy).toBe(true);
    expect(workers).toHaveLength(2);
    expect(reports).toHaveLength(1);
    answer(workers[1]!, regrow, 2);
    await idle.whenIdle();
    expect(arrived.map(([, s]) => s!.positions[0])).toEqual(style.wisps.map(() => 2));
    expect(client.restarts).toBe(1);
  });

  it('after three restarts within a minute grows the hair on the main thread, every wisp as the model makes it', async () => {
    let now = 0;
    const { client, idle, arrived, reports, workers } = studio(new RestartLimit(3, 60_000, () => now));
    client.update(style);
    for (let crash = 0; crash < 3; crash++) {
      now += 1000;
      workers.at(-1)!.fail(`hair worker failed: crash ${crash}`);
    }
    expect(workers).toHaveLength(4);
    expect(client.inWorker).toBe(true);
    now += 1000;
    workers.at(-1)!.fail('hair worker failed: crash 3');
    expect(workers).toHaveLength(4);
    expect(workers.every((w) => w.terminated)).toBe(true);
    expect(client.inWorker).toBe(false);
    expect(client.restarts).toBe(3);
    expect(reports.at(-1)).toBe('hair worker failed: crash 3; it failed too often, so the hair now grows on the main thread (slower)');

    await idle.whenIdle();
    const generator = new HairGenerator(head);
    generator.setRootSettings({ density: style.density, densityScale: style.hair.densityScale, seed: style.hair.seed });
    expect(arrived.map(([id]) => id)).toEqual(style.wisps.map((w) => w.id));
    for (const [id, strands] of arrived) {
      const wisp = style.wisps.find((w) => w.id === id)!;
      expect(strands!.positions).toEqual(generator.generateWisp(wisp, style.hair).positions);
    }
  });
});
