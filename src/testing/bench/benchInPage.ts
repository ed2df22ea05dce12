import type { HeadMesh } from '../../geometry/head/HeadMesh';
import { buildMannequinHead } from '../../geometry/head/mannequin';
import { emptyStyle, type HairStyle } from '../../model/HairStyle';
import { createWisp, moveControlPoint } from '../../model/ops';
import type { HairReply, HairRequest } from '../../worker/protocol';

/** Builds the mannequin `runs` times; each build's duration, ms. */
export function benchHeadBuild(runs: number): number[] {
  return Array.from({ length: runs }, () => {
    const start = performance.now();
    buildMannequinHead();
    return performance.now() - start;
  });
}

/**
 * One wisp of about 1,000 strands through the real hair worker: each run
 * moves the key strand's tip and times request → strands back (transfer
 * included). The first run, which samples the root field, is left out.
 */
export async function benchWispRoundtrip(head: HeadMesh, runs: number): Promise<{ times: number[]; strands: number }> {
  let style: HairStyle = { ...emptyStyle(head, 'bench'), hair: { ...emptyStyle(head, 'bench').hair, pointsPerStrand: 32 } };
  const triangles: number[] = [];
  for (let i = 5000, expected = 0; expected < 1000; i++) {
    const t = head.scalpTriangles[i]!;
    triangles.push(t);
    expected += style.density.default * 1e4 * head.topology.areas[t]!;
  }
  style = createWisp(style, { head, triangles });
  const worker = new Worker(new URL('../../worker/hair.worker.ts', import.meta.url), { type: 'module' });
  const post = (request: HairRequest): void => worker.postMessage(request);
  const replies: Array<(reply: HairReply) => void> = [];
  worker.onmessage = (event: MessageEvent<HairReply>) => replies.shift()?.(event.data);
  post({ type: 'head', head });
  post({ type: 'roots', settings: { density: style.density, densityScale: style.hair.densityScale, seed: style.hair.seed } });
  const times: number[] = [];
  let strands = 0;
  try {
    for (let i = 0; i <= runs; i++) {
      const wisp = style.wisps[0]!;
      const last = wisp.keyStrand.length - 1;
      const tip = wisp.keyStrand[last]!;
      style = moveControlPoint(style, { wispId: wisp.id, index: last, position: [tip[0] + 1e-3 * Math.sin(i), tip[1], tip[2] + 1e-3 * Math.cos(i)] });
      const start = performance.now();
      const reply = await new Promise<HairReply>((resolve) => {
        replies.push(resolve);
        post({ type: 'generate', requestId: i + 1, hair: style.hair, wisps: [style.wisps[0]!], part: 'all' });
      });
      if (reply.type !== 'wisp') throw new Error(`the worker answered ${reply.type}`);
      strands = reply.strandCount;
      // The request's "done" follows; wait for it so runs do not overlap.
      await new Promise<HairReply>((resolve) => replies.push(resolve));
      if (i > 0) times.push(performance.now() - start);
    }
  } finally {
    worker.terminate();
  }
  return { times, strands };
}
