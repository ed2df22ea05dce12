import { composeAffine } from '../../geometry/head/importedHeadPlacement';
import { count, HeadFileError } from '../../geometry/head/HeadFileError';
import { checkCounts, coordinateProblem, tooFewTriangles, type RawMesh } from '../../geometry/mesh/rawMesh';

/**
 * glTF 2.0, binary (.glb) or JSON (.gltf with its buffers embedded as data
 * URIs): the POSITION and indices of every triangle primitive of every mesh
 * the default scene shows, each placed by its node's world transform.
 * Points and lines are skipped, strips and fans split. Materials, textures,
 * skins and morph targets are not read, so no image decoder or DOM is
 * needed and nothing outside the file is ever fetched.
 *
 * Every primitive's vertex and index counts are summed (and checked against
 * the limits) from the accessors before any data is read, and every read is
 * checked against its buffer view first.
 */
export function parseGlb(bytes: Uint8Array): RawMesh {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (bytes.length < 20) throw damaged('it is shorter than a GLB header');
  const version = view.getUint32(4, true);
  if (version !== 2) throw new HeadFileError(`The file is glTF version ${version}; the studio reads glTF 2.0.`);
  const length = Math.min(view.getUint32(8, true), bytes.length);
  let json: unknown;
  let bin: Uint8Array | undefined;
  let at = 12;
  while (at + 8 <= length) {
    const chunkLength = view.getUint32(at, true);
    const type = view.getUint32(at + 4, true);
    const start = at + 8;
    if (start + chunkLength > length) throw damaged('a chunk runs past the end of the file');
    const data = bytes.subarray(start, start + chunkLength);
    if (type === 0x4e4f534a && json === undefined) json = parseJson(new TextDecoder().decode(data));
    else if (type === 0x004e4942 && bin === undefined) bin = data;
    at = start + chunkLength + ((4 - (chunkLength % 4)) % 4);
  }
  if (json === undefined) throw damaged('it has no JSON chunk');
  return readGltf(json, bin);
}

export function parseGltfJson(text: string): RawMesh {
  return readGltf(parseJson(text), undefined);
}

function parseJson(text: string): unknown {
  try {
    return JSON.parse(text) as unknown;
  } catch {
    throw damaged('its JSON does not parse');
  }
}

function damaged(detail: string): HeadFileError {
  return new HeadFileError(`The glTF file is damaged: ${detail}.`);
}

type Json = Record<string, unknown>;

function isObject(value: unknown): value is Json {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

/** `owner[key]` as an array (absent: empty). */
function list(owner: Json, key: string, what: string): unknown[] {
  const value = owner[key];
  if (value === undefined) return [];
  if (!Array.isArray(value)) throw damaged(`${what} is not a list`);
  return value;
}

/** Item `index` of `items`, an object. */
function item(items: unknown[], index: unknown, what: string): Json {
  if (index === undefined) throw damaged(`a ${what} reference is missing`);
  if (typeof index !== 'number' || !Number.isSafeInteger(index) || index < 0) throw damaged(`a ${what} reference is not a whole number`);
  const value = items[index];
  if (!isObject(value)) throw damaged(`it refers to ${what} ${index}, which it does not have`);
  return value;
}

function whole(value: unknown, what: string, fallback?: number): number {
  if (value === undefined && fallback !== undefined) return fallback;
  if (typeof value !== 'number' || !Number.isSafeInteger(value) || value < 0) throw damaged(`${what} is not a whole number`);
  return value;
}

/** Extensions whose data this reader cannot decode. */
const COMPRESSIONS: Record<string, string> = {
  KHR_draco_mesh_compression: 'Draco',
  EXT_meshopt_compression: 'meshopt',
  KHR_meshopt_compression: 'meshopt',
};

function refuseCompression(extensions: unknown): void {
  if (!isObject(extensions)) return;
  for (const name of Object.keys(extensions)) {
    const kind = COMPRESSIONS[name];
    if (kind !== undefined) {
      throw new HeadFileError(`The mesh is compressed with ${kind}, which the studio cannot read; export it without compression.`);
    }
  }
}

/** Column-major 4×4. */
type Matrix = Float64Array;

function identity(): Matrix {
  return Float64Array.of(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
}

function numbers(value: unknown, length: number, what: string): number[] | undefined {
  if (value === undefined) return undefined;
  if (!Array.isArray(value) || value.length !== length || !value.every((v) => typeof v === 'number' && Number.isFinite(v))) {
    throw damaged(`${what} is not a list of ${length} numbers`);
  }
  return value as number[];
}

function localMatrix(node: Json, index: number): Matrix {
  const matrix = numbers(node.matrix, 16, `the matrix of node ${index}`);
  if (matrix !== undefined) return Float64Array.from(matrix);
  const [tx, ty, tz] = numbers(node.translation, 3, `the translation of node ${index}`) ?? [0, 0, 0];
  const [qx, qy, qz, qw] = numbers(node.rotation, 4, `the rotation of node ${index}`) ?? [0, 0, 0, 1];
  const [sx, sy, sz] = numbers(node.scale, 3, `the scale of node ${index}`) ?? [1, 1, 1];
  const n = Math.hypot(qx!, qy!, qz!, qw!) || 1;
  const x = qx! / n;
  const y = qy! / n;
  const z = qz! / n;
  const w = qw! / n;
  // As three's Matrix4.compose.
  return Float64Array.of(
    (1 - 2 * (y * y + z * z)) * sx!, 2 * (x * y + w * z) * sx!, 2 * (x * z - w * y) * sx!, 0,
    2 * (x * y - w * z) * sy!, (1 - 2 * (x * x + z * z)) * sy!, 2 * (y * z + w * x) * sy!, 0,
    2 * (x * z + w * y) * sz!, 2 * (y * z - w * x) * sz!, (1 - 2 * (x * x + y * y)) * sz!, 0,
    tx!, ty!, tz!, 1,
  );
}

function determinant3(m: Matrix): number {
  return (
    m[0]! * (m[5]! * m[10]! - m[9]! * m[6]!) - m[4]! * (m[1]! * m[10]! - m[9]! * m[2]!) + m[8]! * (m[1]! * m[6]! - m[5]! * m[2]!)
  );
}

/** Nodes visited in all (a mesh may be placed many times); deeper trees are refused. */
const MAX_NODE_VISITS = 100_000;
const MAX_DEPTH = 64;

interface Instance {
  readonly mesh: number;
  readonly matrix: Matrix;
}

function instances(gltf: Json): Instance[] {
  const nodes = list(gltf, 'nodes', 'its node list');
  const meshes = list(gltf, 'meshes', 'its mesh list');
  const scenes = list(gltf, 'scenes', 'its scene list');
  let roots: unknown[];
  if (scenes.length > 0) {
    roots = list(item(scenes, gltf.scene ?? 0, 'scene'), 'nodes', 'the scene’s node list');
  } else if (nodes.length > 0) {
    const children = new Set<unknown>();
    nodes.forEach((node, i) => {
      if (isObject(node)) for (const child of list(node, 'children', `the child list of node ${i}`)) children.add(child);
    });
    roots = nodes.map((_, i) => i).filter((i) => !children.has(i));
  } else {
    // No nodes at all: the meshes as they are.
    return meshes.map((_, mesh) => ({ mesh, matrix: identity() }));
  }
  const out: Instance[] = [];
  let visits = 0;
  const visit = (index: unknown, parent: Matrix, depth: number): void => {
    if (++visits > MAX_NODE_VISITS) throw damaged(`it places more than ${count(MAX_NODE_VISITS)} nodes`);
    if (depth > MAX_DEPTH) throw damaged(`its nodes nest more than ${MAX_DEPTH} deep (or loop)`);
    const node = item(nodes, index, 'node');
    const matrix = composeAffine(parent, localMatrix(node, index as number));
    if (node.mesh !== undefined) {
      item(meshes, node.mesh, 'mesh');
      out.push({ mesh: node.mesh as number, matrix });
    }
    for (const child of list(node, 'children', `the child list of node ${String(index)}`)) visit(child, matrix, depth + 1);
  };
  for (const root of roots) visit(root, identity(), 0);
  return out;
}

/** Component type → bytes, reader, and the divisor of a normalized integer. */
const COMPONENTS: Record<number, { size: number; get: (v: DataView, o: number) => number; max: number }> = {
  5120: { size: 1, get: (v, o) => v.getInt8(o), max: 127 },
  5121: { size: 1, get: (v, o) => v.getUint8(o), max: 255 },
  5122: { size: 2, get: (v, o) => v.getInt16(o, true), max: 32767 },
  5123: { size: 2, get: (v, o) => v.getUint16(o, true), max: 65535 },
  5125: { size: 4, get: (v, o) => v.getUint32(o, true), max: 4294967295 },
  5126: { size: 4, get: (v, o) => v.getFloat32(o, true), max: 1 },
};

interface Accessor {
  readonly count: number;
  /** Component `c` of element `k`. */
  read(k: number, c: number): number;
}

interface Primitive {
  readonly name: string;
  readonly mode: number;
  readonly position: Json;
  readonly indices: Json | undefined;
}

function readGltf(gltf: unknown, bin: Uint8Array | undefined): RawMesh {
  if (!isObject(gltf)) throw damaged('its JSON is not an object');
  const asset = gltf.asset;
  if (isObject(asset) && typeof asset.version === 'string' && !asset.version.startsWith('2.')) {
    throw new HeadFileError(`The file is glTF version ${asset.version.slice(0, 10)}; the studio reads glTF 2.0.`);
  }
  for (const name of list(gltf, 'extensionsRequired', 'its required extensions')) {
    if (typeof name === 'string' && COMPRESSIONS[name] !== undefined) refuseCompression({ [name]: true });
  }
  const meshes = list(gltf, 'meshes', 'its mesh list');
  const accessors = list(gltf, 'accessors', 'its accessor list');

  // Count first: every placed triangle primitive's vertices and triangles.
  const placed: Array<{ primitive: Primitive; matrix: Matrix }> = [];
  let vertices = 0;
  let triangles = 0;
  for (const { mesh, matrix } of instances(gltf)) {
    const meshJson = item(meshes, mesh, 'mesh');
    const name = typeof meshJson.name === 'string' && meshJson.name !== '' ? `mesh “${meshJson.name.slice(0, 40)}”` : `mesh ${mesh}`;
    list(meshJson, 'primitives', `the primitive list of ${name}`).forEach((p, i) => {
      if (!isObject(p)) throw damaged(`primitive ${i} of ${name} is not an object`);
      refuseCompression(p.extensions);
      const mode = whole(p.mode, `the mode of primitive ${i} of ${name}`, 4);
      if (mode > 6) throw damaged(`primitive ${i} of ${name} has mode ${mode}`);
      if (mode < 4) return; // points and lines
      const attributes = p.attributes;
      if (!isObject(attributes) || attributes.POSITION === undefined) throw damaged(`primitive ${i} of ${name} has no POSITION`);
      const position = item(accessors, attributes.POSITION, 'accessor');
      const indices = p.indices === undefined ? undefined : item(accessors, p.indices, 'accessor');
      const corners = whole((indices ?? position).count, 'an accessor’s count');
      const n = mode === 4 ? Math.floor(corners / 3) : Math.max(0, corners - 2);
      vertices += whole(position.count, 'an accessor’s count');
      triangles += n;
      placed.push({ primitive: { name: `primitive ${i} of ${name}`, mode, position, indices }, matrix });
    });
  }
  checkCounts(vertices, triangles);
  if (triangles < 4) throw tooFewTriangles(triangles);

  const buffers = list(gltf, 'buffers', 'its buffer list');
  const bufferViews = list(gltf, 'bufferViews', 'its buffer view list');
  const bufferData = new Map<number, Uint8Array>();
  const bufferBytes = (index: unknown): Uint8Array => {
    const buffer = item(buffers, index, 'buffer');
    const known = bufferData.get(index as number);
    if (known !== undefined) return known;
    const byteLength = whole(buffer.byteLength, 'a buffer’s byteLength');
    let data: Uint8Array;
    if (buffer.uri === undefined) {
      if (index !== 0 || bin === undefined) throw damaged(`buffer ${String(index)} has no data`);
      data = bin;
    } else if (typeof buffer.uri === 'string' && buffer.uri.startsWith('data:')) {
      data = decodeDataUri(buffer.uri);
    } else {
      const uri = typeof buffer.uri === 'string' ? buffer.uri.slice(0, 60) : '?';
      throw new HeadFileError(`The glTF file keeps its data in another file (“${uri}”); export the head as one .glb file instead.`);
    }
    if (data.length < byteLength) throw damaged(`buffer ${String(index)} is shorter than it says`);
    const sliced = data.subarray(0, byteLength);
    bufferData.set(index as number, sliced);
    return sliced;
  };

  const accessor = (json: Json, type: 'VEC3' | 'SCALAR', what: string): Accessor => {
    if (json.type !== type) throw damaged(`the ${what} accessor is not ${type}`);
    if (json.sparse !== undefined) throw new HeadFileError('The mesh uses sparse accessors, which the studio does not read.');
    const n = whole(json.count, 'an accessor’s count');
    const componentType = whole(json.componentType, 'an accessor’s componentType');
    const component = COMPONENTS[componentType];
    if (component === undefined || (type === 'SCALAR' && componentType !== 5121 && componentType !== 5123 && componentType !== 5125)) {
      throw damaged(`the ${what} accessor has component type ${componentType}`);
    }
    const width = type === 'VEC3' ? 3 : 1;
    const divisor = json.normalized === true && componentType !== 5126 ? component.max : 1;
    // No buffer view: all zeros (sparse accessors, refused above, would fill it in).
    if (json.bufferView === undefined) return { count: n, read: () => 0 };
    const bufferView = item(bufferViews, json.bufferView, 'buffer view');
    refuseCompression(bufferView.extensions);
    const data = bufferBytes(bufferView.buffer);
    const viewOffset = whole(bufferView.byteOffset, 'a buffer view’s byteOffset', 0);
    const viewLength = whole(bufferView.byteLength, 'a buffer view’s byteLength');
    if (viewOffset + viewLength > data.length) throw damaged('a buffer view runs past its buffer');
    const element = component.size * width;
    const stride = whole(bufferView.byteStride, 'a buffer view’s byteStride', element) || element;
    if (stride < element) throw damaged('a buffer view’s stride is shorter than its elements');
    const offset = whole(json.byteOffset, 'an accessor’s byteOffset', 0);
    if (offset > viewLength) throw damaged(`the ${what} accessor starts past its buffer view`);
    if (n > 0 && offset + stride * (n - 1) + element > viewLength) throw damaged(`the ${what} accessor runs past its buffer view`);
    const view = new DataView(data.buffer, data.byteOffset + viewOffset + offset, Math.max(0, viewLength - offset));
    return { count: n, read: (k, c) => component.get(view, k * stride + c * component.size) / divisor };
  };

  const positions = new Float32Array(vertices * 3);
  const indices = new Uint32Array(triangles * 3);
  let v0 = 0;
  let t = 0;
  for (const { primitive, matrix: m } of placed) {
    const position = accessor(primitive.position, 'VEC3', 'POSITION');
    for (let k = 0; k < position.count; k++) {
      const x = position.read(k, 0);
      const y = position.read(k, 1);
      const z = position.read(k, 2);
      const out = [m[0]! * x + m[4]! * y + m[8]! * z + m[12]!, m[1]! * x + m[5]! * y + m[9]! * z + m[13]!, m[2]! * x + m[6]! * y + m[10]! * z + m[14]!];
      for (let c = 0; c < 3; c++) {
        const problem = coordinateProblem(out[c]!);
        if (problem !== null) throw new HeadFileError(`Vertex ${count(k)} of ${primitive.name} has ${problem}.`);
        positions[(v0 + k) * 3 + c] = out[c]!;
      }
    }
    const corners = primitive.indices === undefined ? undefined : accessor(primitive.indices, 'SCALAR', 'indices');
    const n = corners?.count ?? position.count;
    const corner = (k: number): number => {
      const index = corners === undefined ? k : corners.read(k, 0);
      if (index >= position.count) {
        throw new HeadFileError(`${capital(primitive.name)} refers to vertex ${count(index)}, but it has ${count(position.count)} vertices.`);
      }
      return v0 + index;
    };
    // A mirroring transform turns the winding inside out: undo that.
    const flip = determinant3(m) < 0;
    const emit = (a: number, b: number, c: number): void => {
      indices[t * 3] = corner(a);
      indices[t * 3 + 1] = corner(flip ? c : b);
      indices[t * 3 + 2] = corner(flip ? b : c);
      t++;
    };
    if (primitive.mode === 4) for (let k = 0; k + 2 < n; k += 3) emit(k, k + 1, k + 2);
    else if (primitive.mode === 5) {
      // Strips alternate their winding; every other triangle is turned back.
      for (let k = 0; k + 2 < n; k++) {
        if (k % 2 === 0) emit(k, k + 1, k + 2);
        else emit(k + 1, k, k + 2);
      }
    }
    else for (let k = 1; k + 1 < n; k++) emit(0, k, k + 1);
    v0 += position.count;
  }
  return { positions, indices };
}

function capital(text: string): string {
  return text.charAt(0).toUpperCase() + text.slice(1);
}

/** The bytes of a base64 data URI (the only kind of URI a head file may use). */
function decodeDataUri(uri: string): Uint8Array {
  const comma = uri.indexOf(',');
  if (comma < 0 || !uri.slice(0, comma).endsWith(';base64')) throw damaged('a buffer’s data URI is not base64');
  let text: string;
  try {
    text = atob(uri.slice(comma + 1));
  } catch {
    throw damaged('a buffer’s data URI is not valid base64');
  }
  const out = new Uint8Array(text.length);
  for (let i = 0; i < text.length; i++) out[i] = text.charCodeAt(i);
  return out;
}
