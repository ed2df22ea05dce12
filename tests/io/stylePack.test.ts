import fc from 'fast-check';
import { beforeAll, describe, expect, it } from 'vitest';
import { fullScalpStyle } from '../../bench/share/fullScalpStyle';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import { checkRawStyle } from '../../src/io/readStyle';
import { packStyle, unpackStyle } from '../../src/io/stylePack';
import { emptyStyle, type HairStyle, type Vec3, type Wisp } from '../../src/model/HairStyle';
import { LIMITS } from '../../src/model/limits';
import { PRESETS } from '../../src/model/presets/presetStyles';
import { validateStyle } from '../../src/model/validateStyle';
import { runs } from '../fuzzSettings';
import { centroid, freezeAll, scalpRun, styleWithWisps } from '../model/styleFixtures';
import { MAX_MODIFIERS, MODIFIER_FIELDS, type Modifier } from '../../src/model/modifiers';
import { longFormStyle } from './ioFixtures';

let head: HeadMesh;
beforeAll(() => {
  head = buildMannequinHead();
});

/** Checks the style is valid, then that pack → unpack → validate gives it back exactly (−0 and every bit of every double). */
function expectExactRoundTrip(style: HairStyle): void {
  const valid = validateStyle(style, head);
  if (!valid.ok) throw new Error(`the test style itself is invalid: ${valid.error.message}`);
  const back = checkRawStyle(unpackStyle(packStyle(style, head), head), head);
  if (!back.ok) throw new Error(`the round trip is invalid: ${back.error.message}`);
  expect(JSON.stringify(back.style)).toBe(JSON.stringify(style));
  // toEqual compares numbers with Object.is, so −0 against 0 fails here.
  expect(back.style).toEqual(style);
}

const withWisp = (style: HairStyle, w: number, change: (wisp: Wisp) => Wisp): HairStyle => {
  const wisps = style.wisps.slice();
  wisps[w] = change(wisps[w]!);
  return freezeAll({ ...style, wisps });
};

describe('packStyle and unpackStyle', () => {
  it.each(Object.keys(PRESETS) as (keyof typeof PRESETS)[])('give back the %s preset exactly', (preset) => {
    expectExactRoundTrip(PRESETS[preset].build(head));
  });

  it('give back a 100-wisp style covering the whole scalp exactly', () => {
    expectExactRoundTrip(fullScalpStyle(head));
  });

  it('give back the empty style, and one with a single one-triangle wisp', () => {
    expectExactRoundTrip(emptyStyle(head, ''));
    const one = styleWithWisps(head, 1);
    expectExactRoundTrip(withWisp(one, 0, (w) => ({ ...w, triangles: w.triangles.slice(0, 1) })));
  });

  it('give back a partly covered scalp, with uncovered triangles between wisps', () => {
    expectExactRoundTrip(styleWithWisps(head, 7));
  });

  it('give back triangle lists in any order: anchor not the smallest, the rest unsorted, or descending', () => {
    const base = styleWithWisps(head, 4);
    const style = freezeAll({
      ...base,
      wisps: base.wisps.map((w, i) => {
        const t = w.triangles;
        // 0: anchor last of the sorted list, rest ascending (still the owner map's form); 1: rest descending; 2: shuffled; 3: as made.
        const triangles = [[t[7]!, ...t.slice(0, 7)], [t[0]!, ...t.slice(1).reverse()], [t[3]!, t[6]!, t[0]!, t[5]!, t[1]!, t[7]!, t[2]!, t[4]!], t][i]!;
        const root = centroid(head, triangles[0]!);
        return { ...w, triangles, keyStrand: [root, ...w.keyStrand.slice(1)] };
      }),
    });
    expectExactRoundTrip(style);
    const raw = unpackStyle(packStyle(style, head), head) as unknown as HairStyle;
    expect(raw.wisps.map((w) => w.triangles)).toEqual(style.wisps.map((w) => w.triangles));
  });

  it('give back roots anywhere within the tolerance of their centroid', () => {
    const base = styleWithWisps(head, 3);
    const offsets: Vec3[] = [
      [LIMITS.rootTolerance * 0.99, 0, 0],
      [0.0002, -0.0003, 0.0004],
      [1e-12, -1e-15, 0],
    ];
    let style = base;
    offsets.forEach((d, w) => {
      style = withWisp(style, w, (wisp) => {
        const c = centroid(head, wisp.triangles[0]!);
        return { ...wisp, keyStrand: [[c[0] + d[0], c[1] + d[1], c[2] + d[2]], ...wisp.keyStrand.slice(1)] };
      });
    });
    expectExactRoundTrip(style);
  });

  it('give back coordinates off the grid, −0, tiny, and at the largest allowed', () => {
    const base = styleWithWisps(head, 2);
    const style = withWisp(base, 1, (wisp) => ({
      ...wisp,
      keyStrand: [
        wisp.keyStrand[0]!,
        [-0, 0.123456789, 0.1],
        [0, -0, 0.2],
        [1e-300, 5e-324, 0.3],
        [LIMITS.maxCoordinate, -LIMITS.maxCoordinate, 1.99999],
        [0.1 + 0.2, 1 / 3, -Math.PI / 2],
        [-1.99999, 0.00001, -0.00001],
      ],
    }));
    expectExactRoundTrip(style);
  });

  it('give back density overrides of many values, −0 among them, and every header field', () => {
    const triangles = scalpRun(head, 500, 40);
    const values = [0, -0, 1000, 150, 0.5, 1 / 3, 999.9999999, 5e-324, 150, 0];
    const base = styleWithWisps(head, 2);
    const style = freezeAll({
      ...base,
      name: 'Ünïcødé <b>&</b> "quoted" \\ 💇',
      hair: { colour: '#A0b1C2', strandWidth: 1e-6, pointsPerStrand: 64, seed: 0xffffffff, densityScale: 0.123 },
      density: { default: 0.1, overrides: triangles.map((t, i) => [t, values[i % values.length]!] as const) },
      wisps: base.wisps.map((w, i) => ({ ...w, params: { maxOffset: i ? 0 : LIMITS.maxOffset, offsetGrowth: 1 / 7, lengthVariation: 0.95, distribution: i ? 'choe-ko' : 'linear-offset' } as const })),
    });
    expectExactRoundTrip(style);
  });

  it('give back −0 wherever the header holds a number', () => {
    const base = styleWithWisps(head, 2);
    expectExactRoundTrip(
      freezeAll({
        ...base,
        head: { ...base.head },
        hair: { ...base.hair, seed: -0, densityScale: -0 },
        density: { default: -0, overrides: [] },
        wisps: base.wisps.map((w) => ({ ...w, params: { ...w.params, maxOffset: -0, offsetGrowth: -0, lengthVariation: -0 } })),
      }),
    );
  });

  it('give back the style that takes every long form at once', () => {
    expectExactRoundTrip(longFormStyle(head));
  });

  it('give back exactly any valid random edit of a fixture style', () => {
    const base = styleWithWisps(head, 6);
    // Any valid modifier: every field across its range, its ends and −0 included.
    const F = MODIFIER_FIELDS;
    const ranged = (f: { min: number; max: number }) => fc.oneof(fc.constantFrom(f.min, f.max, ...(f.min === 0 ? [-0] : [])), fc.double({ min: f.min, max: f.max, noNaN: true }));
    const profile = fc
      .uniqueArray(fc.double({ min: 0, max: 1, noNaN: true, noDefaultInfinity: true }), { minLength: 2, maxLength: 5, comparator: (a, b) => a === b })
      .chain((ats) => fc.tuple(...ats.sort((a, b) => a - b).map((at) => fc.tuple(fc.constant(at), fc.double({ min: 0, max: 1, noNaN: true })))));
    const vec = fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: 0.01, max: 1, noNaN: true }));
    const modifier: fc.Arbitrary<Modifier> = fc.oneof(
      fc.record({ type: fc.constant('clump' as const), amount: ranged(F.clump.amount), variation: ranged(F.clump.variation), profile }),
      fc.record({ type: fc.constant('curl' as const), radius: ranged(F.curl.radius), turnsPer10cm: ranged(F.curl.turnsPer10cm), phaseSpread: ranged(F.curl.phaseSpread), fadeIn: ranged(F.curl.fadeIn), profile }),
      fc.record({ type: fc.constant('wave' as const), amplitude: ranged(F.wave.amplitude), wavelength: ranged(F.wave.wavelength), direction: ranged(F.wave.direction), profile }),
      fc.record({ type: fc.constant('frizz' as const), amplitude: ranged(F.frizz.amplitude), frequency: ranged(F.frizz.frequency), fraction: ranged(F.frizz.fraction), profile }),
      fc.record({ type: fc.constant('cut' as const), mode: fc.constantFrom('length' as const, 'plane' as const), length: ranged(F.cut.length), plane: fc.record({ origin: vec, normal: vec }) }),
      fc.record({ type: fc.constant('taper' as const), profile }),
    );
    const pool = scalpRun(head, 3000, 160);
    const coordinate = fc.oneof(
      fc.integer({ min: -4000, max: 4000 }).map((steps) => steps / 1e5), // on the 10 µm grid
      fc.double({ min: -0.04, max: 0.04, noNaN: true }), // anywhere, −0 included
    );
    const step = fc.tuple(coordinate, coordinate, coordinate);
    const wispEdit = fc.record({
      steps: fc.array(step, { minLength: 1, maxLength: 8 }),
      rootOffset: fc.option(fc.tuple(fc.double({ min: -4e-4, max: 4e-4, noNaN: true }), fc.double({ min: -4e-4, max: 4e-4, noNaN: true }), fc.constant(0))),
      order: fc.constantFrom('ascending', 'anchor-last', 'shuffled'),
      seed: fc.nat(),
      modifiers: fc.array(modifier, { maxLength: MAX_MODIFIERS }),
    });
    const edit = fc.record({
      owners: fc.array(fc.integer({ min: -1, max: base.wisps.length - 1 }), { minLength: pool.length, maxLength: pool.length }),
      wisps: fc.array(wispEdit, { minLength: base.wisps.length, maxLength: base.wisps.length }),
      densities: fc.array(fc.option(fc.oneof(fc.constantFrom(0, -0, 1000, 150), fc.double({ min: 0, max: 1000, noNaN: true })), { nil: undefined }), { minLength: pool.length, maxLength: pool.length }),
    });
    let tried = 0;
    fc.assert(
      fc.property(edit, ({ owners, wisps, densities }) => {
        const made: Wisp[] = [];
        base.wisps.forEach((wisp, w) => {
          let triangles = pool.filter((_, i) => owners[i] === w);
          if (triangles.length === 0) return;
          const e = wisps[w]!;
          if (e.order === 'anchor-last') triangles = [triangles[triangles.length - 1]!, ...triangles.slice(0, -1)];
          if (e.order === 'shuffled') triangles = triangles.map((t, i) => [t, (i * 2654435761 + e.seed) % 1009] as const).sort((a, b) => a[1] - b[1]).map(([t]) => t);
          const c = centroid(head, triangles[0]!);
          const root: Vec3 = e.rootOffset ? [c[0] + e.rootOffset[0], c[1] + e.rootOffset[1], c[2]] : c;
          const keyStrand: Vec3[] = [root];
          for (const s of e.steps) {
            const p = keyStrand[keyStrand.length - 1]!;
            keyStrand.push([p[0] + s[0], p[1] + 0.01 + Math.abs(s[1]), p[2] + s[2]]);
          }
          // Some points exactly on the grid, as the tools leave them; the rest where the arithmetic put them.
          made.push({ ...wisp, modifiers: e.modifiers, triangles, keyStrand: keyStrand.map((p, i) => (i > 0 && i % 2 === 0 ? (p.map((v) => Math.round(v * 1e5) / 1e5) as unknown as Vec3) : p)) });
        });
        const overrides = pool
          .map((t, i) => [t, densities[i]] as const)
          .filter((o): o is readonly [number, number] => o[1] !== undefined)
          .sort((a, b) => a[0] - b[0]);
        const style = freezeAll({ ...base, density: { ...base.density, overrides }, wisps: made });
        fc.pre(validateStyle(style, head).ok);
        tried++;
        expectExactRoundTrip(style);
      }),
      { numRuns: runs(150) },
    );
    expect(tried).toBeGreaterThan(100);
  });
});
