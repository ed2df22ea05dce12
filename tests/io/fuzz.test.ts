import { deflateSync } from 'fflate';
import fc from 'fast-check';
import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import { DecodeError } from '../../src/io/bytes';
import { checkRawStyle, readStyleText, styleToText, type ReadResult } from '../../src/io/readStyle';
import { readShareFragment, shareFragment } from '../../src/io/shareLink';
import { packStyle, unpackStyle } from '../../src/io/stylePack';
import { validateStyle } from '../../src/model/validateStyle';
import { runs } from '../fuzzSettings';
import { LINK_PREFIX, linkOfDeflated, linkOfPacked, longFormStyle, patchHead } from './ioFixtures';

/**
 * Hostile input for every decoder: random text and bytes, and valid
 * encodings of a small style damaged at random. Each must come back as a
 * style that validates or as an error in the shape the UI shows, never a
 * throw. The issue asks for at least 10,000 runs each. (That hostile sizes
 * cost nothing is counted where it can be, not timed here: bombs and long
 * links in shareLink.test.ts, counts in bytes.test.ts, huge arrays in
 * validateStyle.test.ts and readStyle.test.ts.)
 */
const RUNS = runs(10_000);

let head: HeadMesh;
/** The binary decoders walk the whole scalp on every call: they run on a 600-triangle patch of it (see patchHead). */
let patch: HeadMesh;
beforeAll(() => {
  head = buildMannequinHead();
  patch = patchHead(head, 600);
});

const B64 = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_';

type Mutation =
  | { kind: 'flip'; at: number; bit: number }
  | { kind: 'set'; at: number; value: number }
  | { kind: 'truncate'; at: number }
  | { kind: 'insert'; at: number; bytes: Uint8Array }
  | { kind: 'duplicate'; at: number; length: number; to: number }
  | { kind: 'delete'; at: number; length: number };

const mutation: fc.Arbitrary<Mutation> = fc.oneof(
  { arbitrary: fc.record({ kind: fc.constant('flip' as const), at: fc.nat(), bit: fc.nat(7) }), weight: 3 },
  { arbitrary: fc.record({ kind: fc.constant('set' as const), at: fc.nat(), value: fc.oneof(fc.nat(255), fc.constantFrom(0, 0x7f, 0x80, 0xff)) }), weight: 2 },
  fc.record({ kind: fc.constant('truncate' as const), at: fc.nat() }),
  fc.record({ kind: fc.constant('insert' as const), at: fc.nat(), bytes: fc.uint8Array({ minLength: 1, maxLength: 12 }) }),
  fc.record({ kind: fc.constant('duplicate' as const), at: fc.nat(), length: fc.integer({ min: 1, max: 80 }), to: fc.nat() }),
  fc.record({ kind: fc.constant('delete' as const), at: fc.nat(), length: fc.integer({ min: 1, max: 12 }) }),
);
const mutations = fc.array(mutation, { minLength: 1, maxLength: 4 });

/** `input` with the mutations applied in turn; positions wrap around its length. `byte` maps the values put in. */
function mutate(input: Uint8Array, list: readonly Mutation[], byte: (v: number) => number = (v) => v): Uint8Array {
  const b = Array.from(input);
  for (const m of list) {
    const n = b.length;
    switch (m.kind) {
      case 'flip':
        if (n) b[m.at % n] = byte(b[m.at % n]! ^ (1 << m.bit));
        break;
      case 'set':
        if (n) b[m.at % n] = byte(m.value);
        break;
      case 'truncate':
        b.length = m.at % (n + 1);
        break;
      case 'insert':
        b.splice(m.at % (n + 1), 0, ...Array.from(m.bytes, byte));
        break;
      case 'duplicate':
        if (n) b.splice(m.to % (n + 1), 0, ...b.slice(m.at % n, (m.at % n) + m.length));
        break;
      case 'delete':
        if (n) b.splice(m.at % n, m.length);
        break;
    }
  }
  return Uint8Array.from(b);
}

/** Text damaged like bytes; what goes in is mostly base64url, now and then any character. */
function mutateText(text: string, list: readonly Mutation[]): string {
  const codes = mutate(Uint8Array.from(text, (c) => c.charCodeAt(0)), list, (v) => (v < 240 ? B64.charCodeAt(v % 64) : v));
  return String.fromCharCode(...codes);
}

/** The contract every reader keeps: a style that validates on `on`, or an error with a path and a message. */
function expectWellFormed(result: ReadResult, on: HeadMesh, prefix: string): void {
  if (result.ok) {
    expect(validateStyle(result.style, on).ok).toBe(true);
    return;
  }
  expect(typeof result.error.path).toBe('string');
  expect(typeof result.error.message).toBe('string');
  expect(result.error.message.startsWith(prefix)).toBe(true);
  expect(result.error.message.length).toBeGreaterThan(prefix.length + 3);
  expect(result.error.message.length).toBeLessThan(1000);
}

describe('fuzzing the decoders', () => {
  it(`readShareFragment: ${RUNS} random and damaged links`, () => {
    const style = longFormStyle(patch);
    const fragment = shareFragment(style, patch);
    const deflated = Buffer.from(fragment.slice(4), 'base64url');
    expect(readShareFragment(fragment, patch).ok).toBe(true);
    const link = fc.oneof(
      fc.string(),
      fc.string({ unit: 'binary' }).map((s) => `#s=${s}`),
      fc.string({ unit: fc.constantFrom(...B64), maxLength: 400 }).map((s) => `s=${s.length % 2 ? 1 : 2}.${s}`),
      fc.uint8Array({ maxLength: 1500 }).map((b) => linkOfDeflated(deflateSync(b))),
      { arbitrary: mutations.map((m) => linkOfDeflated(mutate(deflated, m))), weight: 3 },
      { arbitrary: mutations.map((m) => mutateText(fragment, m)), weight: 3 },
    );
    let read = 0;
    fc.assert(
      fc.property(link, (input) => {
        const result = readShareFragment(input, patch);
        expectWellFormed(result, patch, `${LINK_PREFIX} `);
        if (!result.ok) return;
        // The link's CRC-32: damage is refused, never opened as some other style.
        expect(result.style).toEqual(style);
        read++;
      }),
      { numRuns: RUNS },
    );
    expect(read).toBeGreaterThan(0);
  });

  it(`unpackStyle: ${RUNS} damaged packings, directly and through a link`, () => {
    const style = longFormStyle(patch);
    const packed = packStyle(style, patch);
    const headerEnd = 2 + (packed[0]! & 0x7f) + (packed[1]! & 0x7f) * 128;
    const bytes = fc.oneof(
      { arbitrary: mutations.map((m) => mutate(packed, m)), weight: 6 },
      fc.uint8Array({ maxLength: 1500 }),
      // A good header (and maybe some wisps) with random bytes after it.
      fc.tuple(fc.integer({ min: headerEnd, max: packed.length }), fc.uint8Array({ maxLength: 800 })).map(([cut, tail]) => {
        const out = new Uint8Array(cut + tail.length);
        out.set(packed.subarray(0, cut));
        out.set(tail, cut);
        return out;
      }),
    );
    let read = 0;
    fc.assert(
      fc.property(bytes, (input) => {
        let expected: ReadResult;
        try {
          const raw = unpackStyle(input, patch);
          expected = checkRawStyle(raw, patch);
          expectWellFormed(expected, patch, '');
        } catch (error) {
          // The only way unpackStyle may fail: a DecodeError that says why.
          if (!(error instanceof DecodeError)) throw error;
          expect(error.message).not.toBe('');
          expected = { ok: false, error: { path: '', message: error.message } };
        }
        const link = linkOfPacked(input);
        const result = readShareFragment(link, patch);
        expectWellFormed(result, patch, `${LINK_PREFIX} `);
        // The link says what the unpacker found, in the same words.
        if (expected.ok) {
          read++;
          expect(result.ok && result.style).toEqual(expected.style);
        } else expect(!result.ok && result.error.message).toBe(`${LINK_PREFIX} ${expected.error.message}.`);
      }),
      { numRuns: RUNS },
    );
    expect(read).toBeGreaterThan(0);
  });

  it(`readStyleText: ${RUNS} random and damaged documents`, () => {
    const style = longFormStyle(head);
    const text = styleToText(style);
    expect(readStyleText(text, head).ok).toBe(true);
    const doc = JSON.parse(text) as unknown;

    // Every place in the document, the whole of it included.
    const paths: (string | number)[][] = [];
    const walk = (value: unknown, path: (string | number)[]) => {
      paths.push(path);
      if (Array.isArray(value)) value.forEach((v, i) => walk(v, [...path, i]));
      else if (value && typeof value === 'object') for (const [k, v] of Object.entries(value)) walk(v, [...path, k]);
    };
    walk(doc, []);

    const zeros = (n: number, item: string) => `[${new Array<string>(n).fill(item).join(',')}]`;
    const nested = (depth: number) => `${'['.repeat(depth)}${']'.repeat(depth)}`;
    // Just past the limits on wisps, control points and triangles per wisp. (Past the 500,000 density
    // overrides is a 3 MB document, too slow to parse 10,000 times: readStyle.test.ts has that one.)
    const big = [zeros(65, '0'), zeros(2_001, '{}'), zeros(30_001, '0'), zeros(30_001, '[0,0]'), zeros(65, '[0,0,0]'), nested(1_000), nested(100_000), `"${'x'.repeat(100_000)}"`];
    const raw = fc.oneof(
      { arbitrary: fc.constantFrom('NaN', 'Infinity', '-Infinity', '1e999', '-1e999', '-0', '-1', '-0.0001', '1e308', '5e-324', '4294967296', '9007199254740993', '0.5', '2.0000001', '65', '1001'), weight: 4 },
      { arbitrary: fc.constantFrom('"NaN"', '""', '"1"', 'null', 'true', 'false', '[]', '{}', '"#zzzzzz"', '"choe-ko"', '"w1"', '"a b"', '"\\u0000"', '{"__proto__": {"polluted": 1}}', '{"constructor": {"prototype": {}}}'), weight: 3 },
      fc.constantFrom(...big),
      fc.double().map(String),
      fc.integer().map(String),
      fc.string().map((s) => JSON.stringify(s)),
      fc.jsonValue({ maxDepth: 3 }).map((v) => JSON.stringify(v)),
    );
    type Edit = { kind: 'replace' | 'delete' | 'add'; at: number; key: string; raw: string };
    const edit: fc.Arbitrary<Edit> = fc.record({
      kind: fc.constantFrom('replace', 'replace', 'replace', 'delete', 'add'),
      at: fc.nat(),
      key: fc.oneof(fc.constantFrom('__proto__', 'constructor', 'extra', 'schemaVersion', 'wisps', ''), fc.string({ maxLength: 8 })),
      raw,
    });
    /** The document's text with the edits made; raw JSON text goes in where placeholders were. */
    const editedText = (edits: readonly Edit[]): string => {
      const copy = JSON.parse(text) as unknown;
      const inserts: string[] = [];
      for (const e of edits) {
        const path = paths[e.at % paths.length]!;
        const placeholder = `@@${inserts.length}@@`;
        let parent: unknown = null;
        let target: unknown = copy;
        for (const k of path) {
          if (target === null || typeof target !== 'object' || !Object.prototype.hasOwnProperty.call(target, k)) {
            target = undefined;
            break;
          }
          parent = target;
          target = (target as Record<string | number, unknown>)[k];
        }
        if (target === undefined) continue;
        if (e.kind === 'add' && target && typeof target === 'object' && !Array.isArray(target)) {
          Object.defineProperty(target, e.key, { value: placeholder, enumerable: true, configurable: true, writable: true });
          inserts.push(e.raw);
        } else if (path.length === 0) {
          if (e.kind === 'replace') return e.raw;
        } else if (e.kind === 'delete') {
          if (Array.isArray(parent)) parent.splice(path[path.length - 1] as number, 1);
          else delete (parent as Record<string, unknown>)[path[path.length - 1]!];
        } else {
          (parent as Record<string | number, unknown>)[path[path.length - 1]!] = placeholder;
          inserts.push(e.raw);
        }
      }
      return JSON.stringify(copy).replace(/"@@(\d+)@@"/g, (_, i: string) => inserts[Number(i)]!);
    };

    const input = fc.oneof(
      fc.string(),
      fc.string().map((s) => `{${s}`),
      fc.jsonValue().map((v) => JSON.stringify(v)),
      fc.dictionary(fc.string(), fc.jsonValue({ maxDepth: 2 })).map((o) => JSON.stringify({ schemaVersion: 1, ...o })),
      { arbitrary: fc.array(edit, { minLength: 1, maxLength: 3 }).map(editedText), weight: 6 },
      { arbitrary: mutations.map((m) => String.fromCharCode(...mutate(Uint8Array.from(text, (c) => c.charCodeAt(0) & 0xff), m))), weight: 2 },
    );
    let read = 0;
    fc.assert(
      fc.property(input, (t) => {
        const result = readStyleText(t, head);
        expectWellFormed(result, head, 'The text ');
        if (result.ok) read++;
      }),
      { numRuns: RUNS },
    );
    expect(read).toBeGreaterThan(0);
    expect(Object.prototype).not.toHaveProperty('polluted');
  });
});
