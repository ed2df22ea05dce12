import { triangleCount, type HeadMesh } from '../geometry/head/HeadMesh';
import type { HairStyle, Vec3, Wisp, WispParams } from '../model/HairStyle';
import { LIMITS } from '../model/limits';
import { onGrid, STEPS_PER_METRE } from '../model/precision';
import { triangleCentroid } from '../model/scalpAnchor';
import { deflateSync } from 'fflate';
import { ByteReader, ByteWriter, DecodeError } from './bytes';

/**
 * A version-1 style packed into bytes for a share link: a small JSON header
 * (name, head, hair, the distinct wisp parameters and densities, wisp ids)
 * followed by the bulk in varints — which wisp owns each scalp triangle,
 * coded as "the same as neighbour k" wherever it is (almost everywhere
 * inside a wisp's patch), control points as grid steps from the point the
 * curve predicts,
 * a root at its anchor's centroid as one flag. Anything that does not fit a
 * short form (a coordinate off the grid, a triangle list not in the usual
 * order of anchor then ascending) takes a long form,
 * so every valid document comes back exactly. Unpacking gives a raw document
 * for the validator; it checks only what it needs to read safely.
 *
 * Layout 1 (links made before modifiers) has no stacks; layout 2 adds the
 * distinct stacks to the header and a stack number after each wisp's
 * parameters. A layout-1 packing unpacks to the version-1 document it held.
 */

/** The layouts unpackStyle reads; packStyle writes the newest. */
export type PackLayout = 1 | 2;
export const PACK_LAYOUT: PackLayout = 2;

interface Header {
  schemaVersion: number;
  /** Layout 2: the distinct modifier stacks (each wisp names one) and the stack new wisps start with. */
  stacks?: unknown[];
  defaultModifiers?: unknown;
  name: string;
  head: { id: string; version: number };
  hair: unknown;
  densityDefault: number;
  params: WispParams[];
  densities: number[];
  ids: string[];
}

/** Header JSON bytes we read at most (names and ids are short; 2,000 ids fit easily). */
const MAX_HEADER_BYTES = 256 * 1024;

/**
 * JSON has no −0, yet a valid style may hold it in any number (JSON.parse
 * gives −0 for "-0"): the header writes it as {"-0":0}, an object no valid
 * style holds, so the round trip stays exact.
 */
const NEGATIVE_ZERO = '-0';

function markNegativeZero(_key: string, value: unknown): unknown {
  return Object.is(value, -0) ? { [NEGATIVE_ZERO]: 0 } : value;
}

function restoreNegativeZero(_key: string, value: unknown): unknown {
  if (typeof value !== 'object' || value === null || Array.isArray(value)) return value;
  const keys = Object.keys(value);
  return keys.length === 1 && keys[0] === NEGATIVE_ZERO && (value as Record<string, unknown>)[NEGATIVE_ZERO] === 0 ? -0 : value;
}

const ROOT_AT_ANCHOR = 0;
const ROOT_GIVEN = 1;
const ASCENDING = 0;
const ANY_ORDER = 1;
/** A wisp's triangles: from the owner map (anchor first, the rest ascending) or listed. */
const FROM_MAP = 0;
const LISTED = 1;

function sameVec(a: Vec3, b: Vec3): boolean {
  return Object.is(a[0], b[0]) && Object.is(a[1], b[1]) && Object.is(a[2], b[2]);
}

function isAscending(list: readonly number[], from: number): boolean {
  for (let i = from + 1; i < list.length; i++) if (list[i]! <= list[i - 1]!) return false;
  return true;
}

/** Triangles after the first: gaps between ascending indices, or signed steps when unsorted. */
function writeIndexList(out: ByteWriter, list: readonly number[], from: number): void {
  if (isAscending(list, from)) {
    out.varint(ASCENDING);
    let previous = -1;
    for (let i = from; i < list.length; i++) {
      out.varint(list[i]! - previous - 1);
      previous = list[i]!;
    }
  } else {
    out.varint(ANY_ORDER);
    let previous = 0;
    for (let i = from; i < list.length; i++) {
      out.signed(list[i]! - previous);
      previous = list[i]!;
    }
  }
}

function readIndexList(input: ByteReader, count: number, limit: number, what: string): number[] {
  const order = input.varint(`${what} order`);
  if (order !== ASCENDING && order !== ANY_ORDER) throw new DecodeError(`${what} has an unknown order code ${order}`);
  const list = new Array<number>(count);
  let previous = order === ASCENDING ? -1 : 0;
  for (let i = 0; i < count; i++) {
    const value = order === ASCENDING ? previous + 1 + input.varint(what) : previous + input.signed(what);
    if (value < 0 || value >= limit) throw new DecodeError(`${what} names triangle ${value}, but the head has ${limit}`);
    list[i] = value;
    previous = value;
  }
  return list;
}

/**
 * The order the owner map visits the scalp: breadth first over edge
 * neighbours, so every triangle after the first of each connected piece has
 * a neighbour already coded. Depends on the head alone, which both sides share.
 */
interface ScalpWalk {
  readonly order: Int32Array;
  /** Position of each triangle in `order` (−1 off the scalp). */
  readonly rank: Int32Array;
}

const walks = new WeakMap<HeadMesh, ScalpWalk>();

function scalpWalk(head: HeadMesh): ScalpWalk {
  const cached = walks.get(head);
  if (cached) return cached;
  const { adjacency } = head.topology;
  const rank = new Int32Array(triangleCount(head)).fill(-1);
  const order = new Int32Array(head.scalpTriangles.length);
  let length = 0;
  for (const start of head.scalpTriangles) {
    if (rank[start]! >= 0) continue;
    rank[start] = length;
    order[length++] = start;
    for (let next = length - 1; next < length; next++) {
      const t = order[next]!;
      for (let e = 0; e < 3; e++) {
        const n = adjacency[t * 3 + e]!;
        if (n < 0 || rank[n]! >= 0 || head.scalpMask[n] !== 1) continue;
        rank[n] = length;
        order[length++] = n;
      }
    }
  }
  const walk = { order, rank };
  walks.set(head, walk);
  return walk;
}

/** Owners seen so far, most recent first: a wisp met again along the walk gets a small number. */
class RecentOwners {
  private readonly list: number[] = [];

  indexOf(o: number): number {
    return this.list.indexOf(o);
  }

  get length(): number {
    return this.list.length;
  }

  at(i: number): number {
    return this.list[i]!;
  }

  use(o: number): void {
    const i = this.list.indexOf(o);
    if (i === 0) return;
    if (i > 0) this.list.splice(i, 1);
    this.list.unshift(o);
  }
}

/** How the owner map guesses first: from the neighbours (painted patches), or the wisp whose anchor is nearest (patches grown around their anchors). */
const NEIGHBOURS_FIRST = 0;
const NEAREST_ANCHOR_FIRST = 1;

/** For each scalp triangle, the wisp (of those in the map) whose anchor centroid is nearest; −1 with none. */
function nearestAnchors(head: HeadMesh, anchors: readonly (readonly [wisp: number, triangle: number])[]): Int32Array {
  const c = head.topology.centroids;
  const nearest = new Int32Array(triangleCount(head)).fill(-1);
  for (const t of head.scalpTriangles) {
    let best = Infinity;
    for (const [w, a] of anchors) {
      const d = (c[t * 3]! - c[a * 3]!) ** 2 + (c[t * 3 + 1]! - c[a * 3 + 1]!) ** 2 + (c[t * 3 + 2]! - c[a * 3 + 2]!) ** 2;
      if (d < best) {
        best = d;
        nearest[t] = w;
      }
    }
  }
  return nearest;
}

/** The guesses for `t`, best first: distinct owners of coded neighbours, led by the nearest anchor's wisp in that mode. */
function guesses(head: HeadMesh, walk: ScalpWalk, owner: Int32Array, nearest: Int32Array | null, t: number, out: number[]): number[] {
  out.length = 0;
  if (nearest) out.push(nearest[t]!);
  const { adjacency } = head.topology;
  for (let e = 0; e < 3; e++) {
    const n = adjacency[t * 3 + e]!;
    if (n < 0 || walk.rank[n]! < 0 || walk.rank[n]! >= walk.rank[t]!) continue;
    const o = owner[n]!;
    if (!out.includes(o)) out.push(o);
  }
  return out;
}

/**
 * Symbol k < 4: the k-th guess. Symbol 4 + j: the j-th most recently seen
 * owner; j = (owners seen) introduces a new one, given next as owner + 1
 * (0: no wisp).
 */
const GUESSES = 4;

function writeOwnerSymbols(out: ByteWriter, head: HeadMesh, owner: Int32Array, nearest: Int32Array | null): void {
  const walk = scalpWalk(head);
  const candidates: number[] = [];
  const recent = new RecentOwners();
  for (const t of walk.order) {
    const o = owner[t]!;
    const k = guesses(head, walk, owner, nearest, t, candidates).indexOf(o);
    if (k >= 0) out.varint(k);
    else {
      const j = recent.indexOf(o);
      out.varint(GUESSES + (j >= 0 ? j : recent.length));
      if (j < 0) out.varint(o + 1);
    }
    recent.use(o);
  }
}

/** The owner map in whichever guessing mode deflates smaller (the link is what people paste). */
function writeOwnerMap(out: ByteWriter, head: HeadMesh, owner: Int32Array, anchors: readonly (readonly [number, number])[]): void {
  const byNeighbours = new ByteWriter();
  writeOwnerSymbols(byNeighbours, head, owner, null);
  const byAnchors = new ByteWriter();
  writeOwnerSymbols(byAnchors, head, owner, nearestAnchors(head, anchors));
  const a = byNeighbours.finish();
  const b = byAnchors.finish();
  const useAnchors = anchors.length > 0 && deflateSync(b).length < deflateSync(a).length;
  out.varint(useAnchors ? NEAREST_ANCHOR_FIRST : NEIGHBOURS_FIRST);
  out.bytes(useAnchors ? b : a);
}

function readOwnerMap(input: ByteReader, head: HeadMesh, wisps: number, anchors: readonly (readonly [number, number])[]): Int32Array {
  const mode = input.varint('the owner map mode');
  if (mode !== NEIGHBOURS_FIRST && mode !== NEAREST_ANCHOR_FIRST) throw new DecodeError(`the owner map has an unknown mode ${mode}`);
  const nearest = mode === NEAREST_ANCHOR_FIRST ? nearestAnchors(head, anchors) : null;
  const walk = scalpWalk(head);
  const owner = new Int32Array(triangleCount(head)).fill(-1);
  const candidates: number[] = [];
  const recent = new RecentOwners();
  for (const t of walk.order) {
    const symbol = input.varint('the triangle owners');
    let o: number;
    if (symbol < GUESSES) {
      const known = guesses(head, walk, owner, nearest, t, candidates);
      if (symbol >= known.length) throw new DecodeError(`triangle ${t}'s owner refers to a guess it does not have`);
      o = known[symbol]!;
    } else {
      const j = symbol - GUESSES;
      if (j < recent.length) o = recent.at(j);
      else if (j === recent.length) {
        o = input.varint('a triangle owner') - 1;
        if (o >= wisps) throw new DecodeError(`triangle ${t} belongs to wisp ${o + 1}, but there are ${wisps}`);
        if (recent.indexOf(o) >= 0) throw new DecodeError(`triangle ${t}'s owner is introduced twice`);
      } else throw new DecodeError(`triangle ${t}'s owner refers to one not seen yet`);
    }
    owner[t] = o;
    recent.use(o);
  }
  return owner;
}

/** Grid steps of the coordinate the curve predicts from the points before (straight on from the last two). */
function predicted(points: readonly Vec3[], axis: number): number {
  const n = points.length;
  if (n === 0) return 0;
  const last = Math.round(points[n - 1]![axis]! * STEPS_PER_METRE);
  if (n === 1) return last;
  return 2 * last - Math.round(points[n - 2]![axis]! * STEPS_PER_METRE);
}

/** A coordinate: (steps from the prediction) × 2 on the grid; 1 and a float64 off it. */
function writeCoordinate(out: ByteWriter, value: number, prediction: number): void {
  if (onGrid(value) && Math.abs(value) <= LIMITS.maxCoordinate * 2) {
    const delta = Math.round(value * STEPS_PER_METRE) - prediction;
    out.varint((delta >= 0 ? delta * 2 : -delta * 2 - 1) * 2);
  } else {
    out.varint(1);
    out.float64(value);
  }
}

function readCoordinate(input: ByteReader, prediction: number, what: string): number {
  const code = input.varint(what);
  if (code === 1) return input.float64(what);
  if (code % 2 !== 0) throw new DecodeError(`${what} has an unknown form`);
  const z = code / 2;
  const delta = z % 2 === 0 ? z / 2 : -(z + 1) / 2;
  return (prediction + delta || 0) / STEPS_PER_METRE;
}

function writeKeyStrand(out: ByteWriter, wisp: Wisp, head: HeadMesh): void {
  const anchor = wisp.triangles[0]!;
  const rootAtAnchor = anchor < triangleCount(head) && sameVec(wisp.keyStrand[0]!, triangleCentroid(head, anchor));
  out.varint(wisp.keyStrand.length);
  out.varint(rootAtAnchor ? ROOT_AT_ANCHOR : ROOT_GIVEN);
  const written: Vec3[] = [];
  for (let i = 0; i < wisp.keyStrand.length; i++) {
    const p = wisp.keyStrand[i]!;
    if (i > 0 || !rootAtAnchor) for (let axis = 0; axis < 3; axis++) writeCoordinate(out, p[axis]!, predicted(written, axis));
    written.push(p);
  }
}

function readKeyStrand(input: ByteReader, anchor: number, head: HeadMesh, what: string): Vec3[] {
  const count = input.count(`${what} control points`, LIMITS.maxControlPoints, 1);
  const root = input.varint(`${what} root`);
  if (root !== ROOT_AT_ANCHOR && root !== ROOT_GIVEN) throw new DecodeError(`${what} has an unknown root code ${root}`);
  const points: Vec3[] = [];
  for (let i = 0; i < count; i++) {
    if (i === 0 && root === ROOT_AT_ANCHOR) {
      points.push(triangleCentroid(head, anchor));
      continue;
    }
    const p: number[] = [];
    for (let axis = 0; axis < 3; axis++) p.push(readCoordinate(input, predicted(points, axis), `${what} control point ${i}`));
    points.push(p as unknown as Vec3);
  }
  return points;
}

function distinct<T>(values: readonly T[], key: (v: T) => string): { table: T[]; index: number[] } {
  const seen = new Map<string, number>();
  const table: T[] = [];
  const index = values.map((v) => {
    const k = key(v);
    let at = seen.get(k);
    if (at === undefined) {
      at = table.length;
      seen.set(k, at);
      table.push(v);
    }
    return at;
  });
  return { table, index };
}

/** [wisp, anchor triangle] of the wisps in the owner map (on the packing side, those the map assigns their anchor). */
function mappedAnchors(anchors: readonly number[], owner: Int32Array | null): Array<readonly [number, number]> {
  const out: Array<readonly [number, number]> = [];
  anchors.forEach((a, w) => {
    if (a >= 0 && (owner === null || owner[a] === w)) out.push([w, a]);
  });
  return out;
}

/**
 * Owner of each triangle for the wisps whose triangles are all on the scalp,
 * used by no other wisp, and in the usual order; the others are listed.
 */
function mapOwners(style: HairStyle, head: HeadMesh): Int32Array {
  const count = triangleCount(head);
  const uses = new Int32Array(count);
  for (const wisp of style.wisps) for (const t of wisp.triangles) if (t >= 0 && t < count) uses[t]!++;
  const owner = new Int32Array(count).fill(-1);
  style.wisps.forEach((wisp, w) => {
    const mappable = isAscending(wisp.triangles, 1) && wisp.triangles.every((t) => t >= 0 && t < count && head.scalpMask[t] === 1 && uses[t] === 1);
    if (mappable) for (const t of wisp.triangles) owner[t] = w;
  });
  return owner;
}

/** Packs a valid style made on `head`. */
export function packStyle(style: HairStyle, head: HeadMesh): Uint8Array {
  const params = distinct(style.wisps.map((w) => w.params), (p) => JSON.stringify([p.maxOffset, p.offsetGrowth, p.lengthVariation, p.distribution]));
  // Densities keyed by their bits, so 0 and −0 (or any two doubles that print alike) stay apart.
  const densities = distinct(style.density.overrides.map((o) => o[1]), (d) => String(new Float64Array([d])[0]) + (Object.is(d, -0) ? '-' : ''));
  const stacks = distinct(style.wisps.map((w) => w.modifiers), (m) => JSON.stringify(m, markNegativeZero));
  const header: Header = {
    schemaVersion: style.schemaVersion,
    stacks: stacks.table as unknown[],
    defaultModifiers: style.defaultModifiers,
    name: style.name,
    head: { id: style.head.id, version: style.head.version },
    hair: style.hair,
    densityDefault: style.density.default,
    params: params.table,
    densities: densities.table,
    ids: style.wisps.map((w) => w.id),
  };
  const out = new ByteWriter();
  const headerBytes = new TextEncoder().encode(JSON.stringify(header, markNegativeZero));
  out.varint(headerBytes.length);
  out.bytes(headerBytes);

  const owner = mapOwners(style, head);
  out.varint(style.wisps.length);
  style.wisps.forEach((wisp, w) => {
    const fromMap = owner[wisp.triangles[0]!] === w;
    out.varint(fromMap ? FROM_MAP : LISTED);
    if (!fromMap) out.varint(wisp.triangles.length);
    out.varint(wisp.triangles[0]!);
    if (!fromMap) writeIndexList(out, wisp.triangles, 1);
    writeKeyStrand(out, wisp, head);
    out.varint(params.index[w]!);
    out.varint(stacks.index[w]!);
  });
  writeOwnerMap(out, head, owner, mappedAnchors(style.wisps.map((w) => w.triangles[0]!), owner));

  const overrides = style.density.overrides;
  out.varint(overrides.length);
  writeIndexList(out, overrides.map((o) => o[0]), 0);
  for (const i of densities.index) out.varint(i);
  return out.finish();
}

function readHeader(input: ByteReader): Header {
  const length = input.count('the header length', MAX_HEADER_BYTES);
  let header: unknown;
  try {
    header = JSON.parse(new TextDecoder('utf-8', { fatal: true }).decode(input.bytes(length, 'the header')), restoreNegativeZero);
  } catch {
    throw new DecodeError('the header is not readable text');
  }
  const h = header as Partial<Header> | null;
  if (typeof h !== 'object' || h === null || Array.isArray(h)) throw new DecodeError('the header is not an object');
  const list = (value: unknown, what: string): unknown[] => {
    if (!Array.isArray(value) || value.length > LIMITS.wisps && what !== 'densities') throw new DecodeError(`the header's ${what} is not a list within limits`);
    return value;
  };
  list(h.params, 'params');
  list(h.ids, 'ids');
  if (!Array.isArray(h.densities) || h.densities.length > LIMITS.densityOverrides) throw new DecodeError("the header's densities are not a list within limits");
  return h as Header;
}

/**
 * Unpacks bytes made by packStyle into a raw document (run it through
 * migrateToCurrent and validateStyle before use). Throws DecodeError for
 * anything that cannot be read; never allocates more than the bytes justify.
 */
export function unpackStyle(bytes: Uint8Array, head: HeadMesh, layout: PackLayout = PACK_LAYOUT): Record<string, unknown> {
  const input = new ByteReader(bytes);
  const header = readHeader(input);
  const stacks = layout >= 2 ? header.stacks : [];
  if (layout >= 2 && (!Array.isArray(stacks) || stacks.length > LIMITS.wisps)) throw new DecodeError("the header's stacks are not a list within limits");
  const triangles = triangleCount(head);
  const wispCount = input.count('the number of wisps', LIMITS.wisps, 4);
  if (wispCount !== header.ids.length) throw new DecodeError(`the header names ${header.ids.length} wisps but the data holds ${wispCount}`);
  let totalTriangles = 0;
  const wisps: Array<{ id: unknown; triangles: number[]; keyStrand: Vec3[]; params: unknown; modifiers?: unknown }> = [];
  const mapped = new Uint8Array(wispCount);
  for (let w = 0; w < wispCount; w++) {
    const what = `wisp ${w + 1}`;
    const form = input.varint(`${what}'s form`);
    if (form !== FROM_MAP && form !== LISTED) throw new DecodeError(`${what} has an unknown form ${form}`);
    let count = 1;
    if (form === LISTED) {
      count = input.count(`${what}'s number of triangles`, LIMITS.trianglesPerWisp, 1);
      if (count < 1) throw new DecodeError(`${what} has no triangles`);
      totalTriangles += count;
      if (totalTriangles > LIMITS.totalWispTriangles) throw new DecodeError(`the wisps use more than ${LIMITS.totalWispTriangles} triangles in all`);
    }
    const anchor = input.varint(`${what}'s anchor`);
    if (anchor >= triangles) throw new DecodeError(`${what} is anchored on triangle ${anchor}, but the head has ${triangles}`);
    const list = form === LISTED ? [anchor, ...readIndexList(input, count - 1, triangles, `${what}'s triangles`)] : [anchor];
    if (form === FROM_MAP) mapped[w] = 1;
    const keyStrand = readKeyStrand(input, anchor, head, `${what}'s key strand`);
    const paramIndex = input.varint(`${what}'s parameters`);
    if (paramIndex >= header.params.length) throw new DecodeError(`${what} refers to parameters ${paramIndex}, which the header does not hold`);
    const wisp: (typeof wisps)[number] = { id: header.ids[w], triangles: list, keyStrand, params: header.params[paramIndex] };
    if (layout >= 2) {
      const stackIndex = input.varint(`${what}'s modifiers`);
      if (stackIndex >= stacks!.length) throw new DecodeError(`${what} refers to modifiers ${stackIndex}, which the header does not hold`);
      wisp.modifiers = stacks![stackIndex];
    }
    wisps.push(wisp);
  }
  const owner = readOwnerMap(input, head, wispCount, mappedAnchors(wisps.map((w, i) => (mapped[i] ? w.triangles[0]! : -1)), null));
  for (let w = 0; w < wispCount; w++) {
    if (mapped[w] && owner[wisps[w]!.triangles[0]!] !== w) throw new DecodeError(`wisp ${w + 1}'s anchor is not one of its triangles`);
  }
  for (let t = 0; t < owner.length; t++) {
    const w = owner[t]!;
    if (w < 0) continue;
    const wisp = wisps[w]!;
    if (!mapped[w]) throw new DecodeError(`triangle ${t} is mapped to wisp ${w + 1}, which lists its own triangles`);
    if (t !== wisp.triangles[0]) wisp.triangles.push(t);
  }
  const overrideCount = input.count('the number of density overrides', LIMITS.densityOverrides, 2);
  const overrideTriangles = readIndexList(input, overrideCount, triangles, 'the density overrides');
  const overrides = overrideTriangles.map((t) => {
    const i = input.varint('a density');
    if (i >= header.densities.length) throw new DecodeError(`a density override refers to density ${i}, which the header does not hold`);
    return [t, header.densities[i]];
  });
  if (input.remaining !== 0) throw new DecodeError(`${input.remaining} bytes are left over after the style`);
  const doc: Record<string, unknown> = {
    schemaVersion: header.schemaVersion,
    name: header.name,
    head: header.head,
    hair: header.hair,
    density: { default: header.densityDefault, overrides },
    wisps,
  };
  if (layout >= 2) doc['defaultModifiers'] = header.defaultModifiers;
  return doc;
}
