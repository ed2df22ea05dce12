import { hilbertPermutation } from '../mesh/hilbertOrder';
import { computeTriangleTopology, triangleCentroids } from '../mesh/triangleTopology';
import { distanceGridFromSamples } from './DistanceGrid';
import type { HeadMesh } from './HeadMesh';
import { mannequinSdf } from './mannequinSdf';
import { collapseShortEdges } from './collapseShortEdges';
import { fieldGradient, projectOntoSurface, relaxOnSurface } from './relaxOnSurface';
import { isScalpPoint } from './scalpRegion';
import { symmetricSurfaceNets } from './symmetricSurfaceNets';

export const MANNEQUIN_ID = 'mannequin';
/** Bump when anything below changes the mesh: styles index its triangles. */
export const MANNEQUIN_VERSION = 1;
/**
 * headFingerprint() of this version. A change to the sculpt, the mesher or
 * the scalp that alters it needs a new MANNEQUIN_VERSION (and a migration
 * for styles made on the old one), never just a new fingerprint.
 */
export const MANNEQUIN_FINGERPRINT = '78ccf63d';

/** Meshing resolution: 2.9 mm cells give about 50k triangles, 2–3 per cm² of scalp. */
const CELL = 0.0031;
const GRID = { halfWidthX: 0.1, minY: -0.14, maxY: 0.135, minZ: -0.125, maxZ: 0.135, cell: CELL };
const RELAX = { iterations: 4, step: 0.8 };
/** Edges shorter than this are slivers left along grid-plane crossings (see collapseShortEdges). */
const MIN_EDGE = 0.5 * CELL;

/**
 * Builds the procedural mannequin head: mesh, normals, topology, scalp and
 * mirror map. Deterministic, with no randomness at all, so the same version
 * always numbers its triangles the same way.
 */
function triangleArea(p: Float64Array, a: number, b: number, c: number): number {
  const abx = p[b * 3]! - p[a * 3]!;
  const aby = p[b * 3 + 1]! - p[a * 3 + 1]!;
  const abz = p[b * 3 + 2]! - p[a * 3 + 2]!;
  const acx = p[c * 3]! - p[a * 3]!;
  const acy = p[c * 3 + 1]! - p[a * 3 + 1]!;
  const acz = p[c * 3 + 2]! - p[a * 3 + 2]!;
  return 0.5 * Math.hypot(aby * acz - abz * acy, abz * acx - abx * acz, abx * acy - aby * acx);
}

export function buildMannequinHead(): HeadMesh {
  const net = symmetricSurfaceNets(mannequinSdf, GRID);
  relaxOnSurface(net.positions, net.quads, 4, net.vertexMirror, mannequinSdf, RELAX);
  const positions = net.positions;

  // Right-half quads are split along their shorter diagonal; their mirror
  // images are made from them, so the triangle mirror map is t ↔ t + half.
  const rightQuads = net.quadCount / 2;
  const half = rightQuads * 2;
  const split = new Uint32Array(half * 2 * 3);
  for (let q = 0; q < rightQuads; q++) {
    const a = net.quads[q * 4]!;
    const b = net.quads[q * 4 + 1]!;
    const c = net.quads[q * 4 + 2]!;
    const d = net.quads[q * 4 + 3]!;
    const o = q * 6;
    // The split whose smaller triangle is larger: hair roots are spread by
    // area, so evenly sized triangles matter more than short edges here.
    const alongAC = Math.min(triangleArea(positions, a, b, c), triangleArea(positions, a, c, d));
    const alongBD = Math.min(triangleArea(positions, a, b, d), triangleArea(positions, b, c, d));
    const acSplit = alongAC >= alongBD;
    split[o] = a;
    split[o + 1] = b;
    split[o + 2] = acSplit ? c : d;
    split[o + 3] = acSplit ? a : b;
    split[o + 4] = c;
    split[o + 5] = d;
  }
  for (let t = 0; t < half; t++) {
    const o = (half + t) * 3;
    split[o] = net.vertexMirror[split[t * 3]!]!;
    split[o + 1] = net.vertexMirror[split[t * 3 + 2]!]!;
    split[o + 2] = net.vertexMirror[split[t * 3 + 1]!]!;
  }

  const mesh = collapseShortEdges({ positions, indices: split, vertexMirror: net.vertexMirror }, MIN_EDGE, (p) =>
    projectOntoSurface(mannequinSdf, p),
  );
  const { vertexMirror } = mesh;

  // Normals from the field's gradient: smoother than face averages.
  const vertexCount = mesh.positions.length / 3;
  const normals = new Float32Array(vertexCount * 3);
  const gradient = new Float64Array(3);
  for (let v = 0; v < vertexCount; v++) {
    const mirror = vertexMirror[v]!;
    if (mirror < v) continue;
    fieldGradient(mannequinSdf, mesh.positions[v * 3]!, mesh.positions[v * 3 + 1]!, mesh.positions[v * 3 + 2]!, gradient);
    const length = Math.hypot(gradient[0]!, gradient[1]!, gradient[2]!);
    const nx = mirror === v ? 0 : gradient[0]! / length;
    const ny = gradient[1]! / length;
    const nz = gradient[2]! / length;
    const renorm = 1 / Math.hypot(nx, ny, nz);
    normals[v * 3] = nx * renorm;
    normals[v * 3 + 1] = ny * renorm;
    normals[v * 3 + 2] = nz * renorm;
    if (mirror !== v) {
      normals[mirror * 3] = -nx * renorm;
      normals[mirror * 3 + 1] = ny * renorm;
      normals[mirror * 3 + 2] = nz * renorm;
    }
  }

  const positions32 = Float32Array.from(mesh.positions);

  // Mirror pairs and scalp membership, in the mesher's numbering (t ↔ t + half).
  const meshed = mesh.indices;
  const triangles = meshed.length / 3;
  const halfTriangles = triangles / 2;
  const meshedScalp = new Uint8Array(triangles);
  const meshedCentroids = triangleCentroids(positions32, meshed);
  for (let t = 0; t < halfTriangles; t++) {
    const scalp = isScalpPoint(meshedCentroids[t * 3]!, meshedCentroids[t * 3 + 1]!, meshedCentroids[t * 3 + 2]!) ? 1 : 0;
    meshedScalp[t] = scalp;
    meshedScalp[t + halfTriangles] = scalp;
  }

  // Renumber triangles along a Hilbert curve: a compact patch of scalp is
  // then a few runs of consecutive indices (small wisp lists in styles).
  const order = hilbertPermutation(meshedCentroids);
  const newIndexOf = new Uint32Array(triangles);
  for (let t = 0; t < triangles; t++) newIndexOf[order[t]!] = t;
  const indices = new Uint32Array(triangles * 3);
  const mirror = new Int32Array(triangles);
  const scalpMask = new Uint8Array(triangles);
  for (let t = 0; t < triangles; t++) {
    const old = order[t]!;
    indices[t * 3] = meshed[old * 3]!;
    indices[t * 3 + 1] = meshed[old * 3 + 1]!;
    indices[t * 3 + 2] = meshed[old * 3 + 2]!;
    mirror[t] = newIndexOf[old < halfTriangles ? old + halfTriangles : old - halfTriangles]!;
    scalpMask[t] = meshedScalp[old]!;
  }
  const topology = computeTriangleTopology(positions32, indices);
  const scalpTriangles: number[] = [];
  for (let t = 0; t < triangles; t++) if (scalpMask[t]) scalpTriangles.push(t);

  return {
    id: MANNEQUIN_ID,
    version: MANNEQUIN_VERSION,
    positions: positions32,
    normals,
    indices,
    topology,
    scalpMask,
    scalpTriangles: Uint32Array.from(scalpTriangles),
    mirror,
    distance: distanceGridFromSamples(net.samples),
  };
}
