import type { HairStrands } from './writeHair';

/** What a style's generated hair looks like, for the arrays a `.hair` file can carry. */
export interface GeneratedHairLook {
  /** Strand width at the root, metres. */
  readonly strandWidth: number;
  /** Width at the tip as a share of the root's (the renderer's taper). */
  readonly tipFraction: number;
  /** Linear RGB, 0…1. */
  readonly colour: readonly [number, number, number];
}

/**
 * The generated strands of a style (each wisp's strands, `pointsPerStrand`
 * points each, metres) as `.hair` arrays: points, a thickness per point that
 * tapers root to tip as drawn, and the hair colour per point.
 */
export function generatedHairStrands(wisps: readonly Float32Array[], pointsPerStrand: number, look: GeneratedHairLook): HairStrands {
  const P = pointsPerStrand;
  let pointCount = 0;
  for (const positions of wisps) pointCount += positions.length / 3;
  const strandCount = pointCount / P;
  const points = new Float32Array(pointCount * 3);
  let o = 0;
  for (const positions of wisps) {
    points.set(positions, o);
    o += positions.length;
  }
  const firstPoint = new Uint32Array(strandCount + 1);
  for (let s = 0; s <= strandCount; s++) firstPoint[s] = s * P;
  const thickness = new Float32Array(pointCount);
  const colours = new Float32Array(pointCount * 3);
  for (let i = 0; i < pointCount; i++) {
    const along = P > 1 ? (i % P) / (P - 1) : 0;
    thickness[i] = look.strandWidth * (1 + (look.tipFraction - 1) * along);
    colours.set(look.colour, i * 3);
  }
  return { strandCount, firstPoint, points, thickness, colours };
}
