/**
 * Orders points along a 3D Hilbert curve. Triangles numbered in this order
 * make compact scalp regions into few runs of consecutive indices, which
 * keeps the triangle lists of wisps small in documents and share links.
 */

const BITS = 10; // 1024 cells per axis
const INDEX_RANGE = 2 ** 22;

/** Hilbert index of integer coordinates (each < 2^BITS), after Skilling (2004). */
export function hilbertIndex3(xIn: number, yIn: number, zIn: number): number {
  let x = xIn;
  let y = yIn;
  let z = zIn;
  const top = 1 << (BITS - 1);
  // Inverse undo of the excess work (Skilling's AxesToTranspose), unrolled over the three axes.
  for (let q = top; q > 1; q >>= 1) {
    const p = q - 1;
    if (x & q) x ^= p;
    if (y & q) {
      x ^= p;
    } else {
      const t = (x ^ y) & p;
      x ^= t;
      y ^= t;
    }
    if (z & q) {
      x ^= p;
    } else {
      const t = (x ^ z) & p;
      x ^= t;
      z ^= t;
    }
  }
  // Gray encode.
  y ^= x;
  z ^= y;
  let t = 0;
  for (let q = top; q > 1; q >>= 1) if (z & q) t ^= q - 1;
  x ^= t;
  y ^= t;
  z ^= t;
  // Interleave the transposed bits, most significant first.
  let index = 0;
  for (let bit = BITS - 1; bit >= 0; bit--) {
    index = index * 8 + ((x >> bit) & 1) * 4 + ((y >> bit) & 1) * 2 + ((z >> bit) & 1);
  }
  return index;
}

/** The permutation that sorts points (xyz triples) along a Hilbert curve over their bounding box. */
export function hilbertPermutation(points: ArrayLike<number>): Uint32Array {
  const count = points.length / 3;
  if (count > INDEX_RANGE) throw new RangeError(`hilbertPermutation: ${count} points is more than ${INDEX_RANGE}`);
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < count; i++) {
    for (let k = 0; k < 3; k++) {
      min[k] = Math.min(min[k]!, points[i * 3 + k]!);
      max[k] = Math.max(max[k]!, points[i * 3 + k]!);
    }
  }
  const extent = Math.max(max[0]! - min[0]!, max[1]! - min[1]!, max[2]! - min[2]!) || 1;
  const scale = ((1 << BITS) - 1) / extent;
  // Sort keys with the point's index packed below them: a plain numeric
  // typed-array sort, no comparator (Hilbert keys < 2^30, indices < 2^22).
  const packed = new Float64Array(count);
  for (let i = 0; i < count; i++) {
    const key = hilbertIndex3(
      Math.round((points[i * 3]! - min[0]!) * scale),
      Math.round((points[i * 3 + 1]! - min[1]!) * scale),
      Math.round((points[i * 3 + 2]! - min[2]!) * scale),
    );
    packed[i] = key * INDEX_RANGE + i;
  }
  packed.sort();
  const order = new Uint32Array(count);
  for (let i = 0; i < count; i++) order[i] = packed[i]! % INDEX_RANGE;
  return order;
}
