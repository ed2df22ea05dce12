import { readFileSync } from 'node:fs';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { expectedStrandCount } from '../../src/model/density';
import { HairGenerator } from '../../src/model/HairGenerator';
import type { HairStyle } from '../../src/model/HairStyle';
import type { Modifier } from '../../src/model/modifiers';
import { createWisp, moveControlPoint } from '../../src/model/ops';
import { validateStyle } from '../../src/model/validateStyle';
import { median, type BenchResults } from '../table';

function time(run: () => void): number {
  const start = performance.now();
  run();
  return performance.now() - start;
}

/** The smooth-medium preset (wisps over the whole scalp) at a given strand count and points per strand. */
function presetAt(head: HeadMesh, strands: number, pointsPerStrand: number): HairStyle {
  const result = validateStyle(JSON.parse(readFileSync('public/styles/smooth-medium.json', 'utf8')), head);
  if (!result.ok) throw new Error(result.error.message);
  const style = result.style;
  const scale = strands / expectedStrandCount(style, head);
  return { ...style, hair: { ...style.hair, densityScale: scale, pointsPerStrand } };
}

/** Generates every wisp; returns the total strands, points and bytes held. */
function generateAll(generator: HairGenerator, style: HairStyle): { strands: number; points: number; bytes: number } {
  let strands = 0;
  let points = 0;
  let bytes = 0;
  for (const wisp of style.wisps) {
    const result = generator.generateWisp(wisp, style.hair);
    strands += result.strandCount;
    points += result.strandCount * result.pointsPerStrand;
    // What a wisp's result holds: the positions, plus its layout (two numbers and an id).
    bytes += result.positions.byteLength + 3 * 8;
  }
  return { strands, points, bytes };
}

function generatorFor(head: HeadMesh, style: HairStyle): HairGenerator {
  const generator = new HairGenerator(head);
  generator.setRootSettings({ density: style.density, densityScale: style.hair.densityScale, seed: style.hair.seed });
  return generator;
}

/** Rounds of the floor; the best is kept. */
const FLOOR_ROUNDS = 9;

/**
 * The floor for a full generation: writing `floatCount` floats, the size of
 * its output, from JavaScript one coordinate at a time (as the generator
 * writes its points). Into a buffer allocated and written once beforehand, so
 * that the allocation and the page faults of a fresh 38 MB array (which made
 * a fresh-array floor read 16 ms in one run and 112 ms in another) stay out
 * of it; the best of several rounds, since the floor is what the machine can
 * do, and anything above it is noise. (A `fill` would be a memset, ~1 ms, a
 * floor no JavaScript that computes its numbers can reach.)
 */
function writeFloor(floatCount: number): number {
  const out = new Float32Array(floatCount);
  out.fill(0);
  let best = Infinity;
  for (let round = 1; round <= FLOOR_ROUNDS; round++) {
    best = Math.min(
      best,
      time(() => {
        for (let i = 0; i < floatCount; i += 3) {
          out[i] = round;
          out[i + 1] = i * 1e-7;
          out[i + 2] = -round;
        }
      }),
    );
  }
  return best;
}

/**
 * The wisp model in Node: full generations at the paper's scale and at
 * 100k strands (collision included), the floor (writing the same output
 * once, into a buffer made beforehand), one 1,000-strand wisp after a control-point move, bytes per point.
 */
export function benchHairGeneration(head: HeadMesh): BenchResults {
  const results: BenchResults = {};

  // The paper's head: 16,215 strands of 23 points (356,730 segments).
  const paper = presetAt(head, 16_215, 23);
  const paperGenerator = generatorFor(head, paper);
  results['model.paper_roots_ms'] = time(() => paperGenerator.rootField());
  const paperCount = generateAll(paperGenerator, paper);
  results['model.paper_strands'] = paperCount.strands;
  results['model.paper_ms'] = median(Array.from({ length: 5 }, () => time(() => generateAll(paperGenerator, paper))));

  // A full head: 100,000 strands of 32 points.
  const full = presetAt(head, 100_000, 32);
  const fullGenerator = generatorFor(head, full);
  results['model.roots100k_ms'] = time(() => fullGenerator.rootField());
  // The preset as it ships (its wisps carry a clump), the same strands with no modifier at all (the
  // paper's model alone), and with clump, curl, frizz and cut on every wisp (collision included):
  // timed in interleaved rounds, so that the machine's drifts and the compiler's warming fall on all three alike.
  const plain: HairStyle = { ...full, wisps: full.wisps.map((w) => ({ ...w, modifiers: [] })) };
  const stack: Modifier[] = [
    { type: 'clump', amount: 0.6, variation: 0.2, profile: [[0, 0], [1, 1]] },
    { type: 'curl', radius: 0.006, turnsPer10cm: 3, phaseSpread: 0.2, fadeIn: 0.02, profile: [[0, 1], [1, 1]] },
    { type: 'frizz', amplitude: 0.002, frequency: 8, fraction: 0.4, profile: [[0, 0], [1, 1]] },
    { type: 'cut', mode: 'length', length: 0.12, plane: { origin: [0, 0, 0], normal: [0, -1, 0] } },
  ];
  const modified: HairStyle = { ...full, wisps: full.wisps.map((w) => ({ ...w, modifiers: stack })) };
  let held = { strands: 0, points: 0, bytes: 0 };
  const rounds = { preset: [] as number[], plain: [] as number[], modified: [] as number[] };
  // Each generation leaves 38 MB of strands behind: collected before the next is timed (npm run bench
  // gives Node --expose-gc), so that no row pays for another's garbage.
  const collected = (run: () => void): number => {
    (globalThis as { gc?: () => void }).gc?.();
    return time(run);
  };
  for (let round = 0; round < 7; round++) {
    rounds.preset.push(collected(() => (held = generateAll(fullGenerator, full))));
    rounds.plain.push(collected(() => generateAll(fullGenerator, plain)));
    rounds.modified.push(collected(() => generateAll(fullGenerator, modified)));
  }
  results['model.full100k_ms'] = median(rounds.preset);
  results['model.full100k_strands'] = held.strands;
  results['model.floor100k_ms'] = writeFloor(held.points * 3);
  results['model.full100k_plain_ms'] = median(rounds.plain);
  results['model.full100k_modifiers_ms'] = median(rounds.modified);
  results['model.bytes_per_point'] = held.bytes / held.points;

  // One wisp of about 1,000 strands, regenerated after each move of its tip.
  let style = { ...full, wisps: [] as HairStyle['wisps'] };
  const triangles: number[] = [];
  for (let i = 5000, expected = 0; expected < 1000; i++) {
    const t = head.scalpTriangles[i]!;
    triangles.push(t);
    expected += full.density.default * full.hair.densityScale * 1e4 * head.topology.areas[t]!;
  }
  style = createWisp(style, { head, triangles });
  const wispGenerator = generatorFor(head, style);
  let strands = 0;
  const wispTimes: number[] = [];
  for (let i = 0; i < 41; i++) {
    const wisp = style.wisps[0]!;
    const last = wisp.keyStrand.length - 1;
    const tip = wisp.keyStrand[last]!;
    style = moveControlPoint(style, { wispId: wisp.id, index: last, position: [tip[0] + 1e-3 * Math.sin(i), tip[1], tip[2] + 1e-3 * Math.cos(i)] });
    const moved = style.wisps[0]!;
    wispTimes.push(time(() => (strands = wispGenerator.generateWisp(moved, style.hair).strandCount)));
  }
  results['model.wisp1k_strands'] = strands;
  results['model.wisp1k_ms'] = median(wispTimes.slice(1));
  return results;
}
