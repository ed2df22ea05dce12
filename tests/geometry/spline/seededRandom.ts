import { Random } from '../../../src/geometry/random';

/** The model's own seeded generator as a function, uniform in [0, 1), so failures replay exactly. */
export function mulberry32(seed: number): () => number {
  const random = new Random(seed);
  return () => random.next();
}

/** n random control points in a 0.2 m box, as a strand's key points might lie. */
export function randomControlPoints(random: () => number, n: number): Float64Array {
  const p = new Float64Array(n * 3);
  for (let i = 0; i < p.length; i++) p[i] = (random() - 0.5) * 0.2;
  return p;
}
