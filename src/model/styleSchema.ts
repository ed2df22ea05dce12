import * as v from 'valibot';
import type { WispId } from './HairStyle';
import { isPlainObject } from './isPlainObject';
import { LIMITS } from './limits';
import { MAX_MODIFIERS, MAX_PROFILE_KNOTS, MIN_PROFILE_KNOTS, MODIFIER_FIELDS, MODIFIER_TYPES, type ModifierField } from './modifiers';

/**
 * The structure of a version-2 style, as valibot schemas: types, finite
 * numbers, integers, ranges and sizes, but nothing that needs the head (see
 * checkStyleOnHead.ts). Every message completes a sentence that starts with
 * the field's path; describeIssue.ts adds the path and "(got …)".
 *
 * Unknown keys are rejected, not stripped: a version-1 file only ever holds
 * these fields (a later studio that adds one bumps schemaVersion), so an
 * unknown key means a typo or a hand-edit whose data would otherwise vanish
 * without a word on the next save.
 *
 * Arrays have their length checked before their items are read, so a
 * ten-million-element array costs one comparison.
 */

const FINITE = 'must be a finite number';

function record<const TEntries extends v.ObjectEntries>(entries: TEntries) {
  return v.pipe(
    v.custom<Record<string, unknown>>(isPlainObject, 'must be an object'),
    v.strictObject(entries, (issue) => (issue.expected === 'never' ? 'is not a known field' : 'is missing')),
  );
}

function list<TItem extends v.GenericSchema>(item: TItem, min: number, max: number, what: string) {
  return v.pipe(
    v.custom<unknown[]>((input) => Array.isArray(input), 'must be an array'),
    v.check((input) => input.length >= min && input.length <= max, `must hold ${min} to ${max} ${what}`),
    v.array(item),
  );
}

/** A fixed-length array; the length is checked first so the message names it. */
function tuple<const TItems extends v.TupleItems>(items: TItems, what: string) {
  return v.pipe(
    v.custom<unknown[]>((input) => Array.isArray(input) && input.length === items.length, `must be ${what}`),
    v.strictTuple(items),
  );
}

function finite(min: number, max: number, unit = '') {
  return v.pipe(
    v.number(FINITE),
    v.finite(FINITE),
    v.minValue(min, `must be from ${min} to ${max}${unit}`),
    v.maxValue(max, `must be from ${min} to ${max}${unit}`),
  );
}

function integer(min: number, max: number) {
  return v.pipe(
    v.number(FINITE),
    v.finite(FINITE),
    v.integer('must be a whole number'),
    v.minValue(min, `must be a whole number from ${min} to ${max}`),
    v.maxValue(max, `must be a whole number from ${min} to ${max}`),
  );
}

function text(min: number, max: number) {
  return v.pipe(v.string('must be a string'), v.minLength(min, `must be ${min} to ${max} characters long`), v.maxLength(max, `must be ${min} to ${max} characters long`));
}

export const WISP_ID_PATTERN = /^[A-Za-z0-9_-]+$/;
export const COLOUR_PATTERN = /^#[0-9a-fA-F]{6}$/;

const coordinate = finite(-LIMITS.maxCoordinate, LIMITS.maxCoordinate, ' m');
const point = tuple([coordinate, coordinate, coordinate], 'a point [x, y, z]');
/** Structural bound only; checkStyleOnHead compares indices with the head's triangle count. */
const triangleIndex = integer(0, 0xffffffff);

const wispParams = record({
  maxOffset: finite(0, LIMITS.maxOffset, ' m'),
  offsetGrowth: finite(0, LIMITS.maxOffsetGrowth),
  lengthVariation: finite(0, LIMITS.maxLengthVariation),
  distribution: v.picklist(['linear-offset', 'choe-ko'], 'must be "linear-offset" or "choe-ko"'),
});

function ranged(f: ModifierField) {
  return finite(f.min, f.max, f.unit === 'mm' || f.unit === 'cm' ? ' m' : f.unit === '°' ? ' degrees' : '');
}

/** 2–5 knots [at, value], at and value 0..1, at rising. */
const profile = v.pipe(
  list(tuple([finite(0, 1), finite(0, 1)], 'a knot [at, value]'), MIN_PROFILE_KNOTS, MAX_PROFILE_KNOTS, 'knots'),
  v.check((knots) => knots.every((k, i) => i === 0 || k[0] > knots[i - 1]![0]), 'must have its knots in rising order of "at" (0 root … 1 tip), each at a different place'),
);

const F = MODIFIER_FIELDS;
const unitVector = v.pipe(
  point,
  v.check((n) => Math.hypot(n[0], n[1], n[2]) > 1e-6, 'must be a direction (not all zero)'),
);

/** A modifier's fields once its type is known (the object check is made before, in `modifier`). */
function shape<const TEntries extends v.ObjectEntries>(entries: TEntries) {
  return v.strictObject(entries, (issue) => (issue.expected === 'never' ? 'is not a known field' : 'is missing'));
}

const modifierShapes = {
  clump: shape({ type: v.literal('clump'), amount: ranged(F.clump.amount), variation: ranged(F.clump.variation), profile }),
  curl: shape({
    type: v.literal('curl'),
    radius: ranged(F.curl.radius),
    turnsPer10cm: ranged(F.curl.turnsPer10cm),
    phaseSpread: ranged(F.curl.phaseSpread),
    fadeIn: ranged(F.curl.fadeIn),
    profile,
  }),
  wave: shape({ type: v.literal('wave'), amplitude: ranged(F.wave.amplitude), wavelength: ranged(F.wave.wavelength), direction: ranged(F.wave.direction), profile }),
  frizz: shape({ type: v.literal('frizz'), amplitude: ranged(F.frizz.amplitude), frequency: ranged(F.frizz.frequency), fraction: ranged(F.frizz.fraction), profile }),
  cut: shape({
    type: v.literal('cut'),
    mode: v.picklist(['length', 'plane'], 'must be "length" or "plane"'),
    length: ranged(F.cut.length),
    plane: record({ origin: point, normal: unitVector }),
  }),
  taper: shape({ type: v.literal('taper'), profile }),
};

const modifierTypeList = MODIFIER_TYPES.map((t) => `"${t}"`).join(', ');

/** One modifier: its type is read first, so the message names the field of that type that is wrong. */
export const modifierSchema = v.pipe(
  v.custom<Record<string, unknown>>(isPlainObject, 'must be an object'),
  v.check((m) => typeof m['type'] === 'string' && (MODIFIER_TYPES as readonly string[]).includes(m['type']), `must have a type: one of ${modifierTypeList}`),
  v.variant('type', [modifierShapes.clump, modifierShapes.curl, modifierShapes.wave, modifierShapes.frizz, modifierShapes.cut, modifierShapes.taper]),
);

const modifierStack = list(modifierSchema, 0, MAX_MODIFIERS, 'modifiers');

const wisp = record({
  id: v.pipe(
    text(1, LIMITS.wispIdLength),
    v.regex(WISP_ID_PATTERN, 'must use only letters, digits, "-" and "_"'),
    v.transform((id) => id as WispId),
  ),
  triangles: list(triangleIndex, 1, LIMITS.trianglesPerWisp, 'triangles'),
  keyStrand: list(point, LIMITS.minControlPoints, LIMITS.maxControlPoints, 'control points'),
  params: wispParams,
  modifiers: modifierStack,
});

/** Triangles over all wisps, counted from the raw arrays' lengths before any wisp is read. */
function totalTriangles(wisps: readonly unknown[]): number {
  let total = 0;
  for (const w of wisps) {
    if (!isPlainObject(w) || !Object.prototype.hasOwnProperty.call(w, 'triangles')) continue;
    const triangles = w['triangles'];
    if (Array.isArray(triangles)) total += triangles.length;
  }
  return total;
}

export const styleSchema = record({
  schemaVersion: v.literal(2, 'must be 2'),
  name: text(0, LIMITS.nameLength),
  head: record({ id: text(1, LIMITS.headIdLength), version: integer(0, Number.MAX_SAFE_INTEGER) }),
  hair: record({
    colour: v.pipe(v.string('must be a string'), v.regex(COLOUR_PATTERN, 'must be a colour "#rrggbb"')),
    strandWidth: finite(LIMITS.minStrandWidth, LIMITS.maxStrandWidth, ' m'),
    pointsPerStrand: integer(LIMITS.minPointsPerStrand, LIMITS.maxPointsPerStrand),
    seed: integer(0, 0xffffffff),
    densityScale: finite(0, LIMITS.maxDensityScale),
  }),
  density: record({
    default: finite(0, LIMITS.maxDensity, ' strands/cm²'),
    overrides: list(
      tuple([triangleIndex, finite(0, LIMITS.maxDensity, ' strands/cm²')], 'a pair [triangle, density]'),
      0,
      LIMITS.densityOverrides,
      'overrides',
    ),
  }),
  wisps: v.pipe(
    v.custom<unknown[]>((input) => Array.isArray(input), 'must be an array'),
    v.check((input) => input.length <= LIMITS.wisps, `must hold at most ${LIMITS.wisps} wisps`),
    v.check(
      (input) => totalTriangles(input) <= LIMITS.totalWispTriangles,
      (issue) => `must hold at most ${LIMITS.totalWispTriangles} triangles in all (they hold ${totalTriangles(issue.input)})`,
    ),
    v.array(wisp),
  ),
  defaultModifiers: modifierStack,
});
