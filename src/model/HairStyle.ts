import { LIMITS } from './limits';
import type { Modifier } from './modifiers';

/**
 * The style document: everything a person makes, as plain immutable data
 * (numbers, strings, arrays, plain objects; vectors are [x, y, z]). It travels
 * as JSON in files and links, so it never holds three.js objects or typed
 * arrays, and every change is a new document made by an op (src/model/ops/).
 */

/** A point or direction in head space: metres, y up, the face toward +z. */
export type Vec3 = readonly [number, number, number];

/** A wisp's name within its style, e.g. "w3". Only ids.ts and the validator make them. */
export type WispId = string & { readonly __brand: 'WispId' };

/**
 * How member strands spread around the key strand: the paper's model (one
 * random offset at the root that grows linearly toward the tip, §3.3) or
 * Choe & Ko's (2005) independent random offset per control point.
 */
export type Distribution = 'linear-offset' | 'choe-ko';

export interface WispParams {
  /** m: largest initial offset of a member strand (0 = smooth, parallel strands; larger = fuzzy). */
  readonly maxOffset: number;
  /** Ratio: at the tip the offset is (1 + offsetGrowth) × the initial one. */
  readonly offsetGrowth: number;
  /** 0..1: members are up to this fraction shorter than the key strand. */
  readonly lengthVariation: number;
  readonly distribution: Distribution;
}

export interface Wisp {
  readonly id: WispId;
  /** Scalp triangle indices of the style's head; the first anchors the key strand at its centroid. */
  readonly triangles: readonly number[];
  /** Control points of the key strand (a Catmull-Rom spline), head space; the first is the root. */
  readonly keyStrand: readonly Vec3[];
  readonly params: WispParams;
  /** Applied in order to the member strands after the paper's offsets (see modifiers.ts); at most MAX_MODIFIERS. */
  readonly modifiers: readonly Modifier[];
}

export interface HairParams {
  /** '#rrggbb', sRGB. */
  readonly colour: string;
  /** m, strand width at the root. */
  readonly strandWidth: number;
  /** Integer: points each generated strand is sampled at. */
  readonly pointsPerStrand: number;
  /** uint32: seeds root placement and member offsets, so a style always grows the same hair. */
  readonly seed: number;
  /** Multiplies every density. */
  readonly densityScale: number;
}

export interface DensityMap {
  /** Strands per cm² where no override applies. */
  readonly default: number;
  /** [triangle, strands per cm²], sorted by triangle, each triangle once. */
  readonly overrides: readonly (readonly [triangle: number, density: number])[];
}

export interface HairStyle {
  readonly schemaVersion: 2;
  readonly name: string;
  /** The head whose triangle numbering the wisps use (HeadMesh id and version). */
  readonly head: { readonly id: string; readonly version: number };
  readonly hair: HairParams;
  readonly density: DensityMap;
  readonly wisps: readonly Wisp[];
  /** The stack a new wisp starts with (Fill, New wisp). */
  readonly defaultModifiers: readonly Modifier[];
}

export const CURRENT_SCHEMA_VERSION = 2;

export const DEFAULT_HAIR: HairParams = Object.freeze({
  colour: '#4b3221', // a mid brown
  strandWidth: 8e-5, // 80 µm: a typical scalp hair
  pointsPerStrand: 24,
  seed: 1,
  densityScale: 1,
});

/** Strands per cm²: a real scalp has roughly 100k–150k hairs over 600–800 cm². */
export const DEFAULT_DENSITY = 150;

export const DEFAULT_WISP_PARAMS: WispParams = Object.freeze({
  maxOffset: 0.004,
  offsetGrowth: 1.5,
  lengthVariation: 0.15,
  distribution: 'linear-offset',
});

/** A style with no wisps yet, made on `head`. A name beyond LIMITS.nameLength is cut: it is a label, not worth an error. */
export function emptyStyle(head: { readonly id: string; readonly version: number }, name: string): HairStyle {
  return Object.freeze({
    schemaVersion: CURRENT_SCHEMA_VERSION,
    name: name.slice(0, LIMITS.nameLength),
    head: Object.freeze({ id: head.id, version: head.version }),
    hair: DEFAULT_HAIR,
    density: Object.freeze({ default: DEFAULT_DENSITY, overrides: Object.freeze([]) }),
    wisps: Object.freeze([]),
    defaultModifiers: Object.freeze([]),
  });
}
