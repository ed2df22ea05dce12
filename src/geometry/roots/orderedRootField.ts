import type { HeadMesh } from '../head/HeadMesh';
import { hash32, Random } from '../random';
import { PointHashGrid } from './PointHashGrid';
import { rootCount, rootDithers } from './rootCount';

/**
 * Density levels are this far apart: 10 strands per cm² (in per m²). On the
 * mannequin a level adds at most one point to a triangle (0.05 cm² at most).
 * A density between two levels uses part of its top level, whose points
 * were placed into the gaps of the whole level below: with much coarser
 * levels more of those gaps would stay empty; with much finer ones the
 * passes over every triangle per level would start to cost.
 */
export const DENSITY_LEVEL_STEP = 1e5;

/**
 * No point closer to any earlier one than this fraction of its level's mean
 * spacing 1/√ρ_ℓ. Best-candidate sampling keeps typical neighbours near
 * 0.8–1.0 of the mean spacing; 0.3 leaves room for the packing along
 * triangle borders. At density d the roots come from levels up to
 * ρ_ℓ = ⌈d/Δ⌉·Δ ≥ d, so their spacing is at least 0.3/√ρ_ℓ.
 */
export const MIN_ROOT_DISTANCE_FACTOR = 0.3;
const CANDIDATES = 8;
const EXTRA_CANDIDATES = 48;

/**
 * The hash grid's cell, in units of the level's spacing (the query radius):
 * two spacings, so a query visits at most 2 × 2 × 2 cells; rebuilt when the
 * spacing has shrunk to a third of the cell, when cells get crowded. The
 * grid only makes queries fast: their answers do not depend on it.
 */
const GRID_CELL = 2;
const GRID_CELL_MAX = 3;

/** Levels sampled beyond the densest triangle asked for, at the least. */
const HEADROOM_LEVELS = 1;

/** Level ℓ's density ρ_ℓ = ℓ·Δ, strands per m². */
export function levelDensity(level: number): number {
  return level * DENSITY_LEVEL_STEP;
}

/** The lowest level whose density is at least `densityPerM2`. */
export function levelFor(densityPerM2: number): number {
  let level = Math.max(0, Math.ceil(densityPerM2 / DENSITY_LEVEL_STEP));
  while (levelDensity(level) < densityPerM2) level++;
  while (level > 0 && levelDensity(level - 1) >= densityPerM2) level--;
  return level;
}

/**
 * A root's stable name: its triangle and its index in the triangle's list,
 * whatever the density. It seeds the member strand's random draws, so a
 * strand stays the same while its triangle keeps its root. Unique while
 * t < 4,194,304 and index < 1,024 (the mannequin's largest scalp triangle
 * holds about 200 at the highest density a style may ask, 4,000/cm²);
 * beyond, two roots may share draws, which only makes two strands alike.
 */
export function rootId(t: number, index: number): number {
  return (Math.imul(t, 1024) + index) >>> 0;
}

/**
 * Every root the scalp could grow for one head and seed, whatever the
 * density map: per triangle an ordered list of points, of which the roots
 * at density d are the first n_t(d) (rootCount). A density edit changes how
 * many of its triangle's points are used, never another triangle's points.
 *
 * The lists are sampled in density levels ρ_ℓ = ℓ·Δ: at level ℓ each scalp
 * triangle, in index order, places points until it holds n_t(ρ_ℓ); more
 * than one point per triangle per level goes in rounds (every short
 * triangle's next point, then again), so no triangle fills up while its
 * neighbours are empty. Each point is Mitchell's best candidate against
 * every point placed so far on any triangle (blue noise across triangle
 * and wisp borders), its candidates drawn from hash(seed, t, index), its
 * query radius and minimum distance those of ρ_ℓ. Level ℓ depends only on
 * the levels below it and the points placed before it in its own level, so
 * the field is built only as far as the densest triangle asks, and
 * extending it later leaves every existing point as it was.
 */
export class OrderedRootField {
  private readonly dithers: Float64Array;
  private readonly have: Uint32Array;
  private levelCount = 0;
  private total = 0;
  /** In placement order: xyz (as placed, for the grid), unit normals, triangle. */
  private placed = new Float64Array(0);
  private placedNormals = new Float32Array(0);
  private placedTriangle = new Uint32Array(0);
  private grid: PointHashGrid | null = null;
  private gridCell = Infinity;
  private readonly random = new Random(0);
  private lists: { start: Uint32Array; positions: Float32Array; normals: Float32Array };

  constructor(
    readonly head: HeadMesh,
    readonly seed: number,
  ) {
    const triangleCount = head.indices.length / 3;
    this.dithers = rootDithers(triangleCount);
    this.have = new Uint32Array(triangleCount);
    this.lists = { start: new Uint32Array(triangleCount + 1), positions: new Float32Array(0), normals: new Float32Array(0) };
  }

  /** Levels sampled so far: the field serves any density up to levelDensity(levels). */
  get levels(): number {
    return this.levelCount;
  }

  /** Points held over all triangles. */
  get size(): number {
    return this.total;
  }

  /**
   * Triangle t's points are [start[t], start[t + 1]) of positions and
   * normals (xyz each), in order. Replaced, never changed, by an extension.
   */
  get start(): Uint32Array {
    return this.lists.start;
  }

  get positions(): Float32Array {
    return this.lists.positions;
  }

  get normals(): Float32Array {
    return this.lists.normals;
  }

  /**
   * Makes sure each listed triangle holds `counts[t]` points, extending the
   * field if one asks for more than it holds: to the level of the densest
   * such triangle (`densityPerM2[t]`, from which counts[t] was computed with
   * rootCount and rootDither) plus an eighth more levels, at least one
   * (headroom: a dab a little above the densest so far finds its points
   * there, for about an eighth more sampling). Returns whether it extended.
   */
  cover(triangles: ArrayLike<number>, counts: ArrayLike<number>, densityPerM2: ArrayLike<number>): boolean {
    const start = this.lists.start;
    let need = 0;
    for (let i = 0; i < triangles.length; i++) {
      const t = triangles[i]!;
      if (counts[t]! > start[t + 1]! - start[t]!) need = Math.max(need, densityPerM2[t]!);
    }
    if (need === 0) return false;
    const level = levelFor(need);
    this.extendTo(level + Math.max(HEADROOM_LEVELS, Math.ceil(level / 8)));
    return true;
  }

  /** Samples levels up to `level` (nothing if it has them already). */
  extendTo(level: number): void {
    if (level <= this.levelCount) return;
    const { head } = this;
    const areas = head.topology.areas;
    let total = 0;
    for (const t of head.scalpTriangles) total += Math.max(this.have[t]!, rootCount(levelDensity(level), areas[t]!, this.dithers[t]!));
    this.reserve(total);
    for (let l = this.levelCount + 1; l <= level; l++) this.sampleLevel(l);
    this.levelCount = level;
    this.lists = this.group();
    // The next extension needs more room, and so a new grid, anyway.
    this.grid = null;
  }

  private sampleLevel(level: number): void {
    const { head, have, dithers } = this;
    const areas = head.topology.areas;
    const density = levelDensity(level);
    const spacing = 1 / Math.sqrt(density);
    if (!this.grid || this.gridCell > GRID_CELL_MAX * spacing) this.rebuildGrid(GRID_CELL * spacing);
    const minDistance = MIN_ROOT_DISTANCE_FACTOR * spacing;
    let short: number[] = [];
    for (const t of head.scalpTriangles) {
      const want = rootCount(density, areas[t]!, dithers[t]!);
      if (have[t]! >= want) continue;
      this.place(t, spacing, minDistance);
      if (have[t]! < want) short.push(t);
    }
    // Triangles that take more than one point this level (large ones), one round at a time.
    while (short.length > 0) {
      const next: number[] = [];
      for (const t of short) {
        this.place(t, spacing, minDistance);
        if (have[t]! < rootCount(density, areas[t]!, dithers[t]!)) next.push(t);
      }
      short = next;
    }
  }

  /**
   * Places triangle t's next point: of its candidates, the one farthest from
   * every point so far (distances capped at `cap`: beyond it all are alike,
   * and the first wins). Compared as squared distances, so a candidate can
   * be dropped as soon as one point is nearer than the best so far.
   */
  private place(t: number, cap: number, minDistance: number): void {
    const { positions: vertices, normals: vertexNormals, indices } = this.head;
    const grid = this.grid!;
    const random = this.random;
    const index = this.have[t]!;
    const a = indices[t * 3]! * 3;
    const b = indices[t * 3 + 1]! * 3;
    const c = indices[t * 3 + 2]! * 3;
    const cap2 = cap * cap;
    const min2 = minDistance * minDistance;
    random.reseed(hash32(this.seed, t, index));
    let bestScore = -1;
    let bx = 0;
    let by = 0;
    let bz = 0;
    let bu = 0;
    let bv = 0;
    for (let k = 0; k < CANDIDATES + EXTRA_CANDIDATES; k++) {
      // Uniform point in the triangle from two uniforms (square-root warp).
      const r1 = Math.sqrt(random.next());
      const r2 = random.next();
      const u = r1 * (1 - r2);
      const v = r1 * r2;
      const w = 1 - u - v;
      const x = w * vertices[a]! + u * vertices[b]! + v * vertices[c]!;
      const y = w * vertices[a + 1]! + u * vertices[b + 1]! + v * vertices[c + 1]!;
      const z = w * vertices[a + 2]! + u * vertices[b + 2]! + v * vertices[c + 2]!;
      const score = grid.nearestSquared(x, y, z, cap2, bestScore);
      if (score > bestScore) {
        bestScore = score;
        bx = x;
        by = y;
        bz = z;
        bu = u;
        bv = v;
      }
      // The usual eight candidates; more only while none keeps its distance.
      if (k >= CANDIDATES - 1 && bestScore >= min2) break;
    }
    grid.add(bx, by, bz);
    const n = this.total++;
    this.placed[n * 3] = bx;
    this.placed[n * 3 + 1] = by;
    this.placed[n * 3 + 2] = bz;
    this.placedTriangle[n] = t;
    this.have[t] = index + 1;
    // The scalp normal: the triangle's vertex normals, interpolated.
    const bw = 1 - bu - bv;
    const nx = bw * vertexNormals[a]! + bu * vertexNormals[b]! + bv * vertexNormals[c]!;
    const ny = bw * vertexNormals[a + 1]! + bu * vertexNormals[b + 1]! + bv * vertexNormals[c + 1]!;
    const nz = bw * vertexNormals[a + 2]! + bu * vertexNormals[b + 2]! + bv * vertexNormals[c + 2]!;
    const length = Math.hypot(nx, ny, nz) || 1;
    this.placedNormals[n * 3] = nx / length;
    this.placedNormals[n * 3 + 1] = ny / length;
    this.placedNormals[n * 3 + 2] = nz / length;
  }

  /** Room for `capacity` points in placement order (the grid is rebuilt to match). */
  private reserve(capacity: number): void {
    if (capacity <= this.placedTriangle.length) return;
    const placed = new Float64Array(capacity * 3);
    placed.set(this.placed.subarray(0, this.total * 3));
    const normals = new Float32Array(capacity * 3);
    normals.set(this.placedNormals.subarray(0, this.total * 3));
    const triangles = new Uint32Array(capacity);
    triangles.set(this.placedTriangle.subarray(0, this.total));
    this.placed = placed;
    this.placedNormals = normals;
    this.placedTriangle = triangles;
    this.grid = null;
  }

  private rebuildGrid(cell: number): void {
    const grid = new PointHashGrid(cell, Math.max(this.placedTriangle.length, 1));
    for (let i = 0; i < this.total; i++) grid.add(this.placed[i * 3]!, this.placed[i * 3 + 1]!, this.placed[i * 3 + 2]!);
    this.grid = grid;
    this.gridCell = cell;
  }

  /** Groups the points by triangle, each triangle's in placement (= index) order. */
  private group(): { start: Uint32Array; positions: Float32Array; normals: Float32Array } {
    const triangleCount = this.have.length;
    const start = new Uint32Array(triangleCount + 1);
    for (let t = 0; t < triangleCount; t++) start[t + 1] = start[t]! + this.have[t]!;
    const fill = start.slice(0, triangleCount);
    const positions = new Float32Array(this.total * 3);
    const normals = new Float32Array(this.total * 3);
    for (let i = 0; i < this.total; i++) {
      const slot = fill[this.placedTriangle[i]!]!++;
      for (let k = 0; k < 3; k++) {
        positions[slot * 3 + k] = this.placed[i * 3 + k]!;
        normals[slot * 3 + k] = this.placedNormals[i * 3 + k]!;
      }
    }
    return { start, positions, normals };
  }
}
