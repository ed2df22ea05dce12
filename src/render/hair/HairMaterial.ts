import { Color, GLSL3, RawShaderMaterial, Vector2, Vector3, type Texture } from 'three';
import hairFragment from '../../../shaders/hair.frag?raw';
import hairVertex from '../../../shaders/hair.vert?raw';
import { registerShaderChunks } from '../shaderChunks';
import { STRAND_TEXTURE_WIDTH } from './StrandTexture';

/** Ribbons narrower than this many pixels are drawn this wide, with their coverage scaled down. */
export const MIN_RIBBON_PIXELS = 1;

/** The hair's shading: Kajiya-Kay ribbons pulled from the strand texture. */
export class HairMaterial extends RawShaderMaterial {
  constructor(points: Texture) {
    registerShaderChunks();
    super({
      glslVersion: GLSL3,
      vertexShader: hairVertex,
      fragmentShader: hairFragment,
      defines: { HAIR_TEXTURE_WIDTH: STRAND_TEXTURE_WIDTH },
      uniforms: {
        uPoints: { value: points },
        uPointsPerStrand: { value: 24 },
        uRootWidth: { value: 8e-5 },
        uTipWidth: { value: 0.35 },
        uViewport: { value: new Vector2(1, 1) },
        uMinPixels: { value: MIN_RIBBON_PIXELS },
        uLightDirection: { value: new Vector3(0.4, 0.7, 0.6).normalize() },
        uLightColour: { value: new Color(1, 0.96, 0.9).multiplyScalar(2.2) },
        uAmbient: { value: new Color(0.22, 0.21, 0.2) },
        uHairColour: { value: new Color('#4b3221') },
      },
    });
    this.name = 'hair';
    // Coverage is alpha: blended over the head (whose depth hides hair
    // behind it), not written to depth, so faint strands never hide others.
    this.transparent = true;
    this.depthWrite = false;
  }

  setPoints(points: Texture): void {
    this.uniforms.uPoints!.value = points;
  }

  setPointsPerStrand(points: number): void {
    this.uniforms.uPointsPerStrand!.value = points;
  }

  setStrandWidth(metres: number): void {
    this.uniforms.uRootWidth!.value = metres;
  }

  setColour(colour: string): void {
    (this.uniforms.uHairColour!.value as Color).set(colour);
  }

  setViewport(width: number, height: number): void {
    (this.uniforms.uViewport!.value as Vector2).set(width, height);
  }

  setLight(direction: Vector3): void {
    (this.uniforms.uLightDirection!.value as Vector3).copy(direction).normalize();
  }
}
