import type { HeadMesh } from '../geometry/head/HeadMesh';
import { OrderedRootField, rootId } from '../geometry/roots/orderedRootField';
import { rootCount, rootCounts, rootDither } from '../geometry/roots/rootCount';
import { rootFieldView, type RootField } from '../geometry/roots/rootField';
import { generateMembers } from '../geometry/strands/generateMembers';
import { prepareStack } from '../geometry/strands/modifiers/stack';
import { hash32, hashString } from '../geometry/random';
import { sampleKeyStrand, type KeyStrandSampling } from '../geometry/strands/sampleKeyStrand';
import type { DensityChanges } from './density';
import type { DensityMap, HairParams, Wisp, WispId } from './HairStyle';
import { anchorNormal } from './scalpAnchor';

/** One wisp's generated hair: `strandCount` strands of `pointsPerStrand` points, xyz each. */
export interface WispStrands {
  readonly wispId: WispId;
  readonly positions: Float32Array;
  readonly strandCount: number;
  readonly pointsPerStrand: number;
  /** The wisp's preview strands (isPreviewRoot): the first this many of its strands. */
  readonly previewCount: number;
  /** 'preview': only those strands were grown (strandCount = previewCount). */
  readonly part: WispPart;
}

/** Which of a wisp's strands to grow: all of them, or only the preview strands (drawn while something moves). */
export type WispPart = 'all' | 'preview';

/** Share of the strands drawn while the camera or an edit moves. */
export const PREVIEW_FRACTION = 0.25;

/**
 * Whether the root `id` (rootId) grows one of the preview strands: a hash
 * of its identity, so a strand stays in the preview whatever else changes
 * (the density of other triangles, the wisp's shape), and the preview is an
 * even thinning of every wisp.
 */
export function isPreviewRoot(id: number): boolean {
  return hash32(id, 0x70726576) / 4294967296 < PREVIEW_FRACTION;
}

const SQUARE_CM = 1e-4; // m²

/** One density value of the map (strands per cm²) times the density scale, per m²: the one formula every caller uses, so all agree to the bit. */
function perSquareMetre(density: number, densityScale: number): number {
  return (density * densityScale) / SQUARE_CM;
}

/** Strands per m² for every head triangle: the style's density map times its density scale; 0 off the scalp. */
export function densityPerSquareMetre(head: HeadMesh, density: DensityMap, densityScale: number): Float64Array {
  const perTriangle = new Float64Array(head.indices.length / 3);
  const base = perSquareMetre(density.default, densityScale);
  for (const t of head.scalpTriangles) perTriangle[t] = base;
  for (const [t, value] of density.overrides) perTriangle[t] = perSquareMetre(value, densityScale);
  return perTriangle;
}

/**
 * Of the triangles whose density changed, those whose root count changes
 * too (ascending): the wisps that own one of them must grow again; every
 * other wisp keeps its roots to the bit. Counts do not depend on the seed.
 */
export function recountedTriangles(head: HeadMesh, densityScale: number, changes: DensityChanges): Uint32Array {
  const areas = head.topology.areas;
  const out: number[] = [];
  for (let i = 0; i < changes.triangles.length; i++) {
    const t = changes.triangles[i]!;
    const u = rootDither(t);
    const before = rootCount(perSquareMetre(changes.before[i]!, densityScale), areas[t]!, u);
    const after = rootCount(perSquareMetre(changes.after[i]!, densityScale), areas[t]!, u);
    if (before !== after) out.push(t);
  }
  return Uint32Array.from(out);
}

/**
 * What the roots depend on. A new seed moves every root; a new density
 * scale recounts every triangle; a new density map recounts the triangles
 * whose density it changes (see applyDensity for doing just that).
 */
export interface RootSettings {
  readonly density: DensityMap;
  readonly densityScale: number;
  readonly seed: number;
}

/** New densities for some triangles (strands per cm², before the density scale, as in the map). */
export interface DensityEdit {
  readonly triangles: Uint32Array;
  readonly densities: Float64Array;
}

/**
 * Generates a style's hair, wisp by wisp, keeping what it can between calls:
 * the ordered root field (per head and seed: density edits only change how
 * many of a triangle's points it uses), each triangle's root count (per
 * density), and each key strand's sampling (per key strand object), so that
 * a control-point drag regenerates one wisp from one new sampling and a
 * density dab only the wisps under it. The same code runs in the worker
 * and, for tests and as a fallback, on the main thread.
 */
export class HairGenerator {
  private field: OrderedRootField | null = null;
  private densityScale = 1;
  /** Per triangle: strands per m², and the roots that makes (rootCount). */
  private density: Float64Array | null = null;
  private counts: Uint32Array | null = null;
  private readonly samplings = new WeakMap<readonly unknown[], { key: string; sampling: KeyStrandSampling }>();

  constructor(readonly head: HeadMesh) {}

  /**
   * Sets the density map, scale and seed: counts every triangle's roots
   * again (cheap); only a new seed throws the sampled field away (it is
   * sampled again, as far as needed, on first use).
   */
  setRootSettings(settings: RootSettings): void {
    if (this.field?.seed !== settings.seed) this.field = new OrderedRootField(this.head, settings.seed);
    this.densityScale = settings.densityScale;
    this.density = densityPerSquareMetre(this.head, settings.density, settings.densityScale);
    this.counts = rootCounts(this.head, this.density);
  }

  /**
   * Gives some triangles new densities (the density scale and seed stay);
   * returns those whose root count changed, ascending. Nothing is sampled
   * here: a wisp that needs more points than the field holds extends it
   * when it is generated.
   */
  applyDensity(edit: DensityEdit): Uint32Array {
    const { density, counts } = this.need();
    const { areas } = this.head.topology;
    const changed: number[] = [];
    for (let i = 0; i < edit.triangles.length; i++) {
      const t = edit.triangles[i]!;
      if (this.head.scalpMask[t] !== 1) continue; // nothing grows off the scalp
      density[t] = perSquareMetre(edit.densities[i]!, this.densityScale);
      const count = rootCount(density[t]!, areas[t]!, rootDither(t));
      if (count !== counts[t]) changed.push(t);
      counts[t] = count;
    }
    return Uint32Array.from(changed).sort();
  }

  /** The roots of every scalp triangle for the current settings (the field sampled as far as they need). */
  rootField(): RootField {
    const { field, density, counts } = this.need();
    field.cover(this.head.scalpTriangles, counts, density);
    return rootFieldView(field, counts.slice());
  }

  /**
   * The strands of one wisp, with the style's points per strand and seed:
   * the preview strands first (isPreviewRoot), then the others, each in root
   * order, so that the preview is one run at the start of the wisp's strands
   * and growing only it (`part` 'preview', while a stroke goes on and only
   * the preview is drawn) makes exactly those strands, to the bit.
   */
  generateWisp(wisp: Wisp, hair: Pick<HairParams, 'pointsPerStrand' | 'seed'>, part: WispPart = 'all'): WispStrands {
    const { field, density, counts } = this.need();
    field.cover(wisp.triangles, counts, density);
    const { start, positions: points } = field;
    const pointsPerStrand = hair.pointsPerStrand;
    let all = 0;
    for (const t of wisp.triangles) all += counts[t]!;
    // Each root's part, hashed once: the preview roots are listed first, then the others.
    const inPreview = new Uint8Array(all);
    let previewCount = 0;
    let r = 0;
    for (const t of wisp.triangles) {
      for (let j = 0; j < counts[t]!; j++, r++) {
        if (!isPreviewRoot(rootId(t, j))) continue;
        inPreview[r] = 1;
        previewCount++;
      }
    }
    const count = part === 'preview' ? previewCount : all;
    const rootPositions = new Float32Array(count * 3);
    const rootIds = new Uint32Array(count);
    let m = 0;
    const take = (wanted: number): void => {
      let k = 0;
      for (const t of wisp.triangles) {
        const first = start[t]!;
        for (let j = 0; j < counts[t]!; j++, k++) {
          if (inPreview[k] !== wanted) continue;
          const p = first + j;
          rootPositions[m * 3] = points[p * 3]!;
          rootPositions[m * 3 + 1] = points[p * 3 + 1]!;
          rootPositions[m * 3 + 2] = points[p * 3 + 2]!;
          rootIds[m] = rootId(t, j);
          m++;
        }
      }
    };
    take(1);
    if (part === 'all') take(0);
    const positions = new Float32Array(count * pointsPerStrand * 3);
    const sampling = this.keySampling(wisp, pointsPerStrand);
    // The wisp's own draws come from its id, so reordering or editing other wisps never changes them.
    const stack = wisp.modifiers.length > 0 ? prepareStack(wisp.modifiers, pointsPerStrand, hash32(hair.seed, hashString(wisp.id))) : null;
    generateMembers(sampling, rootPositions, rootIds, wisp.params, pointsPerStrand, hair.seed, this.head.distance, positions, stack);
    return { wispId: wisp.id, positions, strandCount: count, pointsPerStrand, previewCount, part };
  }

  private need(): { field: OrderedRootField; density: Float64Array; counts: Uint32Array } {
    if (!this.field || !this.density || !this.counts) throw new Error('HairGenerator: setRootSettings() first');
    return { field: this.field, density: this.density, counts: this.counts };
  }

  private keySampling(wisp: Wisp, pointsPerStrand: number): KeyStrandSampling {
    const key = `${pointsPerStrand}:${wisp.params.offsetGrowth}:${wisp.triangles[0]}`;
    const cached = this.samplings.get(wisp.keyStrand);
    if (cached && cached.key === key) return cached.sampling;
    const sampling = sampleKeyStrand(
      wisp.keyStrand,
      pointsPerStrand,
      wisp.params.offsetGrowth,
      anchorNormal(this.head, wisp.triangles[0]!),
      this.head.distance,
    );
    this.samplings.set(wisp.keyStrand, { key, sampling });
    return sampling;
  }
}
