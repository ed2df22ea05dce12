/**
 * Surface nets (Gibson 1998) over a grid laid out symmetrically about x = 0,
 * for a signed distance function that is itself symmetric in x.
 *
 * The grid has an even number of samples in x, so no sample lies on the
 * plane and the middle column of cells straddles it. Only the right half
 * (x > 0, plus the middle column) is meshed; the left half is its exact
 * mirror image, vertex for vertex and quad for quad. That gives a mesh whose
 * mirror map is known by construction rather than found by tolerance.
 */

/**
 * Bound on how fast the sculpted field changes per metre. Smooth unions of
 * distance functions change at most 1; the ellipsoid approximations a little
 * more. 2 leaves a wide safety margin for the narrow band below.
 */
const LIPSCHITZ = 2;

export type ScalarField = (x: number, y: number, z: number) => number;

export interface SymmetricGridSpec {
  /** Half width of the grid in x (it spans −halfWidthX … +halfWidthX, rounded up to whole cells). */
  halfWidthX: number;
  minY: number;
  maxY: number;
  minZ: number;
  maxZ: number;
  /** Cell edge length in metres. */
  cell: number;
}

export interface SymmetricQuadMesh {
  /** xyz per vertex, metres. */
  positions: Float64Array;
  /** Four vertex indices per quad, counter-clockwise seen from outside. */
  quads: Uint32Array;
  /** For each vertex, the index of its mirror image (itself on the plane x = 0). */
  vertexMirror: Int32Array;
  /** Quads [0, n/2) lie right of the plane; quad q + n/2 is the mirror of quad q. */
  quadCount: number;
  /** The field as sampled on the grid (exact near the surface, coarse far from it). */
  samples: SampledField;
}

/** A scalar field sampled on a regular grid: value (i, j, k) at origin + (i, j, k)·cell, x fastest. */
export interface SampledField {
  readonly origin: readonly [number, number, number];
  readonly cell: number;
  readonly size: readonly [number, number, number];
  readonly values: Float64Array;
}

/** Trilinear value of a coarse grid at fractional grid coordinates (clamped to the grid). */
function coarseAt(values: Float64Array, nx: number, ny: number, nz: number, fx: number, fy: number, fz: number): number {
  const i = Math.min(nx - 2, Math.max(0, Math.floor(fx)));
  const j = Math.min(ny - 2, Math.max(0, Math.floor(fy)));
  const k = Math.min(nz - 2, Math.max(0, Math.floor(fz)));
  const u = Math.min(1, Math.max(0, fx - i));
  const v = Math.min(1, Math.max(0, fy - j));
  const w = Math.min(1, Math.max(0, fz - k));
  const at = (a: number, b: number, c: number): number => values[((k + c) * ny + (j + b)) * nx + (i + a)]!;
  const x00 = at(0, 0, 0) + u * (at(1, 0, 0) - at(0, 0, 0));
  const x10 = at(0, 1, 0) + u * (at(1, 1, 0) - at(0, 1, 0));
  const x01 = at(0, 0, 1) + u * (at(1, 0, 1) - at(0, 0, 1));
  const x11 = at(0, 1, 1) + u * (at(1, 1, 1) - at(0, 1, 1));
  const y0 = x00 + v * (x10 - x00);
  const y1 = x01 + v * (x11 - x01);
  return y0 + w * (y1 - y0);
}

/** Mesh the zero set of `field` (negative inside) over a grid symmetric about x = 0. */
export function symmetricSurfaceNets(field: ScalarField, spec: SymmetricGridSpec): SymmetricQuadMesh {
  const h = spec.cell;
  const halfCellsX = Math.ceil(spec.halfWidthX / h - 0.5);
  const nx = 2 * halfCellsX + 2; // even: samples at ±h/2, ±3h/2, …
  const ny = Math.ceil((spec.maxY - spec.minY) / h) + 1;
  const nz = Math.ceil((spec.maxZ - spec.minZ) / h) + 1;
  const xOf = (i: number): number => (i - (nx - 1) / 2) * h;
  const yOf = (j: number): number => spec.minY + j * h;
  const zOf = (k: number): number => spec.minZ + k * h;

  // Samples: evaluate the right half, copy to the left. A coarse pass at
  // every second sample first: where it proves a fine sample is more than a
  // cell from the surface, only its sign matters, and it is copied.
  const sampleIndex = (i: number, j: number, k: number): number => (k * ny + j) * nx + i;
  const values = new Float64Array(nx * ny * nz);
  const halfX = nx / 2;
  const coarse = (n: number): number => Math.floor((n - 1) / 2) + 1;
  const cnx = coarse(nx - halfX);
  const cny = coarse(ny);
  const cnz = coarse(nz);
  const coarseValues = new Float64Array(cnx * cny * cnz);
  for (let ck = 0; ck < cnz; ck++) {
    for (let cj = 0; cj < cny; cj++) {
      for (let ci = 0; ci < cnx; ci++) {
        coarseValues[(ck * cny + cj) * cnx + ci] = field(xOf(halfX + 2 * ci), yOf(2 * cj), zOf(2 * ck));
      }
    }
  }
  // A fine sample is at most √3·h from its nearest coarse one; the field
  // changes by at most LIPSCHITZ per metre, so this margin keeps every
  // sign change, and every value an edge crossing uses, exact.
  const far = LIPSCHITZ * (Math.sqrt(3) + 1) * h;
  for (let k = 0; k < nz; k++) {
    const z = zOf(k);
    const ck = Math.min(cnz - 1, Math.round(k / 2));
    for (let j = 0; j < ny; j++) {
      const y = yOf(j);
      const cj = Math.min(cny - 1, Math.round(j / 2));
      for (let i = halfX; i < nx; i++) {
        const ci = Math.min(cnx - 1, Math.round((i - halfX) / 2));
        const near = coarseValues[(ck * cny + cj) * cnx + ci]!;
        let v: number;
        if (Math.abs(near) > far) {
          // Only the sign matters to the mesher here; the distance grid made
          // from these samples wants a smooth field, so interpolate the coarse
          // pass rather than copy it (copies would make flat steps).
          const smooth = coarseAt(coarseValues, cnx, cny, cnz, (i - halfX) / 2, j / 2, k / 2);
          v = smooth * near > 0 && Math.abs(smooth) > LIPSCHITZ * h ? smooth : near;
        } else {
          v = field(xOf(i), y, z);
        }
        values[sampleIndex(i, j, k)] = v;
        values[sampleIndex(nx - 1 - i, j, k)] = v;
      }
    }
  }
  const inside = (s: number): boolean => values[s]! < 0;

  // Cells: the one at (i, j, k) spans samples i…i+1 etc. Middle column: i = halfX − 1.
  const cx = nx - 1;
  const cy = ny - 1;
  const cz = nz - 1;
  const middle = halfX - 1;
  const cellIndex = (i: number, j: number, k: number): number => (k * cy + j) * cx + i;
  const cellVertex = new Int32Array(cx * cy * cz).fill(-1);
  const positions: number[] = [];
  const mirrorOf: number[] = [];

  const edgeCorners: ReadonlyArray<readonly [number, number]> = [
    [0, 1], [2, 3], [4, 5], [6, 7], // along x
    [0, 2], [1, 3], [4, 6], [5, 7], // along y
    [0, 4], [1, 5], [2, 6], [3, 7], // along z
  ];
  const cornerValue = new Float64Array(8);

  /** Vertex of cell (i, j, k) on the right half or middle column; creates it and its mirror. */
  const vertexOf = (i: number, j: number, k: number): number => {
    const c = cellIndex(i, j, k);
    const existing = cellVertex[c]!;
    if (existing >= 0) return existing;
    for (let corner = 0; corner < 8; corner++) {
      cornerValue[corner] = values[sampleIndex(i + (corner & 1), j + ((corner >> 1) & 1), k + ((corner >> 2) & 1))]!;
    }
    let sx = 0;
    let sy = 0;
    let sz = 0;
    let crossings = 0;
    for (const [a, b] of edgeCorners) {
      const va = cornerValue[a]!;
      const vb = cornerValue[b]!;
      if (va < 0 === vb < 0) continue;
      const t = va / (va - vb);
      sx += (a & 1) + t * ((b & 1) - (a & 1));
      sy += ((a >> 1) & 1) + t * (((b >> 1) & 1) - ((a >> 1) & 1));
      sz += ((a >> 2) & 1) + t * (((b >> 2) & 1) - ((a >> 2) & 1));
      crossings++;
    }
    const px = i === middle ? 0 : xOf(i) + (sx / crossings) * h;
    const py = yOf(j) + (sy / crossings) * h;
    const pz = zOf(k) + (sz / crossings) * h;
    const id = positions.length / 3;
    positions.push(px, py, pz);
    cellVertex[c] = id;
    if (i === middle) {
      mirrorOf.push(id);
    } else {
      const mirrorId = id + 1;
      positions.push(-px, py, pz);
      mirrorOf.push(mirrorId, id);
      cellVertex[cellIndex(cx - 1 - i, j, k)] = mirrorId;
    }
    return id;
  };

  const right: number[] = [];
  const emit = (flip: boolean, a: number, b: number, c: number, d: number): void => {
    if (flip) right.push(a, d, c, b);
    else right.push(a, b, c, d);
  };

  // Quads: one per sign-changing grid edge, joining the four cells around it.
  // Right half only: x-edges starting at i ≥ halfX, y/z-edges on samples i ≥ halfX.
  for (let k = 1; k < nz - 1; k++) {
    for (let j = 1; j < ny - 1; j++) {
      for (let i = halfX; i < nx - 1; i++) {
        const s = sampleIndex(i, j, k);
        const here = inside(s);
        // x-edge (i → i+1): normal ±x; cells (i, j-1..j, k-1..k).
        if (here !== inside(sampleIndex(i + 1, j, k))) {
          emit(!here, vertexOf(i, j - 1, k - 1), vertexOf(i, j, k - 1), vertexOf(i, j, k), vertexOf(i, j - 1, k));
        }
        // y-edge (j → j+1): normal ±y; cells (i-1..i, j, k-1..k).
        if (here !== inside(sampleIndex(i, j + 1, k))) {
          emit(!here, vertexOf(i - 1, j, k - 1), vertexOf(i - 1, j, k), vertexOf(i, j, k), vertexOf(i, j, k - 1));
        }
        // z-edge (k → k+1): normal ±z; cells (i-1..i, j-1..j, k).
        if (here !== inside(sampleIndex(i, j, k + 1))) {
          emit(!here, vertexOf(i - 1, j - 1, k), vertexOf(i, j - 1, k), vertexOf(i, j, k), vertexOf(i - 1, j, k));
        }
      }
    }
  }

  const vertexMirror = Int32Array.from(mirrorOf);
  const half = right.length / 4;
  const quads = new Uint32Array(right.length * 2);
  quads.set(right);
  // Mirrored quads: mirrored vertices, reversed winding so they still face outward.
  for (let q = 0; q < half; q++) {
    const o = (half + q) * 4;
    quads[o] = vertexMirror[right[q * 4]!]!;
    quads[o + 1] = vertexMirror[right[q * 4 + 3]!]!;
    quads[o + 2] = vertexMirror[right[q * 4 + 2]!]!;
    quads[o + 3] = vertexMirror[right[q * 4 + 1]!]!;
  }
  const samples: SampledField = { origin: [xOf(0), yOf(0), zOf(0)], cell: h, size: [nx, ny, nz], values };
  return { positions: Float64Array.from(positions), quads, vertexMirror, quadCount: half * 2, samples };
}
