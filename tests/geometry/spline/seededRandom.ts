/** mulberry32: a tiny seeded PRNG, uniform in [0, 1), so failures replay exactly. */
export function mulberry32(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** n random control points in a 0.2 m box, as a strand's key points might lie. */
export function randomControlPoints(random: () => number, n: number): Float64Array {
  const p = new Float64Array(n * 3);
  for (let i = 0; i < p.length; i++) p[i] = (random() - 0.5) * 0.2;
  return p;
}
