import { existsSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { BufferGeometry, Mesh, Vector3, type Object3D } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { OBJLoader } from 'three/examples/jsm/loaders/OBJLoader.js';
import { PLYLoader } from 'three/examples/jsm/loaders/PLYLoader.js';
import { describe, expect, it } from 'vitest';
import { HEAD_FILE_LIMITS, HeadFileError, headFileFormat, readHeadFile, type RawMesh } from '../../../src/io/head/readHeadFile';
import { countWorkAsync } from '../../workCount';
import {
  canonicalSoup,
  encode,
  icosphere,
  toAsciiPly,
  toBinaryPly,
  toGlb,
  toGltfJson,
  toObj,
  triangleSoup,
  type TestMesh,
} from './meshFixtures';

const sphere = icosphere(2, 1.5, [0.1, 2, -0.3]);

/** The HeadFileError a read gives (failing if it reads, or throws anything else). */
async function refusal(bytes: Uint8Array, name: string): Promise<string> {
  try {
    await readHeadFile(bytes, name);
  } catch (error) {
    expect(error).toBeInstanceOf(HeadFileError);
    return (error as HeadFileError).message;
  }
  throw new Error(`${name} was read`);
}

function expectSameMesh(raw: RawMesh, mesh: TestMesh): void {
  expect(Array.from(raw.positions)).toEqual(Array.from(mesh.positions));
  expect(Array.from(raw.indices)).toEqual(Array.from(mesh.indices));
}

/** Every triangle of the meshes under `root`, placed by their world matrices. */
function soupOf(root: Object3D): number[][] {
  root.updateMatrixWorld(true);
  const soup: number[][] = [];
  root.traverse((object) => {
    if (!(object instanceof Mesh)) return;
    const geometry = object.geometry as BufferGeometry;
    const position = geometry.getAttribute('position');
    const world = new Float32Array(position.count * 3);
    const p = new Vector3();
    for (let v = 0; v < position.count; v++) {
      p.fromBufferAttribute(position, v).applyMatrix4(object.matrixWorld);
      world.set([p.x, p.y, p.z], v * 3);
    }
    const index = geometry.getIndex();
    soup.push(...triangleSoup(world, index ? index.array : null, position.count));
  });
  return soup;
}

function parseWithGltfLoader(bytes: Uint8Array): Promise<Object3D> {
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
  return new Promise((resolve, reject) => new GLTFLoader().parse(buffer, '', (gltf) => resolve(gltf.scene), reject));
}

describe('readHeadFile: formats', () => {
  it('tells formats by their first bytes, and OBJ text by its name when it starts oddly', () => {
    expect(headFileFormat(toGlb({ meshes: [{ primitives: [{ positions: sphere.positions }] }] }), 'a.bin')).toBe('glb');
    expect(headFileFormat(encode(toAsciiPly(sphere)), 'a')).toBe('ply');
    expect(headFileFormat(toBinaryPly(sphere), 'a')).toBe('ply');
    expect(headFileFormat(encode(' \n{"asset":{}}'), 'a')).toBe('gltf');
    expect(headFileFormat(encode(toObj(sphere)), 'a.txt')).toBe('obj');
    expect(headFileFormat(encode('hello\nv 1 2 3\n'), 'a.txt')).toBe(null);
    expect(headFileFormat(encode('hello\nv 1 2 3\n'), 'HEAD.OBJ')).toBe('obj');
    expect(headFileFormat(new Uint8Array([1, 0, 2, 3]), 'a.obj')).toBe(null);
  });

  it('reads OBJ text: the same vertices and triangles', async () => {
    expectSameMesh(await readHeadFile(encode(toObj(sphere)), 'sphere.obj'), sphere);
  });

  it('reads OBJ as three’s OBJLoader does: polygons as fans, v/vt/vn corners, negative indices, CRLF, continued lines; lines and points dropped', async () => {
    const text = [
      'mtllib a.mtl',
      'v 0 0 0',
      'v 1 0 0',
      'v 1 1 0',
      'v 0 1 0',
      'v 0.5 1.5 0 1.0',
      'vt 0 0',
      'vn 0 0 1',
      'g front',
      'usemtl skin',
      's 1',
      'f 1/1/1 2/1/1 3/1/1 4/1/1',
      'f -5//1 -3//1 -2//1 -1//1 \\',
      '  -4',
      'f 2 3 \\\r\n 5',
      'l 1 2',
      'p 3',
      '',
    ].join('\r\n');
    const raw = await readHeadFile(encode(text), 'quads.obj');
    expect(raw.positions.length).toBe(15);
    expect(Array.from(raw.indices)).toEqual([0, 1, 2, 0, 2, 3, 0, 2, 3, 0, 3, 4, 0, 4, 1, 1, 2, 4]);
    // OBJLoader makes the whole object Points when a `p` line comes last, so it is given the text without them.
    const three = new OBJLoader().parse(text.replace(/\\\r\n/g, ' \\\n').replace(/\r\n[lp] [^\r]*/g, ''));
    expect(canonicalSoup(triangleSoup(raw.positions, raw.indices))).toEqual(canonicalSoup(soupOf(three)));
  });

  it('reads ASCII PLY, and binary PLY of both byte orders, skipping what it does not use', async () => {
    expectSameMesh(await readHeadFile(encode(toAsciiPly(sphere)), 'sphere.ply'), sphere);
    expectSameMesh(await readHeadFile(toBinaryPly(sphere, true), 'sphere.ply'), sphere);
    expectSameMesh(await readHeadFile(toBinaryPly(sphere, false), 'sphere.ply'), sphere);
  });

  it('reads PLY as three’s PLYLoader does, and keeps the polygons of five corners or more that PLYLoader drops', async () => {
    const text = (faces: string[]): string =>
      ['ply', 'format ascii 1.0', 'element vertex 6', 'property double x', 'property double y', 'property double z', 'property uchar red',
        `element face ${faces.length}`, 'property list uchar int vertex_index', 'end_header',
        '0 0 0 1', '1 0 0 1', '1 1 0 1', '0 1 0 1', '0.5 2 0 1', '-1 1 0 1', ...faces].join('\n');
    const small = text(['3 0 1 2', '4 0 2 3 5', '3 2 4 3']);
    const raw = await readHeadFile(encode(small), 'a.ply');
    const geometry = new PLYLoader().parse(encode(small).buffer as ArrayBuffer);
    const position = geometry.getAttribute('position');
    expect(canonicalSoup(triangleSoup(raw.positions, raw.indices))).toEqual(
      canonicalSoup(triangleSoup(position.array, geometry.getIndex()!.array)),
    );
    const pentagon = await readHeadFile(encode(text(['5 0 1 2 4 3', '3 0 3 5'])), 'b.ply');
    expect(Array.from(pentagon.indices)).toEqual([0, 1, 2, 0, 2, 4, 0, 4, 3, 0, 3, 5]);
  });

  it('reads GLB: every primitive of every mesh in the scene, placed by its node’s world transform, as three’s GLTFLoader does', async () => {
    const quad = Float32Array.of(0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0);
    const spec = {
      meshes: [
        { name: 'sphere', primitives: [{ positions: sphere.positions, indices: Uint16Array.from(sphere.indices), interleaved: true }] },
        {
          name: 'bits',
          primitives: [
            { positions: quad, indices: Uint8Array.of(0, 1, 2, 0, 2, 3) },
            { positions: quad, mode: 5 }, // strip: 0 1 2, 2 1 3
            { positions: quad, indices: Uint32Array.of(0, 1, 2, 3), mode: 6 }, // fan
            { positions: quad, mode: 0 }, // points: skipped
            { positions: quad, mode: 1 }, // lines: skipped
            { positions: Float32Array.of(0, 0, 0, 1, 0, 0, 0, 0, 1) }, // unindexed
          ],
        },
      ],
      nodes: [
        { mesh: 0, translation: [0, 1, 0], children: [1] },
        { mesh: 1, rotation: [0, Math.SQRT1_2, 0, Math.SQRT1_2], scale: [2, 2, 2] },
        { mesh: 1, matrix: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 0, 0, 1] },
        { mesh: 1, name: 'not in the scene' },
      ],
      scenes: [{ nodes: [3] }, { nodes: [0, 2] }],
      scene: 1,
    };
    const bytes = toGlb(spec);
    const raw = await readHeadFile(bytes, 'scene.glb');
    expect(raw.indices.length / 3).toBe(sphere.indices.length / 3 + 2 * (2 + 2 + 2 + 1));
    expect(canonicalSoup(triangleSoup(raw.positions, raw.indices))).toEqual(canonicalSoup(soupOf(await parseWithGltfLoader(bytes))));
    // The same from .gltf text with the buffer in a data URI.
    const fromJson = await readHeadFile(encode(toGltfJson(spec)), 'scene.gltf');
    expect(Array.from(fromJson.positions)).toEqual(Array.from(raw.positions));
    expect(Array.from(fromJson.indices)).toEqual(Array.from(raw.indices));
  });

  it('keeps triangles wound outward under a mirroring node transform', async () => {
    const bytes = toGlb({
      meshes: [{ primitives: [{ positions: sphere.positions, indices: sphere.indices }] }],
      nodes: [{ mesh: 0, scale: [-1, 1, 1] }],
    });
    const raw = await readHeadFile(bytes, 'mirrored.glb');
    // Signed volume stays positive.
    let volume = 0;
    const p = raw.positions;
    for (let t = 0; t < raw.indices.length / 3; t++) {
      const [a, b, c] = [0, 1, 2].map((k) => raw.indices[t * 3 + k]! * 3) as [number, number, number];
      volume +=
        p[a]! * (p[b + 1]! * p[c + 2]! - p[b + 2]! * p[c + 1]!) -
        p[a + 1]! * (p[b]! * p[c + 2]! - p[b + 2]! * p[c]!) +
        p[a + 2]! * (p[b]! * p[c + 1]! - p[b + 1]! * p[c]!);
    }
    expect(volume).toBeGreaterThan(0);
    expect(raw.positions[0]).toBeCloseTo(-sphere.positions[0]!, 6);
  });
});

describe('readHeadFile: refusals, with messages that say what is wrong', () => {
  it('refuses bytes that are no mesh, and an empty file', async () => {
    const garbage = new Uint8Array(5000).map((_, i) => (i * 7919 + 13) % 256);
    expect(await refusal(garbage, 'head.bin')).toBe('This file is not a GLB, glTF, OBJ or PLY mesh.');
    expect(await refusal(garbage, 'head.obj')).toBe('This file is not a GLB, glTF, OBJ or PLY mesh.');
    expect(await refusal(encode('Dear diary, today I made a head.'), 'notes.txt')).toBe('This file is not a GLB, glTF, OBJ or PLY mesh.');
    expect(await refusal(new Uint8Array(0), 'head.glb')).toBe('The file is empty.');
  });

  it('refuses a file over 64 MB before reading it', async () => {
    const big = new Uint8Array(HEAD_FILE_LIMITS.fileBytes + 1);
    expect(await refusal(big, 'big.obj')).toBe('The file is 64.1 MB; the studio takes head meshes of at most 64 MB.');
  });

  it('refuses too many triangles or vertices from the counts, before building anything', async () => {
    /** The refusal, and the buffers made on the way to it: none for the mesh it promised. */
    const refusedEarly = async (bytes: Uint8Array, name: string): Promise<string> => {
      const { work, outcome } = await countWorkAsync(() => readHeadFile(bytes, name));
      if (!outcome.threw) throw new Error(`${name} was read`);
      expect(outcome.error).toBeInstanceOf(HeadFileError);
      // Nothing for the mesh (the largest promised here is 36 MB); a node's matrix or so at most.
      expect(work.allocatedBytes).toBeLessThan(4096);
      return (outcome.error as HeadFileError).message;
    };
    // One face of 2,000,002 corners is 2,000,000 triangles; it refers to vertices that do not exist, but the count comes first.
    const corners = Array.from({ length: 2_000_002 }, (_, i) => i + 1).join(' ');
    expect(await refusedEarly(encode(`v 0 0 0\nf ${corners}\n`), 'fan.obj')).toBe(
      'The mesh has 2,000,000 triangles; the studio takes at most 1,000,000.',
    );
    const plyHeader = (vertices: number, faces: number): Uint8Array =>
      encode(['ply', 'format binary_little_endian 1.0', `element vertex ${vertices}`, 'property float x', 'property float y', 'property float z',
        `element face ${faces}`, 'property list uchar int vertex_indices', 'end_header', ''].join('\n'));
    expect(await refusedEarly(plyHeader(600_000, 10), 'a.ply')).toBe('The mesh has 600,000 vertices; the studio takes at most 500,000.');
    expect(await refusedEarly(plyHeader(100, 1_500_000), 'a.ply')).toBe(
      'The mesh has 1,500,000 faces; the studio takes at most 1,000,000 triangles.',
    );
    // A GLB whose accessors claim 3,000,000 triangles it does not hold.
    const glb = JSON.parse(toGltfJson({ meshes: [{ primitives: [{ positions: sphere.positions, indices: sphere.indices }] }] })) as {
      accessors: Array<{ count: number }>;
    };
    glb.accessors[1]!.count = 9_000_000;
    expect(await refusedEarly(encode(JSON.stringify(glb)), 'a.gltf')).toBe('The mesh has 3,000,000 triangles; the studio takes at most 1,000,000.');
  });

  it('refuses fewer than 4 triangles, and files with only points or lines', async () => {
    expect(await refusal(encode('v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 3 4\n'), 'a.obj')).toBe(
      'The mesh has only 2 triangles; a head needs at least 4.',
    );
    expect(await refusal(encode('v 0 0 0\nv 1 0 0\nl 1 2\n'), 'a.obj')).toBe(
      'The file has no triangles: a head needs a surface, not only points or lines.',
    );
  });

  it('names the vertex whose coordinate is not a number', async () => {
    const bad = icosphere(1);
    bad.positions[17 * 3 + 1] = Number.NaN;
    expect(await refusal(encode(toAsciiPly(bad)), 'a.ply')).toBe('Vertex 17 has a coordinate that is not a number.');
    expect(await refusal(toBinaryPly(bad), 'a.ply')).toBe('Vertex 17 has a coordinate that is not a number.');
    // OBJ numbers vertices from 1, and says on which line.
    expect(await refusal(encode(toObj(bad)), 'a.obj')).toBe('Vertex 18 (line 20) has a coordinate that is not a number.');
    expect(await refusal(toGlb({ meshes: [{ name: 'head', primitives: [{ positions: bad.positions, indices: bad.indices }] }] }), 'a.glb')).toBe(
      'Vertex 17 of primitive 0 of mesh “head” has a coordinate that is not a number.',
    );
    expect(await refusal(encode('v 1e39 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 3 4\nf 1 2 4\nf 2 3 4\n'), 'a.obj')).toBe(
      'Vertex 1 (line 1) has a coordinate too large to use (1e+39).',
    );
  });

  it('names a face that refers to a vertex the file does not have', async () => {
    const obj = `${toObj(icosphere(0))}f 1 2 99\n`;
    expect(await refusal(encode(obj), 'a.obj')).toBe('The face on line 35 refers to vertex 99, but the file has 12 vertices.');
    expect(await refusal(encode(toObj(icosphere(0)).replace('f 1 12 6', 'f 1 x 6')), 'a.obj')).toBe(
      'The face on line 15 has a corner (“x”) that is not a vertex number.',
    );
    const ply = toAsciiPly(icosphere(0)).replace(/\n3 0 11 5\n/, '\n3 0 11 12\n');
    expect(await refusal(encode(ply), 'a.ply')).toBe('Face 0 refers to vertex 12, but the file has 12 vertices.');
    const indices = Uint32Array.from(icosphere(0).indices);
    indices[4] = 40;
    expect(await refusal(toGlb({ meshes: [{ primitives: [{ positions: icosphere(0).positions, indices }] }] }), 'a.glb')).toBe(
      'Primitive 0 of mesh 0 refers to vertex 40, but it has 12 vertices.',
    );
  });

  it('explains glTF it cannot read: outside files, compression, damage', async () => {
    const spec = { meshes: [{ primitives: [{ positions: sphere.positions, indices: sphere.indices }] }] };
    const outside = JSON.parse(toGltfJson(spec)) as { buffers: Array<{ uri: string }> };
    outside.buffers[0]!.uri = 'head.bin';
    expect(await refusal(encode(JSON.stringify(outside)), 'head.gltf')).toBe(
      'The glTF file keeps its data in another file (“head.bin”); export the head as one .glb file instead.',
    );
    expect(await refusal(toGlb({ ...spec, extensionsRequired: ['KHR_draco_mesh_compression'] }), 'a.glb')).toBe(
      'The mesh is compressed with Draco, which the studio cannot read; export it without compression.',
    );
    expect(await refusal(encode('{"asset": {"version": "2.0"}, "meshes": [ }'), 'a.gltf')).toBe('The glTF file is damaged: its JSON does not parse.');
    const glb = toGlb(spec);
    expect(await refusal(glb.subarray(0, glb.length - 100), 'a.glb')).toMatch(/^The glTF file is damaged: /);
    expect(await refusal(encode(toAsciiPly(sphere)).subarray(0, 400), 'a.ply')).toMatch(/^The file ends early: its header promises 162 vertices and 320 faces/);
  });
});

const dataDir = path.resolve(process.cwd(), '../shared/data');
const haveData = existsSync(dataDir);
if (!haveData) console.log(`readHeadFile: the LeePerrySmith tests skip: ${dataDir} (real test material) is absent.`);

describe.skipIf(!haveData)('readHeadFile on a real scanned head (LeePerrySmith.glb)', () => {
  it('reads its 9,279 vertices and 17,684 triangles, as three’s GLTFLoader does', async () => {
    const bytes = new Uint8Array(readFileSync(path.join(dataDir, 'heads/LeePerrySmith.glb')));
    const raw = await readHeadFile(bytes, 'LeePerrySmith.glb');
    expect(raw.positions.length / 3).toBe(9279);
    expect(raw.indices.length / 3).toBe(17_684);
    expect(canonicalSoup(triangleSoup(raw.positions, raw.indices), 4)).toEqual(canonicalSoup(soupOf(await parseWithGltfLoader(bytes)), 4));
  });
});
