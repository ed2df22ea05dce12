import type { HeadMesh } from '../geometry/head/HeadMesh';
import { sampleRootField, type RootField } from '../geometry/roots/rootField';
import { generateMembers } from '../geometry/strands/generateMembers';
import { sampleKeyStrand, type KeyStrandSampling } from '../geometry/strands/sampleKeyStrand';
import type { DensityMap, HairParams, Wisp, WispId } from './HairStyle';
import { anchorNormal } from './scalpAnchor';

/** One wisp's generated hair: `strandCount` strands of `pointsPerStrand` points, xyz each. */
export interface WispStrands {
  readonly wispId: WispId;
  readonly positions: Float32Array;
  readonly strandCount: number;
  readonly pointsPerStrand: number;
}

const SQUARE_CM = 1e-4; // m²

/** Strands per m² for every head triangle: the style's density map times its density scale; 0 off the scalp. */
export function densityPerSquareMetre(head: HeadMesh, density: DensityMap, densityScale: number): Float64Array {
  const perTriangle = new Float64Array(head.indices.length / 3);
  const base = (density.default * densityScale) / SQUARE_CM;
  for (const t of head.scalpTriangles) perTriangle[t] = base;
  for (const [t, value] of density.overrides) perTriangle[t] = (value * densityScale) / SQUARE_CM;
  return perTriangle;
}

/**
 * Generates a style's hair, wisp by wisp, keeping what it can between calls:
 * the root field (per root settings) and each key strand's sampling
 * (per key strand object), so that a control-point drag regenerates one wisp
 * from one new sampling and nothing else. The same code runs in the worker
 * and, for tests and as a fallback, on the main thread.
 */
/** What the root field depends on: change any of it and every wisp's roots are resampled. */
export interface RootSettings {
  readonly density: DensityMap;
  readonly densityScale: number;
  readonly seed: number;
}

export class HairGenerator {
  private roots: RootField | null = null;
  private settings: RootSettings | null = null;
  private readonly samplings = new WeakMap<readonly unknown[], { key: string; sampling: KeyStrandSampling }>();

  constructor(readonly head: HeadMesh) {}

  /** Sets the density map and seed the roots are sampled from (resampled lazily). */
  setRootSettings(settings: RootSettings): void {
    this.settings = settings;
    this.roots = null;
  }

  /** The root field for the current settings (sampled on first use, then cached). */
  rootField(): RootField {
    if (!this.settings) throw new Error('HairGenerator: setRootSettings() first');
    this.roots ??= sampleRootField(
      this.head,
      densityPerSquareMetre(this.head, this.settings.density, this.settings.densityScale),
      this.settings.seed,
    );
    return this.roots;
  }

  /** The strands of one wisp, with the style's points per strand and seed. */
  generateWisp(wisp: Wisp, hair: Pick<HairParams, 'pointsPerStrand' | 'seed'>): WispStrands {
    const roots = this.rootField();
    const pointsPerStrand = hair.pointsPerStrand;
    let count = 0;
    for (const t of wisp.triangles) count += roots.start[t + 1]! - roots.start[t]!;
    const rootPositions = new Float32Array(count * 3);
    const rootIds = new Uint32Array(count);
    let m = 0;
    for (const t of wisp.triangles) {
      for (let r = roots.start[t]!; r < roots.start[t + 1]!; r++) {
        rootPositions[m * 3] = roots.positions[r * 3]!;
        rootPositions[m * 3 + 1] = roots.positions[r * 3 + 1]!;
        rootPositions[m * 3 + 2] = roots.positions[r * 3 + 2]!;
        rootIds[m] = r;
        m++;
      }
    }
    const positions = new Float32Array(count * pointsPerStrand * 3);
    const sampling = this.keySampling(wisp, pointsPerStrand);
    generateMembers(sampling, rootPositions, rootIds, wisp.params, pointsPerStrand, hair.seed, this.head.distance, positions);
    return { wispId: wisp.id, positions, strandCount: count, pointsPerStrand };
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
