import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { HEAD_FILE_LIMITS, HeadFileError, readHeadFile, type RawMesh } from '../../../src/io/head/readHeadFile';
import { runs } from '../../fuzzSettings';
import { countWorkAsync } from '../../workCount';
import { encode, icosphere, toAsciiPly, toBinaryPly, toGlb, toGltfJson, toObj } from './meshFixtures';

/** Small valid files of every format: the fuzz mutates these. */
const mesh = icosphere(0, 0.1);
const gltfSpec = {
  meshes: [
    { name: 'head', primitives: [{ positions: mesh.positions, indices: Uint16Array.from(mesh.indices), interleaved: true }] },
    { primitives: [{ positions: mesh.positions.subarray(0, 12), mode: 5 }] },
  ],
  nodes: [{ mesh: 0, translation: [0, 1, 0], children: [1] }, { mesh: 1, scale: [1, 2, 1] }],
  scenes: [{ nodes: [0] }],
};
const SEEDS: ReadonlyArray<{ name: string; bytes: Uint8Array }> = [
  { name: 'head.obj', bytes: encode(toObj(mesh)) },
  { name: 'head.ply', bytes: encode(toAsciiPly(mesh)) },
  { name: 'head.ply', bytes: toBinaryPly(mesh, true) },
  { name: 'head.ply', bytes: toBinaryPly(mesh, false) },
  { name: 'head.glb', bytes: toGlb(gltfSpec) },
  { name: 'head.gltf', bytes: encode(toGltfJson(gltfSpec)) },
];
const NAMES = ['head.obj', 'head.ply', 'head.glb', 'head.gltf', 'head.bin'];

/** Number-like text a mutation may put in place of a number in a text file or the JSON. */
const TOKENS = ['0', '-1', '1', '3', '4', '255', '65535', '4294967295', '999999', '2000000', '1e40', 'nan', 'NaN', '-0', '0.5', '', 'x', '{', '"', '[]'];

type Mutation =
  | { kind: 'flip'; at: number; bit: number }
  | { kind: 'set'; at: number; value: number }
  | { kind: 'truncate'; at: number }
  | { kind: 'insert'; at: number; bytes: Uint8Array }
  | { kind: 'delete'; at: number; length: number }
  | { kind: 'token'; at: number; token: string }
  | { kind: 'copy'; from: number; length: number; to: number };

const mutation: fc.Arbitrary<Mutation> = fc.oneof(
  fc.record({ kind: fc.constant('flip' as const), at: fc.nat(), bit: fc.nat(7) }),
  fc.record({ kind: fc.constant('set' as const), at: fc.nat(), value: fc.nat(255) }),
  fc.record({ kind: fc.constant('truncate' as const), at: fc.nat() }),
  fc.record({ kind: fc.constant('insert' as const), at: fc.nat(), bytes: fc.uint8Array({ minLength: 1, maxLength: 8 }) }),
  fc.record({ kind: fc.constant('delete' as const), at: fc.nat(), length: fc.integer({ min: 1, max: 32 }) }),
  fc.record({ kind: fc.constant('token' as const), at: fc.nat(), token: fc.constantFrom(...TOKENS) }),
  fc.record({ kind: fc.constant('copy' as const), from: fc.nat(), length: fc.integer({ min: 1, max: 64 }), to: fc.nat() }),
);

const isDigit = (b: number): boolean => (b >= 0x30 && b <= 0x39) || b === 0x2d || b === 0x2e || b === 0x65;

function mutate(bytes: Uint8Array, m: Mutation): Uint8Array {
  const n = bytes.length;
  if (n === 0) return bytes;
  switch (m.kind) {
    case 'flip': {
      const out = Uint8Array.from(bytes);
      out[m.at % n] = out[m.at % n]! ^ (1 << m.bit);
      return out;
    }
    case 'set': {
      const out = Uint8Array.from(bytes);
      out[m.at % n] = m.value;
      return out;
    }
    case 'truncate':
      return bytes.subarray(0, m.at % n);
    case 'insert': {
      const at = m.at % (n + 1);
      return Uint8Array.from([...bytes.subarray(0, at), ...m.bytes, ...bytes.subarray(at)]);
    }
    case 'delete': {
      const at = m.at % n;
      return Uint8Array.from([...bytes.subarray(0, at), ...bytes.subarray(at + m.length)]);
    }
    case 'token': {
      // Replace the run of number characters around `at` (or insert at it) with the token.
      let start = m.at % n;
      let end = start;
      while (start > 0 && isDigit(bytes[start - 1]!)) start--;
      while (end < n && isDigit(bytes[end]!)) end++;
      return Uint8Array.from([...bytes.subarray(0, start), ...encode(m.token), ...bytes.subarray(end)]);
    }
    case 'copy': {
      const from = m.from % n;
      const piece = bytes.subarray(from, from + m.length);
      const to = m.to % (n + 1);
      return Uint8Array.from([...bytes.subarray(0, to), ...piece, ...bytes.subarray(to)]);
    }
  }
}

/** What every mesh readHeadFile returns must be. */
function expectValidRawMesh(raw: RawMesh): void {
  expect(raw.positions).toBeInstanceOf(Float32Array);
  expect(raw.indices).toBeInstanceOf(Uint32Array);
  expect(raw.positions.length % 3).toBe(0);
  expect(raw.indices.length % 3).toBe(0);
  const vertices = raw.positions.length / 3;
  const triangles = raw.indices.length / 3;
  expect(vertices).toBeLessThanOrEqual(HEAD_FILE_LIMITS.vertices);
  expect(triangles).toBeGreaterThanOrEqual(HEAD_FILE_LIMITS.minTriangles);
  expect(triangles).toBeLessThanOrEqual(HEAD_FILE_LIMITS.triangles);
  expect(raw.positions.every(Number.isFinite)).toBe(true);
  expect(raw.indices.every((i) => i < vertices)).toBe(true);
}

/**
 * The most a read may allocate, whatever the file claims: the positions and
 * indices of the largest mesh the limits allow, twice over (a PLY's indices
 * grow by doubling), and a few bytes per byte of the file (embedded buffers,
 * node matrices). A reader that trusted a count it had not checked would
 * ask for far more (a lying header claims billions).
 */
const LIMIT_MESH_BYTES = 12 * HEAD_FILE_LIMITS.vertices + 12 * HEAD_FILE_LIMITS.triangles;
const allocationBound = (fileBytes: number): number => 2 * LIMIT_MESH_BYTES + 16 * fileBytes + 64 * 1024;

/** Reads `bytes`: a valid mesh or a HeadFileError with a message, allocating within the bound either way. */
async function readsOrRefuses(bytes: Uint8Array, name: string): Promise<'read' | 'refused'> {
  const { work, outcome } = await countWorkAsync(() => readHeadFile(bytes, name));
  expect(work.allocatedBytes).toBeLessThanOrEqual(allocationBound(bytes.length));
  if (!outcome.threw) {
    expectValidRawMesh(outcome.value);
    return 'read';
  }
  const error = outcome.error;
  if (!(error instanceof HeadFileError)) throw error;
  expect(error.message.length).toBeGreaterThan(10);
  expect(error.message.endsWith('.')).toBe(true);
  return 'refused';
}

describe('readHeadFile fuzz', () => {
  it('reads every seed file', async () => {
    for (const seed of SEEDS) expect(await readsOrRefuses(seed.bytes, seed.name)).toBe('read');
  });

  it('gives a valid mesh or a HeadFileError, allocating within the limits, for 10,000 mutated OBJ, PLY, GLB and glTF files', async () => {
    const outcomes = { read: 0, refused: 0 };
    await fc.assert(
      fc.asyncProperty(
        fc.nat(SEEDS.length - 1),
        fc.array(mutation, { minLength: 1, maxLength: 4 }),
        fc.option(fc.constantFrom(...NAMES), { nil: undefined }),
        async (which, mutations, rename) => {
          const seed = SEEDS[which]!;
          const bytes = mutations.reduce(mutate, seed.bytes);
          outcomes[await readsOrRefuses(bytes, rename ?? seed.name)]++;
        },
      ),
      { numRuns: runs(10_000) },
    );
    // Both happen: the fuzz reaches past the first check.
    expect(outcomes.read).toBeGreaterThan(500);
    expect(outcomes.refused).toBeGreaterThan(500);
  });

  it('gives a valid mesh or a HeadFileError for 10,000 glTF files with edited JSON (well-formed GLB around it)', async () => {
    const json = JSON.parse(toGltfJson(gltfSpec)) as Record<string, unknown>;
    const bin = toGlb(gltfSpec);
    // Every number, string and list in the JSON, by path.
    const leaves: Array<Array<string | number>> = [];
    const walk = (value: unknown, path: Array<string | number>): void => {
      if (path.length > 0) leaves.push(path);
      if (Array.isArray(value)) value.forEach((v, i) => walk(v, [...path, i]));
      else if (typeof value === 'object' && value !== null) for (const [k, v] of Object.entries(value)) walk(v, [...path, k]);
    };
    walk(json, []);
    const values = fc.oneof(
      fc.constantFrom<unknown>(0, 1, 2, 3, 4, 5, 6, 7, -1, 0.5, 255, 65535, 5120, 5121, 5123, 5125, 5126, 4294967295, 1e9, null, 'VEC3', 'SCALAR', [], {}, [0], [0, 1], 'data:,x', 'x.bin'),
      fc.integer(),
    );
    const outcomes = { read: 0, refused: 0 };
    await fc.assert(
      fc.asyncProperty(
        fc.array(fc.tuple(fc.nat(leaves.length - 1), values, fc.boolean()), { minLength: 1, maxLength: 3 }),
        fc.boolean(),
        async (edits, asGlb) => {
          const edited = structuredClone(json) as Record<string, unknown>;
          // Each edit puts in a copy of its value: fast-check hands out the same [] and {} every time it picks
          // them, and a later edit writing into one put in earlier (in this run or an earlier one) would change
          // that constant for every run after it, up to an array that holds itself (seed 1437171957 did that).
          for (const [leaf, value, remove] of edits) {
            const path = leaves[leaf]!;
            let owner: unknown = edited;
            for (const key of path.slice(0, -1)) owner = (owner as Record<string | number, unknown> | undefined)?.[key];
            if (typeof owner !== 'object' || owner === null) continue;
            const key = path[path.length - 1]!;
            if (remove && !Array.isArray(owner)) delete (owner as Record<string | number, unknown>)[key];
            else (owner as Record<string | number, unknown>)[key] = structuredClone(value);
          }
          let bytes: Uint8Array;
          if (asGlb) {
            // The edited JSON in a GLB with the seed's binary chunk (the data URI left out).
            const buffers = edited.buffers;
            if (Array.isArray(buffers) && typeof buffers[0] === 'object' && buffers[0] !== null) delete (buffers[0] as Record<string, unknown>).uri;
            bytes = glbWith(JSON.stringify(edited), bin);
          } else {
            bytes = encode(JSON.stringify(edited));
          }
          outcomes[await readsOrRefuses(bytes, asGlb ? 'head.glb' : 'head.gltf')]++;
        },
      ),
      { numRuns: runs(10_000) },
    );
    expect(outcomes.read).toBeGreaterThan(500);
    expect(outcomes.refused).toBeGreaterThan(500);
  });
});

/** A GLB of `json` and the binary chunk of `seed` (a GLB). */
function glbWith(json: string, seed: Uint8Array): Uint8Array {
  const view = new DataView(seed.buffer, seed.byteOffset, seed.byteLength);
  const jsonLength = view.getUint32(12, true);
  const binChunk = seed.subarray(20 + jsonLength);
  let text = json;
  while (encode(text).length % 4 !== 0) text += ' ';
  const jsonBytes = encode(text);
  const out = new Uint8Array(20 + jsonBytes.length + binChunk.length);
  const outView = new DataView(out.buffer);
  outView.setUint32(0, 0x46546c67, true);
  outView.setUint32(4, 2, true);
  outView.setUint32(8, out.length, true);
  outView.setUint32(12, jsonBytes.length, true);
  outView.setUint32(16, 0x4e4f534a, true);
  out.set(jsonBytes, 20);
  out.set(binChunk, 20 + jsonBytes.length);
  return out;
}
