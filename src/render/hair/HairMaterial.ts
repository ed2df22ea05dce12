import { Color, GLSL3, RawShaderMaterial, Vector2, type IUniform, type Texture } from 'three';
import hairFragment from '../../../shaders/hair.frag?raw';
import hairVertex from '../../../shaders/hair.vert?raw';
import { registerShaderChunks } from '../shaderChunks';
import type { StrandPrimitive } from './StrandGeometry';
import { STRAND_TEXTURE_WIDTH } from './StrandTexture';

/** Ribbons narrower than this many pixels are drawn this wide, with their coverage scaled down. */
export const MIN_RIBBON_PIXELS = 1;

/** Width at the tip as a share of the root's, for strands without a taper of their own. */
export const DEFAULT_TIP_FRACTION = 0.35;

/** The uniforms that place and size ribbons: shared by the hair and its shadow passes. */
export function ribbonUniforms(points: Texture, tapers: Texture): Record<string, IUniform> {
  return {
    uPoints: { value: points },
    uTapers: { value: tapers },
    uFrames: { value: null as Texture | null },
    uPointsPerStrand: { value: 24 },
    uRootWidth: { value: 8e-5 },
    uTipWidth: { value: DEFAULT_TIP_FRACTION },
    uMinPixels: { value: MIN_RIBBON_PIXELS },
  };
}

/** The hair's shading: Kajiya-Kay ribbons (or lines) pulled from the strand texture (linear output). */
export class HairMaterial extends RawShaderMaterial {
  constructor(ribbons: Record<string, IUniform>, shared: Record<string, IUniform> = {}, primitive: StrandPrimitive = 'ribbons') {
    registerShaderChunks();
    super({
      glslVersion: GLSL3,
      vertexShader: hairVertex,
      fragmentShader: hairFragment,
      defines: { HAIR_TEXTURE_WIDTH: STRAND_TEXTURE_WIDTH, HAIR_FRAMES: 1, ...(primitive === 'lines' ? { HAIR_LINES: 1 } : {}) },
      uniforms: {
        ...ribbons,
        ...shared,
        uViewport: { value: new Vector2(1, 1) },
        uCoverageScale: { value: 1 },
        uHairColour: { value: new Color('#4b3221') },
      },
    });
    this.name = 'hair';
    // Coverage is alpha: blended over the head (whose depth hides hair
    // behind it), not written to depth, so faint strands never hide others.
    this.transparent = true;
    this.depthWrite = false;
  }

  setPointsPerStrand(points: number): void {
    this.uniforms.uPointsPerStrand!.value = points;
  }

  setStrandWidth(metres: number): void {
    this.uniforms.uRootWidth!.value = metres;
  }

  /** Whether the colour changed. */
  setColour(colour: string): boolean {
    const value = this.uniforms.uHairColour!.value as Color;
    const before = value.getHex();
    value.set(colour);
    return value.getHex() !== before;
  }

  /** Multiplies every strand's coverage: a preview of a quarter of the strands draws each four times as dense. */
  setCoverageScale(scale: number): void {
    this.uniforms.uCoverageScale!.value = scale;
  }

  setViewport(width: number, height: number): void {
    (this.uniforms.uViewport!.value as Vector2).set(width, height);
  }
}
