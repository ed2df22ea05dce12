/**
 * Triangle centroids bucketed into a regular grid of cubes about a
 * triangle's edge across, so a nearest-centroid query (0.3 µs on the
 * mannequin) reads the 27 cubes around a point, a few dozen centroids,
 * instead of all 44k: the Slide brush runs it about twice for every
 * triangle of every sliding wisp on every pointer move.
 */
export class CentroidGrid {
  private readonly origin: readonly [number, number, number];
  private readonly inverseCell: number;
  private readonly cell: number;
  private readonly size: readonly [number, number, number];
  /** Cube k's triangles are items[start[k] … start[k + 1]), their centroids xyz in points. */
  private readonly start: Uint32Array;
  private readonly items: Uint32Array;
  private readonly points: Float64Array;

  constructor(centroids: Float64Array, areas: Float64Array) {
    const count = areas.length;
    let lo: [number, number, number] = [Infinity, Infinity, Infinity];
    let hi: [number, number, number] = [-Infinity, -Infinity, -Infinity];
    let area = 0;
    for (let t = 0; t < count; t++) {
      for (let k = 0; k < 3; k++) {
        lo[k] = Math.min(lo[k]!, centroids[t * 3 + k]!);
        hi[k] = Math.max(hi[k]!, centroids[t * 3 + k]!);
      }
      area += areas[t]!;
    }
    if (count === 0) [lo, hi] = [[0, 0, 0], [0, 0, 0]];
    // About a triangle's edge: most queries end after the first ring of cubes (larger cubes read more centroids, smaller ones more rings).
    const cell = Math.max(1e-4, 1.6 * Math.sqrt(area / Math.max(1, count)));
    const size = [0, 1, 2].map((k) => Math.max(1, Math.ceil((hi[k]! - lo[k]!) / cell) + 1)) as [number, number, number];
    this.origin = lo;
    this.cell = cell;
    this.inverseCell = 1 / cell;
    this.size = size;
    const cubeOf = new Uint32Array(count);
    const start = new Uint32Array(size[0] * size[1] * size[2] + 1);
    for (let t = 0; t < count; t++) {
      const cube = this.cubeAt(centroids[t * 3]!, centroids[t * 3 + 1]!, centroids[t * 3 + 2]!);
      cubeOf[t] = cube;
      start[cube + 1]!++;
    }
    for (let k = 1; k < start.length; k++) start[k]! += start[k - 1]!;
    const fill = start.slice(0, -1);
    this.items = new Uint32Array(count);
    this.points = new Float64Array(count * 3);
    for (let t = 0; t < count; t++) {
      const at = fill[cubeOf[t]!]!++;
      this.items[at] = t;
      this.points.set(centroids.subarray(t * 3, t * 3 + 3), at * 3);
    }
    this.start = start;
  }

  private axisCell(v: number, k: number): number {
    const i = Math.floor((v - this.origin[k]!) * this.inverseCell);
    return i < 0 ? 0 : i >= this.size[k]! ? this.size[k]! - 1 : i;
  }

  private cubeAt(x: number, y: number, z: number): number {
    return (this.axisCell(z, 2) * this.size[1] + this.axisCell(y, 1)) * this.size[0] + this.axisCell(x, 0);
  }

  /** The triangle whose centroid is nearest (x, y, z); −1 for a head without triangles. */
  nearest(x: number, y: number, z: number): number {
    const [nx, ny, nz] = this.size;
    const ci = this.axisCell(x, 0);
    const cj = this.axisCell(y, 1);
    const ck = this.axisCell(z, 2);
    const { start, items, points } = this;
    let best = -1;
    let best2 = Infinity;
    const rings = Math.max(nx, ny, nz);
    for (let r = 0; r <= rings; r++) {
      // Cubes r rings out, the shell of the (2r + 1)³ block.
      for (let k = Math.max(0, ck - r); k <= Math.min(nz - 1, ck + r); k++) {
        const kEdge = k === ck - r || k === ck + r;
        for (let j = Math.max(0, cj - r); j <= Math.min(ny - 1, cj + r); j++) {
          const jEdge = kEdge || j === cj - r || j === cj + r;
          for (let i = Math.max(0, ci - r); i <= Math.min(nx - 1, ci + r); i++) {
            // Inside the shell only its two x faces: jump from one to the other.
            if (!jEdge && i !== ci - r && i !== ci + r) i = ci + r - 1;
            else {
              const cube = (k * ny + j) * nx + i;
              for (let at = start[cube]!; at < start[cube + 1]!; at++) {
                const dx = points[at * 3]! - x;
                const dy = points[at * 3 + 1]! - y;
                const dz = points[at * 3 + 2]! - z;
                const d2 = dx * dx + dy * dy + dz * dz;
                if (d2 < best2 || (d2 === best2 && items[at]! < best)) {
                  best2 = d2;
                  best = items[at]!;
                }
              }
            }
          }
        }
      }
      // Every cube further out lies at least r cubes from the point (a point off
      // the grid is clamped into it, and is further still from those cubes).
      const reach = r * this.cell;
      if (best >= 0 && best2 <= reach * reach) break;
    }
    return best;
  }
}
