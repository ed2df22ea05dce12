/**
 * Small meshes made in the tests, and writers for them in every format the
 * head importer reads: OBJ text, PLY (ASCII and binary), GLB and glTF.
 */

export interface TestMesh {
  positions: Float32Array;
  indices: Uint32Array;
}

/**
 * A unit icosphere (radius `radius`, centre `centre`), wound outward. The
 * icosahedron's vertices (0, ±1, ±φ), (±1, ±φ, 0), (±φ, 0, ±1) are
 * symmetric about x = 0 and midpoints keep that exactly, so its mirror
 * image is itself, triangle for triangle.
 */
export function icosphere(subdivisions: number, radius = 1, centre: readonly [number, number, number] = [0, 0, 0]): TestMesh {
  const phi = (1 + Math.sqrt(5)) / 2;
  const points: number[][] = [
    [-1, phi, 0], [1, phi, 0], [-1, -phi, 0], [1, -phi, 0],
    [0, -1, phi], [0, 1, phi], [0, -1, -phi], [0, 1, -phi],
    [phi, 0, -1], [phi, 0, 1], [-phi, 0, -1], [-phi, 0, 1],
  ].map(normalise);
  let faces: number[][] = [
    [0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11],
    [1, 5, 9], [5, 11, 4], [11, 10, 2], [10, 7, 6], [7, 1, 8],
    [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9],
    [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1],
  ];
  for (let s = 0; s < subdivisions; s++) {
    const midpoints = new Map<string, number>();
    const mid = (a: number, b: number): number => {
      const key = a < b ? `${a},${b}` : `${b},${a}`;
      const known = midpoints.get(key);
      if (known !== undefined) return known;
      const p = points[a]!;
      const q = points[b]!;
      points.push(normalise([(p[0]! + q[0]!) / 2, (p[1]! + q[1]!) / 2, (p[2]! + q[2]!) / 2]));
      midpoints.set(key, points.length - 1);
      return points.length - 1;
    };
    faces = faces.flatMap(([a, b, c]) => {
      const ab = mid(a!, b!);
      const bc = mid(b!, c!);
      const ca = mid(c!, a!);
      return [[a!, ab, ca], [b!, bc, ab], [c!, ca, bc], [ab, bc, ca]];
    });
  }
  const positions = new Float32Array(points.length * 3);
  points.forEach((p, i) => {
    for (let k = 0; k < 3; k++) positions[i * 3 + k] = p[k]! * radius + centre[k]!;
  });
  return { positions, indices: Uint32Array.from(faces.flat()) };
}

function normalise(p: number[]): number[] {
  const length = Math.hypot(p[0]!, p[1]!, p[2]!);
  return p.map((x) => x / length);
}

/**
 * The same surface with the vertices of every triangle whose centroid has
 * x > 0 and z > 0 duplicated for those triangles: split along a seam, as a
 * file split at its UV seams is. Returns the mesh and how many duplicates.
 */
export function splitAtSeam(mesh: TestMesh): { mesh: TestMesh; duplicates: number } {
  const positions = Array.from(mesh.positions);
  const indices = Uint32Array.from(mesh.indices);
  const copy = new Map<number, number>();
  for (let t = 0; t < indices.length / 3; t++) {
    let cx = 0;
    let cz = 0;
    for (let k = 0; k < 3; k++) {
      cx += mesh.positions[indices[t * 3 + k]! * 3]!;
      cz += mesh.positions[indices[t * 3 + k]! * 3 + 2]!;
    }
    if (!(cx > 0 && cz > 0)) continue;
    for (let k = 0; k < 3; k++) {
      const v = indices[t * 3 + k]!;
      let w = copy.get(v);
      if (w === undefined) {
        w = positions.length / 3;
        positions.push(mesh.positions[v * 3]!, mesh.positions[v * 3 + 1]!, mesh.positions[v * 3 + 2]!);
        copy.set(v, w);
      }
      indices[t * 3 + k] = w;
    }
  }
  return { mesh: { positions: Float32Array.from(positions), indices }, duplicates: copy.size };
}

/** Every triangle wound the other way. */
export function turnedInsideOut(mesh: TestMesh): TestMesh {
  const indices = Uint32Array.from(mesh.indices);
  for (let t = 0; t < indices.length / 3; t++) {
    const b = indices[t * 3 + 1]!;
    indices[t * 3 + 1] = indices[t * 3 + 2]!;
    indices[t * 3 + 2] = b;
  }
  return { positions: mesh.positions, indices };
}

/** Moves each vertex by `move(x, y, z)` (a new mesh). */
export function displaced(mesh: TestMesh, move: (x: number, y: number, z: number) => [number, number, number]): TestMesh {
  const positions = new Float32Array(mesh.positions.length);
  for (let v = 0; v < positions.length / 3; v++) {
    const p = move(mesh.positions[v * 3]!, mesh.positions[v * 3 + 1]!, mesh.positions[v * 3 + 2]!);
    positions.set(p, v * 3);
  }
  return { positions, indices: mesh.indices };
}

export const encode = (text: string): Uint8Array => new TextEncoder().encode(text);

export function toObj(mesh: TestMesh): string {
  const lines = ['# a test mesh', 'o sphere'];
  for (let v = 0; v < mesh.positions.length / 3; v++) {
    lines.push(`v ${mesh.positions[v * 3]} ${mesh.positions[v * 3 + 1]} ${mesh.positions[v * 3 + 2]}`);
  }
  for (let t = 0; t < mesh.indices.length / 3; t++) {
    lines.push(`f ${mesh.indices[t * 3]! + 1} ${mesh.indices[t * 3 + 1]! + 1} ${mesh.indices[t * 3 + 2]! + 1}`);
  }
  return `${lines.join('\n')}\n`;
}

export function toAsciiPly(mesh: TestMesh): string {
  const vertices = mesh.positions.length / 3;
  const faces = mesh.indices.length / 3;
  const lines = ['ply', 'format ascii 1.0', 'comment a test mesh', `element vertex ${vertices}`, 'property float x', 'property float y', 'property float z', `element face ${faces}`, 'property list uchar int vertex_indices', 'end_header'];
  for (let v = 0; v < vertices; v++) lines.push(`${mesh.positions[v * 3]} ${mesh.positions[v * 3 + 1]} ${mesh.positions[v * 3 + 2]}`);
  for (let t = 0; t < faces; t++) lines.push(`3 ${mesh.indices[t * 3]} ${mesh.indices[t * 3 + 1]} ${mesh.indices[t * 3 + 2]}`);
  return `${lines.join('\n')}\n`;
}

/**
 * Binary PLY with a normal and a colour per vertex and an extra element
 * with a list, so a reader must skip what it does not use.
 */
export function toBinaryPly(mesh: TestMesh, littleEndian = true): Uint8Array {
  const vertices = mesh.positions.length / 3;
  const faces = mesh.indices.length / 3;
  const header =
    ['ply', `format ${littleEndian ? 'binary_little_endian' : 'binary_big_endian'} 1.0`, `element vertex ${vertices}`, 'property float x', 'property float y', 'property float z', 'property float nx', 'property float ny', 'property float nz', 'property uchar red', 'property uchar green', 'property uchar blue', `element face ${faces}`, 'property list uchar uint vertex_indices', 'property uchar flags', 'element note 2', 'property list ushort uchar text', 'end_header'].join('\n') + '\n';
  const head = encode(header);
  const size = head.length + vertices * (24 + 3) + faces * (1 + 12 + 1) + 2 * (2 + 3);
  const bytes = new Uint8Array(size);
  bytes.set(head);
  const view = new DataView(bytes.buffer);
  let at = head.length;
  for (let v = 0; v < vertices; v++) {
    for (let k = 0; k < 3; k++, at += 4) view.setFloat32(at, mesh.positions[v * 3 + k]!, littleEndian);
    for (let k = 0; k < 3; k++, at += 4) view.setFloat32(at, 0.5, littleEndian);
    for (let k = 0; k < 3; k++) bytes[at++] = 200;
  }
  for (let t = 0; t < faces; t++) {
    bytes[at++] = 3;
    for (let k = 0; k < 3; k++, at += 4) view.setUint32(at, mesh.indices[t * 3 + k]!, littleEndian);
    bytes[at++] = 7;
  }
  for (let n = 0; n < 2; n++) {
    view.setUint16(at, 3, littleEndian);
    at += 2;
    bytes.set(encode('abc'), at);
    at += 3;
  }
  return bytes;
}

type Json = Record<string, unknown>;

export interface GltfPrimitiveSpec {
  positions: Float32Array;
  indices?: Uint8Array | Uint16Array | Uint32Array;
  /** glTF mode; default 4 (triangles). */
  mode?: number;
  /** Interleave a dummy normal after each position (byteStride 24). */
  interleaved?: boolean;
}

export interface GltfSpec {
  meshes: Array<{ name?: string; primitives: GltfPrimitiveSpec[] }>;
  nodes?: Json[];
  scenes?: Json[];
  scene?: number;
  extensionsRequired?: string[];
}

/** The glTF JSON and binary buffer for `spec` (buffer views 4-byte aligned). */
function assemble(spec: GltfSpec): { json: Json; bin: Uint8Array } {
  const chunks: Uint8Array[] = [];
  let length = 0;
  const bufferViews: Json[] = [];
  const accessors: Json[] = [];
  const add = (data: Uint8Array, stride?: number): number => {
    const pad = (4 - (length % 4)) % 4;
    if (pad > 0) {
      chunks.push(new Uint8Array(pad));
      length += pad;
    }
    bufferViews.push({ buffer: 0, byteOffset: length, byteLength: data.length, ...(stride ? { byteStride: stride } : {}) });
    chunks.push(data);
    length += data.length;
    return bufferViews.length - 1;
  };
  const meshes = spec.meshes.map((mesh) => ({
    ...(mesh.name ? { name: mesh.name } : {}),
    primitives: mesh.primitives.map((p) => {
      const count = p.positions.length / 3;
      let view: number;
      if (p.interleaved) {
        const data = new Float32Array(count * 6);
        for (let v = 0; v < count; v++) {
          data.set(p.positions.subarray(v * 3, v * 3 + 3), v * 6);
          data.set([0, 0, 1], v * 6 + 3);
        }
        view = add(new Uint8Array(data.buffer), 24);
      } else {
        view = add(new Uint8Array(p.positions.buffer.slice(p.positions.byteOffset, p.positions.byteOffset + p.positions.byteLength)));
      }
      const min = [0, 1, 2].map((k) => Math.min(...Array.from({ length: count }, (_, v) => p.positions[v * 3 + k]!)));
      const max = [0, 1, 2].map((k) => Math.max(...Array.from({ length: count }, (_, v) => p.positions[v * 3 + k]!)));
      accessors.push({ bufferView: view, componentType: 5126, count, type: 'VEC3', min, max });
      const position = accessors.length - 1;
      const primitive: Json = { attributes: { POSITION: position } };
      if (p.mode !== undefined) primitive.mode = p.mode;
      if (p.indices) {
        const componentType = p.indices instanceof Uint8Array ? 5121 : p.indices instanceof Uint16Array ? 5123 : 5125;
        const indexView = add(new Uint8Array(p.indices.buffer.slice(p.indices.byteOffset, p.indices.byteOffset + p.indices.byteLength)));
        accessors.push({ bufferView: indexView, componentType, count: p.indices.length, type: 'SCALAR' });
        primitive.indices = accessors.length - 1;
      }
      return primitive;
    }),
  }));
  const bin = new Uint8Array(length + ((4 - (length % 4)) % 4));
  let at = 0;
  for (const chunk of chunks) {
    bin.set(chunk, at);
    at += chunk.length;
  }
  const nodes = spec.nodes ?? spec.meshes.map((_, mesh) => ({ mesh }));
  const json: Json = {
    asset: { version: '2.0', generator: 'hair-studio tests' },
    scene: spec.scene ?? 0,
    scenes: spec.scenes ?? [{ nodes: nodes.map((_, i) => i) }],
    nodes,
    meshes,
    accessors,
    bufferViews,
    buffers: [{ byteLength: bin.length }],
    ...(spec.extensionsRequired ? { extensionsRequired: spec.extensionsRequired, extensionsUsed: spec.extensionsRequired } : {}),
  };
  return { json, bin };
}

export function toGlb(spec: GltfSpec): Uint8Array {
  const { json, bin } = assemble(spec);
  let text = JSON.stringify(json);
  while (encode(text).length % 4 !== 0) text += ' ';
  const jsonBytes = encode(text);
  const total = 12 + 8 + jsonBytes.length + 8 + bin.length;
  const out = new Uint8Array(total);
  const view = new DataView(out.buffer);
  view.setUint32(0, 0x46546c67, true);
  view.setUint32(4, 2, true);
  view.setUint32(8, total, true);
  view.setUint32(12, jsonBytes.length, true);
  view.setUint32(16, 0x4e4f534a, true);
  out.set(jsonBytes, 20);
  const binAt = 20 + jsonBytes.length;
  view.setUint32(binAt, bin.length, true);
  view.setUint32(binAt + 4, 0x004e4942, true);
  out.set(bin, binAt + 8);
  return out;
}

/** .gltf text with its buffer as a base64 data URI. */
export function toGltfJson(spec: GltfSpec): string {
  const { json, bin } = assemble(spec);
  let binary = '';
  for (const byte of bin) binary += String.fromCharCode(byte);
  (json.buffers as Json[])[0]!.uri = `data:application/octet-stream;base64,${btoa(binary)}`;
  return JSON.stringify(json);
}

/** Positions of every triangle's corners in order (a triangle soup), for comparing readers. */
export function triangleSoup(positions: ArrayLike<number>, indices: ArrayLike<number> | null, count?: number): number[][] {
  const triangles = indices ? indices.length / 3 : (count ?? positions.length / 3) / 3;
  const out: number[][] = [];
  for (let t = 0; t < triangles; t++) {
    const corners: number[] = [];
    for (let k = 0; k < 3; k++) {
      const v = indices ? indices[t * 3 + k]! : t * 3 + k;
      corners.push(positions[v * 3]!, positions[v * 3 + 1]!, positions[v * 3 + 2]!);
    }
    out.push(corners);
  }
  return out;
}

/**
 * A triangle soup with each triangle's corners rotated to start at the
 * smallest (or sorted, ignoring the winding), then sorted: equal for the
 * same triangles in any order.
 */
export function canonicalSoup(soup: number[][], digits = 5, ignoreWinding = false): string[] {
  return soup
    .map((corners) => {
      const c = [0, 1, 2].map((k) => corners.slice(k * 3, k * 3 + 3).map((x) => x.toFixed(digits).replace(/^-(0\.?0*)$/, '$1')).join(','));
      if (ignoreWinding) return c.sort().join(' | ');
      const first = c.indexOf([...c].sort()[0]!);
      return [c[first], c[(first + 1) % 3], c[(first + 2) % 3]].join(' | ');
    })
    .sort();
}
