/**
 * A head made from a mesh the user brings (readHeadFile gives the raw
 * mesh): cleaned, placed in the head frame at the mannequin's size, with
 * normals, topology, Hilbert-ordered triangles, a mirror map where the
 * mesh is symmetric, a signed distance grid and a first guess at the scalp.
 *
 * The rules, each in its helper:
 * - weld (importedHeadMesh): vertices within 1e-6 of the bounding box
 *   diagonal are one; triangles with a repeated corner, less than 1e-12
 *   diagonal² of area or the corners of an earlier one are dropped;
 *   unused vertices go. Triangles are wound like their neighbours, and each
 *   connected piece with negative signed volume (inside out) is turned.
 * - placement (importedHeadPlacement): the cranium band (the top down to
 *   where its depth reaches half its width) is scaled to the mannequin's
 *   band width, its top put at the mannequin's top and its front-to-back
 *   middle at the mannequin's, x centred on the band's area-weighted mean
 *   x; then the mirror plane is fitted to the head's top 20 cm (shift, and
 *   up to 10° of yaw and roll; importedHeadSymmetry) and, where it fits
 *   clearly better than x = 0, turned onto x = 0 and the band measured and
 *   placed again.
 * - mirror map: mutual nearest mirrored centroids within
 *   max(2 mm, ½ mean edge). The head counts as symmetric when at least 95 %
 *   of its scalp triangles (all triangles if it has no scalp) have a mirror
 *   image; otherwise the map is all −1 and symmetryMessage says why.
 * - default scalp: the mannequin's hairline (isScalpPoint) on the placed
 *   head, for triangles facing away from the middle of the cranium; made
 *   mirror-symmetric where the head is.
 * - distance grid: meshDistanceGrid (3 mm cells, at most 2,000,000 points).
 */

import { count, HeadFileError } from './HeadFileError';
import { checkRawMesh, type RawMesh } from '../mesh/rawMesh';
import { hilbertPermutation } from '../mesh/hilbertOrder';
import { computeTriangleTopology, triangleCentroids, triangleCross } from '../mesh/triangleTopology';
import type { HeadMesh } from './HeadMesh';
import { meanEdgeLength, orientOutward, vertexNormals, weldMesh } from './importedHeadMesh';
import {
  bandMeanX,
  composeAffine,
  craniumPlacement,
  MANNEQUIN_CRANIUM,
  measureCranium,
  transformPoints,
  type Affine,
} from './importedHeadPlacement';
import { fitMirrorPlane, mirrorTriangles } from './importedHeadSymmetry';
import { meshDistanceGrid } from './meshDistanceGrid';
import { adjustMatrix, isUnadjusted, type HeadAdjust } from './headAdjust';
import { orientationMatrix, UPRIGHT, type HeadOrientation } from './headOrientation';
import { isScalpPoint } from './scalpRegion';

/** Styles index an imported head's triangles; bump if anything here renumbers them. */
export const IMPORTED_HEAD_VERSION = 1;

/** Fraction of scalp triangles with a mirror image for Mirror to stay on. */
export const SYMMETRY_THRESHOLD = 0.95;

/** What the import did, for the import dialog. */
export interface ImportReport {
  /** Vertices and triangles of the head. */
  readonly vertices: number;
  readonly triangles: number;
  /** Vertices of the file joined into a coincident one. */
  readonly weldedVertices: number;
  /** Triangles of the file dropped: flat, with a repeated corner, or repeating another. */
  readonly droppedTriangles: number;
  /** Triangles whose winding was turned (to match their neighbours, or outward). */
  readonly flippedTriangles: number;
  /** Triangle edges with no single neighbour across them (0 for a closed manifold). */
  readonly openEdges: number;
  /** Metres per unit of the file. */
  readonly scale: number;
  /** File coordinates to head coordinates: a similarity (scale, rotation, shift), column-major 4 × 4. */
  readonly matrix: readonly number[];
  /** Median distance between the head and its mirror image, metres, near the fitted plane's samples (NaN if it could not be fitted). */
  readonly symmetryDeviation: number;
  /** Fraction of scalp triangles (all triangles if no scalp) with a mirror image. */
  readonly mirroredFraction: number;
  readonly symmetric: boolean;
  /** Why Mirror is off, when it is. */
  readonly symmetryMessage?: string;
}

export interface ImportedHead {
  readonly head: HeadMesh;
  readonly report: ImportReport;
}

export interface ImportOptions {
  /** The head's id (a style names its head by id and version). */
  readonly id: string;
  /** 1 for scalp, else 0, per triangle of this head (as numbered by this build); default: a guess. */
  readonly scalpMask?: Uint8Array;
  /** How the file's axes are stood up before the head is placed; default: upright (y up, face +z). */
  readonly orientation?: HeadOrientation;
  /** A person's correction to the placement found (size, up, forward); default: none. */
  readonly adjust?: HeadAdjust;
}

/** Vertices this close (relative to the bounding box diagonal) are one. */
const WELD_TOLERANCE = 1e-6;
/** Triangles with less area (relative to the diagonal squared) are flat. */
const MIN_AREA = 1e-12;
/** The mirror plane is fitted to this much of the head below its top, metres. */
const FIT_DEPTH = 0.2;
/** How far a reflected sample may be from the surface and still count, metres. */
const FIT_REACH = 0.01;
/** Mirror images of centroids are matched within max(this, ½ mean edge), metres. */
const MIRROR_TOLERANCE = 0.002;
/** A median mirror deviation up to this (metres) is a symmetric shape, whatever the triangles. */
const SYMMETRIC_SHAPE = 0.002;
/** Centre of the mannequin's cranium, from which scalp triangles face away. */
const CRANIUM_CENTRE = [0, MANNEQUIN_CRANIUM.top - 0.09, MANNEQUIN_CRANIUM.midZ] as const;
/** Least cosine between a scalp triangle's normal and the way out from CRANIUM_CENTRE. */
const SCALP_FACING = 0.2;

/**
 * The head for `raw` (as readHeadFile gives it; checked again here): see
 * the module comment for what is done and by which rules. Deterministic:
 * the same mesh gives the same head, triangle for triangle, so a scalp
 * mask painted on it (options.scalpMask) and styles made on it still fit
 * when it is built again. Throws a HeadFileError when the mesh cannot be
 * a head (no size, or too few triangles once cleaned) or the mask does
 * not fit.
 */
export function buildImportedHead(raw: RawMesh, options: ImportOptions): ImportedHead {
  checkRawMesh(raw);
  let diagonal2 = 0;
  for (let k = 0; k < 3; k++) {
    let min = Infinity;
    let max = -Infinity;
    for (let i = k; i < raw.positions.length; i += 3) {
      min = Math.min(min, raw.positions[i]!);
      max = Math.max(max, raw.positions[i]!);
    }
    diagonal2 += (max - min) ** 2;
  }
  if (!(diagonal2 > 0)) throw new HeadFileError('The mesh has no size: all its vertices are at one point.');
  const diagonal = Math.sqrt(diagonal2);

  const welded = weldMesh(raw.positions, raw.indices, WELD_TOLERANCE * diagonal, MIN_AREA * diagonal2);
  const triangles = welded.indices.length / 3;
  if (triangles < 4) {
    throw new HeadFileError(
      `Once coincident vertices are joined and flat triangles dropped, the mesh has ${count(triangles)} triangle${triangles === 1 ? '' : 's'} left; a head needs at least 4.`,
    );
  }
  const positions = welded.positions;
  let indices = welded.indices;
  const flippedTriangles = orientOutward(positions, indices);

  // Stand the file's axes up, then place: size from the cranium band, the mirror plane onto x = 0, and place again.
  const stood = orientationMatrix(options.orientation ?? UPRIGHT);
  transformPoints(stood, positions);
  const first = measureCranium(positions);
  const initial = craniumPlacement(first, bandMeanX(positions, indices, first.bottom));
  transformPoints(initial.matrix, positions);
  let matrix: Affine = composeAffine(initial.matrix, stood);
  let scale = initial.scale;
  const fit = fitMirrorPlane(positions, vertexNormals(positions, indices), MANNEQUIN_CRANIUM.top - FIT_DEPTH, FIT_REACH);
  if (fit !== null && fit.matrix !== null) {
    transformPoints(fit.matrix, positions);
    const again = measureCranium(positions);
    const placed = craniumPlacement(again, 0);
    transformPoints(placed.matrix, positions);
    matrix = composeAffine(placed.matrix, composeAffine(fit.matrix, matrix));
    scale *= placed.scale;
  }

  // Number triangles along a Hilbert curve (as the mannequin), vertices in order of first use.
  const order = hilbertPermutation(triangleCentroids(positions, indices));
  // A person's size and shift after the numbering, so that the triangles keep their numbers (and a painted scalp its place) whatever they ask.
  if (options.adjust && !isUnadjusted(options.adjust)) {
    const adjusted = adjustMatrix(options.adjust, CRANIUM_CENTRE);
    transformPoints(adjusted, positions);
    matrix = composeAffine(adjusted, matrix);
    scale *= options.adjust.size;
  }
  const vertexCount = positions.length / 3;
  const newVertex = new Int32Array(vertexCount).fill(-1);
  const oldVertex = new Uint32Array(vertexCount);
  let used = 0;
  const renumbered = new Uint32Array(indices.length);
  for (let t = 0; t < triangles; t++) {
    for (let k = 0; k < 3; k++) {
      const v = indices[order[t]! * 3 + k]!;
      if (newVertex[v]! < 0) {
        newVertex[v] = used;
        oldVertex[used++] = v;
      }
      renumbered[t * 3 + k] = newVertex[v]!;
    }
  }
  indices = renumbered;
  const positions32 = new Float32Array(vertexCount * 3);
  for (let v = 0; v < vertexCount; v++) {
    const old = oldVertex[v]!;
    positions32[v * 3] = positions[old * 3]!;
    positions32[v * 3 + 1] = positions[old * 3 + 1]!;
    positions32[v * 3 + 2] = positions[old * 3 + 2]!;
  }
  const normals = Float32Array.from(vertexNormals(positions32, indices));
  const topology = computeTriangleTopology(positions32, indices);
  let openEdges = 0;
  for (let i = 0; i < topology.adjacency.length; i++) if (topology.adjacency[i]! < 0) openEdges++;

  let scalpMask: Uint8Array;
  const guessed = options.scalpMask === undefined;
  if (options.scalpMask !== undefined) {
    if (options.scalpMask.length !== triangles) {
      throw new HeadFileError(`The scalp mask has ${count(options.scalpMask.length)} entries; this head has ${count(triangles)} triangles.`);
    }
    if (options.scalpMask.some((m) => m > 1)) throw new HeadFileError('The scalp mask has entries other than 0 and 1.');
    scalpMask = Uint8Array.from(options.scalpMask);
  } else {
    // Guessed where the head was fitted, so that a size or shift asked for guesses the same scalp.
    scalpMask = guessScalp(positions32, indices, options.adjust ? unadjusted(topology.centroids, options.adjust) : topology.centroids);
  }

  // Mirror map, and whether there is enough of it.
  const tolerance = Math.max(MIRROR_TOLERANCE, 0.5 * meanEdgeLength(positions32, indices));
  let mirror = mirrorTriangles(topology.centroids, tolerance);
  let considered = 0;
  let matched = 0;
  const anyScalp = scalpMask.includes(1);
  for (let t = 0; t < triangles; t++) {
    if (anyScalp && !scalpMask[t]) continue;
    considered++;
    if (mirror[t]! >= 0) matched++;
  }
  const mirroredFraction = considered > 0 ? matched / considered : 0;
  const symmetric = mirroredFraction >= SYMMETRY_THRESHOLD;
  let symmetryMessage: string | undefined;
  if (!symmetric) {
    const which = anyScalp ? 'scalp triangles' : 'triangles';
    symmetryMessage = `Only ${Math.floor(mirroredFraction * 100)} % of the ${which} have a mirror image across the head’s middle, so Mirror is turned off on this head.`;
    // A shape can be symmetric while its triangles are not laid out in mirror pairs (a scan, a remesh): say so.
    if (fit !== null && fit.deviation <= SYMMETRIC_SHAPE) {
      symmetryMessage += ` Its shape is symmetric to within ${(fit.deviation * 1000).toFixed(1)} mm, but its triangles are not laid out in mirror pairs.`;
    }
    mirror = new Int32Array(triangles).fill(-1);
  } else if (guessed) {
    // A guess should not make Mirror refuse a wisp for a triangle or two.
    for (let t = 0; t < triangles; t++) if (mirror[t]! >= 0 && scalpMask[mirror[t]!]) scalpMask[t] = 1;
  }
  const scalpTriangles: number[] = [];
  for (let t = 0; t < triangles; t++) if (scalpMask[t]) scalpTriangles.push(t);

  const head: HeadMesh = {
    id: options.id,
    version: IMPORTED_HEAD_VERSION,
    positions: positions32,
    normals,
    indices,
    topology,
    scalpMask,
    scalpTriangles: Uint32Array.from(scalpTriangles),
    mirror,
    distance: meshDistanceGrid(positions32, indices),
  };
  const report: ImportReport = {
    vertices: vertexCount,
    triangles,
    weldedVertices: welded.weldedVertices,
    droppedTriangles: welded.droppedTriangles,
    flippedTriangles,
    openEdges,
    scale,
    matrix: Array.from(matrix),
    symmetryDeviation: fit?.deviation ?? Number.NaN,
    mirroredFraction,
    symmetric,
    ...(symmetryMessage === undefined ? {} : { symmetryMessage }),
  };
  return { head, report };
}

/**
 * The first guess at the scalp: triangles above the mannequin's hairline
 * (the head is placed like the mannequin, so its hairline falls about where
 * hair starts), facing away from the middle of the cranium (so no inner
 * surface, and nothing under a ledge, counts).
 */
/** Points of a head sized and shifted by `adjust` where they were before it: the inverse, itself a size about the same centre and a shift. */
function unadjusted(points: Float64Array, adjust: HeadAdjust): Float64Array {
  const out = Float64Array.from(points);
  const k = adjust.size;
  transformPoints(adjustMatrix({ size: 1 / k, raise: -adjust.raise / k, forward: -adjust.forward / k }, CRANIUM_CENTRE), out);
  return out;
}

function guessScalp(positions: Float32Array, indices: Uint32Array, centroids: Float64Array): Uint8Array {
  const triangles = indices.length / 3;
  const mask = new Uint8Array(triangles);
  const cross = new Float64Array(3);
  for (let t = 0; t < triangles; t++) {
    const x = centroids[t * 3]!;
    const y = centroids[t * 3 + 1]!;
    const z = centroids[t * 3 + 2]!;
    if (!isScalpPoint(x, y, z)) continue;
    triangleCross(positions, indices, t, cross);
    const nx = cross[0]!;
    const ny = cross[1]!;
    const nz = cross[2]!;
    const ox = x - CRANIUM_CENTRE[0];
    const oy = y - CRANIUM_CENTRE[1];
    const oz = z - CRANIUM_CENTRE[2];
    const cosine = (nx * ox + ny * oy + nz * oz) / (Math.hypot(nx, ny, nz) * Math.hypot(ox, oy, oz) || 1);
    if (cosine >= SCALP_FACING) mask[t] = 1;
  }
  return mask;
}
