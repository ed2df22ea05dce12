import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import { expectedStrandCount } from '../../src/model/density';
import type { HairStyle } from '../../src/model/HairStyle';
import { LIMITS } from '../../src/model/limits';
import { setDensity } from '../../src/model/ops/setDensity';
import { validateStyle } from '../../src/model/validateStyle';
import { countingArray } from '../workCount';
import { defaultModifier } from '../../src/model/modifiers';
import { centroid, isFrozenAll, scalpRun, styleWithWisps } from './styleFixtures';

let head: HeadMesh;
let style: HairStyle;
let nonScalp: number;
beforeAll(() => {
  head = buildMannequinHead();
  let s = styleWithWisps(head, 4);
  s = setDensity(s, { head, triangles: scalpRun(head, 100, 3), density: 90 });
  s = setDensity(s, { head, triangles: scalpRun(head, 5000, 2), density: 220 });
  style = s;
  nonScalp = head.scalpMask.indexOf(0);
});

// eslint-disable-next-line @typescript-eslint/no-explicit-any
type Doc = any;
/** A mutable deep copy, as a file would give. */
const copy = (): Doc => JSON.parse(JSON.stringify(style));

function rejected(input: unknown): { path: string; message: string } {
  const result = validateStyle(input, head);
  if (result.ok) throw new Error('expected the style to be rejected');
  return result.error;
}

describe('validateStyle accepts', () => {
  it('a valid style round-tripped through JSON, unchanged', () => {
    const result = validateStyle(JSON.parse(JSON.stringify(style)), head);
    expect(result.ok).toBe(true);
    if (!result.ok) return;
    expect(result.style).toEqual(style);
    expect(result.style.wisps).toHaveLength(4);
    expect(result.style.density.overrides).toHaveLength(5);
  });

  it('returns a fresh, deep-frozen copy that later changes to the input cannot reach', () => {
    const input = copy();
    const result = validateStyle(input, head);
    if (!result.ok) throw new Error(result.error.message);
    expect(result.style).not.toBe(input);
    expect(result.style.wisps[0]!.keyStrand).not.toBe(input.wisps[0].keyStrand);
    expect(isFrozenAll(result.style)).toBe(true);
    input.wisps[0].keyStrand[1][0] = 99;
    input.name = 'changed';
    expect(result.style.wisps[0]!.keyStrand[1]![0]).toBe(style.wisps[0]!.keyStrand[1]![0]);
    expect(result.style.name).toBe('Fixture');
  });

  it('a root within 1 mm of its anchor centroid (JSON rounding is tolerated)', () => {
    const doc = copy();
    doc.wisps[1].keyStrand[0][0] += 0.0009;
    expect(validateStyle(doc, head).ok).toBe(true);
  });

  it('objects without a prototype (Object.create(null)) as plain data', () => {
    const doc = copy();
    doc.hair = Object.assign(Object.create(null), doc.hair);
    expect(validateStyle(doc, head).ok).toBe(true);
  });
});

interface Case {
  readonly rule: string;
  readonly change: (doc: Doc) => void;
  readonly path: string;
  readonly message: RegExp;
}

const cases: Case[] = [
  // Structure and types.
  { rule: 'schemaVersion must be 2', change: (d) => (d.schemaVersion = 0), path: 'schemaVersion', message: /^schemaVersion must be 2 \(got 0\)$/ },
  { rule: 'unknown top-level key', change: (d) => (d.extra = 1), path: 'extra', message: /^extra is not a known field$/ },
  { rule: 'unknown nested key', change: (d) => (d.wisps[2].params.curl = 3), path: 'wisps[2].params.curl', message: /^wisps\[2\]\.params\.curl is not a known field$/ },
  { rule: 'missing field', change: (d) => delete d.hair.seed, path: 'hair.seed', message: /^hair\.seed is missing$/ },
  { rule: 'name not a string', change: (d) => (d.name = 42), path: 'name', message: /^name must be a string \(got 42\)$/ },
  { rule: 'name too long', change: (d) => (d.name = 'x'.repeat(LIMITS.nameLength + 1)), path: 'name', message: /^name must be 0 to 200 characters long \(got a string of 201 characters\)$/ },
  { rule: 'head not an object', change: (d) => (d.head = 'mannequin'), path: 'head', message: /^head must be an object \(got "mannequin"\)$/ },
  { rule: 'head version not an integer', change: (d) => (d.head.version = 1.5), path: 'head.version', message: /^head\.version must be a whole number/ },
  { rule: 'colour not #rrggbb', change: (d) => (d.hair.colour = 'brown'), path: 'hair.colour', message: /^hair\.colour must be a colour "#rrggbb" \(got "brown"\)$/ },
  { rule: 'strandWidth too small', change: (d) => (d.hair.strandWidth = 0), path: 'hair.strandWidth', message: /^hair\.strandWidth must be from 0\.000001 to 0\.001 m \(got 0\)$/ },
  { rule: 'strandWidth too large', change: (d) => (d.hair.strandWidth = 0.002), path: 'hair.strandWidth', message: /^hair\.strandWidth must be from .* \(got 0\.002\)$/ },
  { rule: 'pointsPerStrand too few', change: (d) => (d.hair.pointsPerStrand = 1), path: 'hair.pointsPerStrand', message: /^hair\.pointsPerStrand must be a whole number from 2 to 64 \(got 1\)$/ },
  { rule: 'pointsPerStrand too many', change: (d) => (d.hair.pointsPerStrand = 65), path: 'hair.pointsPerStrand', message: /from 2 to 64 \(got 65\)$/ },
  { rule: 'pointsPerStrand not an integer', change: (d) => (d.hair.pointsPerStrand = 24.5), path: 'hair.pointsPerStrand', message: /^hair\.pointsPerStrand must be a whole number \(got 24\.5\)$/ },
  { rule: 'seed negative', change: (d) => (d.hair.seed = -1), path: 'hair.seed', message: /^hair\.seed must be a whole number from 0 to 4294967295 \(got -1\)$/ },
  { rule: 'seed beyond uint32', change: (d) => (d.hair.seed = 2 ** 32), path: 'hair.seed', message: /\(got 4294967296\)$/ },
  { rule: 'densityScale negative', change: (d) => (d.hair.densityScale = -0.1), path: 'hair.densityScale', message: /^hair\.densityScale must be from 0 to 4 \(got -0\.1\)$/ },
  { rule: 'densityScale too large', change: (d) => (d.hair.densityScale = 4.5), path: 'hair.densityScale', message: /\(got 4\.5\)$/ },
  { rule: 'densityScale NaN (from code)', change: (d) => (d.hair.densityScale = NaN), path: 'hair.densityScale', message: /^hair\.densityScale must be a finite number \(got NaN\)$/ },
  { rule: 'densityScale Infinity (from code)', change: (d) => (d.hair.densityScale = Infinity), path: 'hair.densityScale', message: /^hair\.densityScale must be a finite number \(got Infinity\)$/ },
  { rule: 'default density too large', change: (d) => (d.density.default = 1001), path: 'density.default', message: /^density\.default must be from 0 to 1000 strands\/cm² \(got 1001\)$/ },
  { rule: 'default density negative', change: (d) => (d.density.default = -1), path: 'density.default', message: /\(got -1\)$/ },
  { rule: 'override not a pair', change: (d) => (d.density.overrides[1] = [5]), path: 'density.overrides[1]', message: /^density\.overrides\[1\] must be a pair \[triangle, density\] \(got an array of 1 item\)$/ },
  { rule: 'override density too large', change: (d) => (d.density.overrides[0][1] = 2000), path: 'density.overrides[0][1]', message: /\(got 2000\)$/ },
  { rule: 'override triangle not an integer', change: (d) => (d.density.overrides[0][0] = 0.5), path: 'density.overrides[0][0]', message: /must be a whole number \(got 0\.5\)$/ },
  { rule: 'wisp id with odd characters', change: (d) => (d.wisps[0].id = 'w 1'), path: 'wisps[0].id', message: /^wisps\[0\]\.id must use only letters, digits/ },
  { rule: 'wisp id empty', change: (d) => (d.wisps[0].id = ''), path: 'wisps[0].id', message: /^wisps\[0\]\.id must be 1 to 64 characters long \(got ""\)$/ },
  { rule: 'wisp id too long', change: (d) => (d.wisps[0].id = 'w'.repeat(65)), path: 'wisps[0].id', message: /must be 1 to 64 characters long/ },
  { rule: 'wisp with no triangles', change: (d) => (d.wisps[1].triangles = []), path: 'wisps[1].triangles', message: /^wisps\[1\]\.triangles must hold 1 to 30000 triangles \(got an array of 0 items\)$/ },
  { rule: 'wisp with too many triangles', change: (d) => (d.wisps[1].triangles = new Array(LIMITS.trianglesPerWisp + 1).fill(0)), path: 'wisps[1].triangles', message: /must hold 1 to 30000 triangles \(got an array of 30001 items\)$/ },
  { rule: 'triangle index not an integer', change: (d) => (d.wisps[1].triangles[3] = 7.5), path: 'wisps[1].triangles[3]', message: /^wisps\[1\]\.triangles\[3\] must be a whole number \(got 7\.5\)$/ },
  { rule: 'triangle index negative', change: (d) => (d.wisps[1].triangles[3] = -2), path: 'wisps[1].triangles[3]', message: /from 0 to 4294967295 \(got -2\)$/ },
  { rule: 'triangle index a string', change: (d) => (d.wisps[1].triangles[3] = '7'), path: 'wisps[1].triangles[3]', message: /must be a finite number \(got "7"\)$/ },
  { rule: 'triangle index a hole in a sparse array', change: (d) => delete d.wisps[1].triangles[3], path: 'wisps[1].triangles[3]', message: /must be a finite number \(got nothing\)$/ },
  { rule: 'key strand of one point', change: (d) => (d.wisps[0].keyStrand = d.wisps[0].keyStrand.slice(0, 1)), path: 'wisps[0].keyStrand', message: /^wisps\[0\]\.keyStrand must hold 2 to 64 control points \(got an array of 1 item\)$/ },
  { rule: 'key strand of 65 points', change: (d) => (d.wisps[0].keyStrand = new Array(65).fill([0, 0, 0])), path: 'wisps[0].keyStrand', message: /must hold 2 to 64 control points \(got an array of 65 items\)$/ },
  { rule: 'point with two coordinates', change: (d) => (d.wisps[0].keyStrand[2] = [0, 0]), path: 'wisps[0].keyStrand[2]', message: /^wisps\[0\]\.keyStrand\[2\] must be a point \[x, y, z\] \(got an array of 2 items\)$/ },
  { rule: 'point with four coordinates', change: (d) => d.wisps[0].keyStrand[2].push(0), path: 'wisps[0].keyStrand[2]', message: /must be a point \[x, y, z\] \(got an array of 4 items\)$/ },
  { rule: 'coordinate NaN (from code)', change: (d) => (d.wisps[3].keyStrand[2][1] = NaN), path: 'wisps[3].keyStrand[2][1]', message: /^wisps\[3\]\.keyStrand\[2\]\[1\] must be a finite number \(got NaN\)$/ },
  { rule: 'coordinate -Infinity (from code)', change: (d) => (d.wisps[3].keyStrand[2][0] = -Infinity), path: 'wisps[3].keyStrand[2][0]', message: /must be a finite number \(got -Infinity\)$/ },
  { rule: 'coordinate beyond 2 m', change: (d) => (d.wisps[3].keyStrand[4][2] = 2.5), path: 'wisps[3].keyStrand[4][2]', message: /^wisps\[3\]\.keyStrand\[4\]\[2\] must be from -2 to 2 m \(got 2\.5\)$/ },
  { rule: 'coordinate null', change: (d) => (d.wisps[3].keyStrand[4][2] = null), path: 'wisps[3].keyStrand[4][2]', message: /must be a finite number \(got null\)$/ },
  { rule: 'maxOffset negative', change: (d) => (d.wisps[2].params.maxOffset = -0.001), path: 'wisps[2].params.maxOffset', message: /^wisps\[2\]\.params\.maxOffset must be from 0 to 0\.05 m \(got -0\.001\)$/ },
  { rule: 'maxOffset too large', change: (d) => (d.wisps[2].params.maxOffset = 0.06), path: 'wisps[2].params.maxOffset', message: /\(got 0\.06\)$/ },
  { rule: 'offsetGrowth too large', change: (d) => (d.wisps[2].params.offsetGrowth = 21), path: 'wisps[2].params.offsetGrowth', message: /must be from 0 to 20 \(got 21\)$/ },
  { rule: 'offsetGrowth negative', change: (d) => (d.wisps[2].params.offsetGrowth = -1), path: 'wisps[2].params.offsetGrowth', message: /\(got -1\)$/ },
  { rule: 'lengthVariation too large', change: (d) => (d.wisps[2].params.lengthVariation = 0.96), path: 'wisps[2].params.lengthVariation', message: /must be from 0 to 0\.95 \(got 0\.96\)$/ },
  { rule: 'unknown distribution', change: (d) => (d.wisps[2].params.distribution = 'gaussian'), path: 'wisps[2].params.distribution', message: /must be "linear-offset" or "choe-ko" \(got "gaussian"\)$/ },
  { rule: 'too many wisps', change: (d) => (d.wisps = new Array(LIMITS.wisps + 1).fill(d.wisps[0])), path: 'wisps', message: /^wisps must hold at most 2000 wisps \(got an array of 2001 items\)$/ },
  {
    rule: 'too many triangles over all wisps',
    change: (d) => (d.wisps = new Array(20).fill(0).map(() => ({ ...d.wisps[0], triangles: new Array(LIMITS.trianglesPerWisp).fill(0) }))),
    path: 'wisps',
    message: /^wisps must hold at most 500000 triangles in all \(they hold 600000\)$/,
  },
  // Rules that need the head.
  { rule: 'made on another head', change: (d) => (d.head = { id: 'bust', version: 3 }), path: 'head', message: /made on head "bust" version 3, but the loaded head is "mannequin" version 1/ },
  { rule: 'made on another version of the head', change: (d) => (d.head.version = 2), path: 'head', message: /made on head "mannequin" version 2, but the loaded head is "mannequin" version 1/ },
  { rule: 'triangle out of range', change: (d) => (d.wisps[1].triangles[2] = 10_000_000), path: 'wisps[1].triangles[2]', message: /^wisps\[1\]\.triangles\[2\] is triangle 10000000, but the head has only 44548 triangles$/ },
  { rule: 'triangle not on the scalp', change: (d) => (d.wisps[1].triangles[2] = nonScalp), path: 'wisps[1].triangles[2]', message: /is triangle \d+, which is not on the scalp/ },
  { rule: 'triangle twice in one wisp', change: (d) => (d.wisps[1].triangles[5] = d.wisps[1].triangles[4]), path: 'wisps[1].triangles[5]', message: /^wisps\[1\]\.triangles\[5\] is triangle \d+, which this wisp already lists$/ },
  { rule: 'triangle in two wisps', change: (d) => d.wisps[3].triangles.push(d.wisps[1].triangles[6]), path: 'wisps[3].triangles[8]', message: /^wisps\[3\]\.triangles\[8\] is triangle \d+, which wisps\[1\] already uses$/ },
  { rule: 'duplicate wisp id', change: (d) => (d.wisps[2].id = d.wisps[0].id), path: 'wisps[2].id', message: /^wisps\[2\]\.id "w1" is already the id of wisps\[0\]$/ },
  { rule: 'root off its anchor', change: (d) => (d.wisps[2].keyStrand[0][1] += 0.002), path: 'wisps[2].keyStrand[0]', message: /^wisps\[2\]\.keyStrand\[0\] \(the root\) must lie within 1\.00 mm of the centroid of the anchor triangle \d+ \(it is 2\.00 mm away\)$/ },
  {
    rule: 'consecutive control points too close',
    change: (d) => (d.wisps[2].keyStrand[3] = d.wisps[2].keyStrand[2].map((x: number) => x + 1e-5)),
    path: 'wisps[2].keyStrand[3]',
    message: /^wisps\[2\]\.keyStrand\[3\] must be at least 0\.100 mm from the control point before it \(it is 0\.0173 mm away\)$/,
  },
  // Modifier stacks: every field's range, named.
  { rule: 'modifiers not a list', change: (d) => (d.wisps[0].modifiers = {}), path: 'wisps[0].modifiers', message: /^wisps\[0\]\.modifiers must be an array/ },
  { rule: 'more than 8 modifiers', change: (d) => (d.wisps[0].modifiers = Array.from({ length: 9 }, () => defaultModifier('clump'))), path: 'wisps[0].modifiers', message: /must hold 0 to 8 modifiers/ },
  { rule: 'unknown modifier type', change: (d) => (d.wisps[0].modifiers = [{ type: 'perm' }]), path: 'wisps[0].modifiers[0]', message: /must have a type: one of "clump", "curl", "wave", "frizz", "cut", "taper"/ },
  { rule: 'clump amount above 1', change: (d) => (d.wisps[0].modifiers = [{ ...defaultModifier('clump'), amount: 1.5 }]), path: 'wisps[0].modifiers[0].amount', message: /must be from 0 to 1 \(got 1\.5\)$/ },
  { rule: 'curl radius too large', change: (d) => (d.wisps[1].modifiers = [defaultModifier('clump'), { ...defaultModifier('curl'), radius: 0.5 }]), path: 'wisps[1].modifiers[1].radius', message: /must be from 0 to 0\.03 m/ },
  { rule: 'curl turns negative', change: (d) => (d.wisps[0].modifiers = [{ ...defaultModifier('curl'), turnsPer10cm: -1 }]), path: 'wisps[0].modifiers[0].turnsPer10cm', message: /must be from 0 to 20/ },
  { rule: 'wave wavelength zero', change: (d) => (d.wisps[0].modifiers = [{ ...defaultModifier('wave'), wavelength: 0 }]), path: 'wisps[0].modifiers[0].wavelength', message: /must be from 0\.005 to 0\.5 m/ },
  { rule: 'wave direction NaN', change: (d) => (d.wisps[0].modifiers = [{ ...defaultModifier('wave'), direction: NaN }]), path: 'wisps[0].modifiers[0].direction', message: /must be a finite number/ },
  { rule: 'frizz fraction above 1', change: (d) => (d.wisps[0].modifiers = [{ ...defaultModifier('frizz'), fraction: 2 }]), path: 'wisps[0].modifiers[0].fraction', message: /must be from 0 to 1/ },
  { rule: 'cut mode unknown', change: (d) => (d.wisps[0].modifiers = [{ ...defaultModifier('cut'), mode: 'shave' }]), path: 'wisps[0].modifiers[0].mode', message: /must be "length" or "plane"/ },
  { rule: 'cut plane normal zero', change: (d) => (d.wisps[0].modifiers = [{ ...defaultModifier('cut'), plane: { origin: [0, 0, 0], normal: [0, 0, 0] } }]), path: 'wisps[0].modifiers[0].plane.normal', message: /must be a direction/ },
  { rule: 'modifier with an unknown field', change: (d) => (d.wisps[0].modifiers = [{ ...defaultModifier('taper'), colour: 1 }]), path: 'wisps[0].modifiers[0].colour', message: /is not a known field/ },
  { rule: 'profile with one knot', change: (d) => (d.wisps[0].modifiers = [{ ...defaultModifier('taper'), profile: [[0, 1]] }]), path: 'wisps[0].modifiers[0].profile', message: /must hold 2 to 5 knots/ },
  { rule: 'profile knots out of order', change: (d) => (d.wisps[0].modifiers = [{ ...defaultModifier('curl'), profile: [[0.5, 1], [0.2, 1]] }]), path: 'wisps[0].modifiers[0].profile', message: /rising order/ },
  { rule: 'profile value above 1', change: (d) => (d.wisps[0].modifiers = [{ ...defaultModifier('frizz'), profile: [[0, 0], [1, 3]] }]), path: 'wisps[0].modifiers[0].profile[1][1]', message: /must be from 0 to 1/ },
  { rule: 'default stack missing', change: (d) => delete d.defaultModifiers, path: 'defaultModifiers', message: /is missing/ },
  { rule: 'default stack with a bad modifier', change: (d) => (d.defaultModifiers = [{ ...defaultModifier('clump'), variation: -1 }]), path: 'defaultModifiers[0].variation', message: /must be from 0 to 1/ },
  { rule: 'overrides not sorted', change: (d) => d.density.overrides.reverse(), path: 'density.overrides[1][0]', message: /must be sorted by triangle, each triangle once/ },
  { rule: 'override triangle twice', change: (d) => (d.density.overrides[1][0] = d.density.overrides[0][0]), path: 'density.overrides[1][0]', message: /must be sorted by triangle, each triangle once/ },
  { rule: 'override triangle out of range', change: (d) => d.density.overrides.push([10_000_000, 5]), path: 'density.overrides[5][0]', message: /is triangle 10000000, but the head has only 44548 triangles$/ },
  { rule: 'override triangle not on the scalp', change: (d) => (d.density.overrides = [[nonScalp, 5]]), path: 'density.overrides[0][0]', message: /which is not on the scalp/ },
];

describe('validateStyle rejects, naming the field', () => {
  it.each(cases)('$rule', ({ change, path, message }) => {
    const doc = copy();
    change(doc);
    const error = rejected(doc);
    expect(error.path).toBe(path);
    expect(error.message).toMatch(message);
  });

  it('too many strands, giving the count', () => {
    const doc = copy();
    const used = new Set<number>(style.wisps.slice(1).flatMap((w) => w.triangles));
    const free = Array.from(head.scalpTriangles).filter((t) => !used.has(t)).slice(0, 4000);
    doc.wisps[0].triangles = free;
    doc.wisps[0].keyStrand = doc.wisps[0].keyStrand.map((p: number[]) => {
      const c = centroid(head, free[0]!);
      const r = doc.wisps[0].keyStrand[0];
      return [p[0]! - r[0] + c[0], p[1]! - r[1] + c[1], p[2]! - r[2] + c[2]];
    });
    doc.density.default = 1000;
    doc.hair.densityScale = 4;
    const expected = expectedStrandCount(doc, head);
    expect(expected).toBeGreaterThan(LIMITS.totalStrands);
    const error = rejected(doc);
    expect(error.path).toBe('wisps');
    expect(error.message).toContain(`about ${Math.round(expected).toLocaleString('en-US')} strands`);
    expect(error.message).toContain('more than the 300,000');
    // The same wisps at the default density fit.
    doc.density.default = 150;
    doc.hair.densityScale = 1;
    expect(validateStyle(doc, head).ok).toBe(true);
  });

  it('a document that is not an object', () => {
    for (const input of [null, undefined, 42, 'style', [], new (class Style {})()]) {
      expect(rejected(input)).toEqual({ path: '', message: expect.stringMatching(/^the style must be an object \(got /) });
    }
  });

  it('an object with a doctored prototype', () => {
    const doc = Object.assign(Object.create({ polluted: true }), copy());
    expect(rejected(doc).message).toBe('the style must be an object (got an object)');
  });

  it('a __proto__ key from JSON, without touching any prototype', () => {
    const text = JSON.stringify(copy()).replace('"hair":{', '"hair":{"__proto__":{"polluted":1},');
    const error = rejected(JSON.parse(text));
    expect(error).toEqual({ path: 'hair.__proto__', message: 'hair.__proto__ is not a known field' });
    expect(({} as Record<string, unknown>)['polluted']).toBeUndefined();
  });

  it('fields inherited through the prototype instead of own', () => {
    const doc = copy();
    doc.hair = Object.assign(Object.create(Object.assign(Object.create(null), { seed: 1 })), { ...doc.hair, seed: undefined });
    expect(rejected(doc).path).toBe('hair');
  });

  it('a getter that throws, or a hostile Proxy, as an error instead of an exception', () => {
    const doc = copy();
    Object.defineProperty(doc, 'name', { enumerable: true, get: () => { throw new Error('boom'); } });
    expect(rejected(doc)).toEqual({ path: '', message: 'the style could not be read: boom' });
    const proxy = new Proxy(copy(), { get: () => { throw new Error('trap'); } });
    expect(rejected(proxy).message).toBe('the style could not be read: trap');
  });

  it('deeply nested arrays where a point belongs, without recursing into them', () => {
    let nested: unknown[] = [0, 0, 0];
    for (let i = 0; i < 100_000; i++) nested = [nested, 0, 0];
    const doc = copy();
    doc.wisps[0].keyStrand[1] = nested;
    expect(rejected(doc)).toMatchObject({ path: 'wisps[0].keyStrand[1][0]', message: expect.stringContaining('must be a finite number (got an array of 3 items)') });
  });
});

describe('huge inputs are rejected before they are read', () => {
  const TEN_MILLION = 10_000_000;
  const huge: Array<[string, (doc: Doc, big: unknown[]) => void, string, string]> = [
    ['wisps', (d, big) => (d.wisps = big), 'wisps', '(got an array of 10000000 items)'],
    // Counted over all wisps before any wisp is read.
    ['triangles', (d, big) => (d.wisps[0].triangles = big), 'wisps', 'at most 500000 triangles in all (they hold 10000024)'],
    ['keyStrand', (d, big) => (d.wisps[0].keyStrand = big), 'wisps[0].keyStrand', '(got an array of 10000000 items)'],
    ['overrides', (d, big) => (d.density.overrides = big), 'density.overrides', '(got an array of 10000000 items)'],
  ];
  it.each(huge)('a 10-million-element %s array, by its length, reading none of its items', (_, change, path, says) => {
    const big = countingArray(new Array(TEN_MILLION).fill(0));
    const doc = copy();
    change(doc, big.array);
    const error = rejected(doc);
    expect(error.path).toBe(path);
    expect(error.message).toContain(says);
    expect(big.reads()).toBe(0);
  });

  it('a 10-million-character name', () => {
    const doc = copy();
    doc.name = 'x'.repeat(TEN_MILLION);
    expect(rejected(doc).message).toBe('name must be 0 to 200 characters long (got a string of 10000000 characters)');
  });
});
