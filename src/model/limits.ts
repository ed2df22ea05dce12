/**
 * What a style may hold. The validator enforces all of it where data enters
 * (file, link, autosave, paste) and the ops keep to it, so nothing downstream
 * (the generator, the GPU buffers) has to guard against absurd sizes.
 * Sizes are checked before anything is iterated or allocated.
 */
export const LIMITS = Object.freeze({
  /** Wisps in one style. */
  wisps: 2_000,
  /** Scalp triangles in one wisp (at least one: the anchor). */
  trianglesPerWisp: 30_000,
  /**
   * Triangles over all wisps. A valid style uses each triangle once, so this
   * only has to exceed any real head's scalp; it lets the validator refuse
   * 2,000 × 30,000 indices before reading them.
   */
  totalWispTriangles: 500_000,
  /** Control points per key strand. */
  minControlPoints: 2,
  maxControlPoints: 64,
  /** Points per generated strand. */
  minPointsPerStrand: 2,
  maxPointsPerStrand: 64,
  /** Expected strands over the whole style (what the GPU buffers are sized for). */
  totalStrands: 300_000,
  /** Characters (UTF-16 code units) in the style's name. */
  nameLength: 200,
  /** Characters in a head id. */
  headIdLength: 200,
  /** Characters in a wisp id (ids are [A-Za-z0-9_-]). */
  wispIdLength: 64,
  /** m, strand width at the root. */
  minStrandWidth: 1e-6,
  maxStrandWidth: 1e-3,
  /** m. */
  maxOffset: 0.05,
  maxOffsetGrowth: 20,
  maxLengthVariation: 0.95,
  /** Strands per cm², for the default and every override. */
  maxDensity: 1_000,
  /** Density overrides (at most one per triangle). */
  densityOverrides: 500_000,
  maxDensityScale: 4,
  /** m: |x|, |y|, |z| of every control point. */
  maxCoordinate: 2,
  /** m: consecutive control points at least this far apart, so the spline's knots are well defined. */
  minControlPointSpacing: 1e-4,
  /** m: how far the root may sit from its anchor triangle's centroid (float rounding through JSON). */
  rootTolerance: 1e-3,
});
