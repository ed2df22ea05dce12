import {
  ClampToEdgeWrapping,
  GLSL3,
  HalfFloatType,
  LinearFilter,
  RawShaderMaterial,
  RedFormat,
  WebGL3DRenderTarget,
  type Texture,
  type WebGLRenderer,
} from 'three';
import fullscreenVertex from '../../../shaders/post/fullscreen.vert?raw';
import volumeFragment from '../../../shaders/osm_volume.frag?raw';
import { FullscreenQuad } from '../post/FullscreenQuad';

/**
 * The 16 opacity layers as one half-float 3D texture, a layer a slice,
 * copied from the four targets the layers are rendered into (MRT writes
 * four layers a target, which no 3D texture can take in one pass).
 * Trilinear filtering of it is the paper's lookup, formula (1): bilinear
 * in the map, then the hat weights max(0, 1 - |z - z_i| / dz) between the
 * two layers either side of the depth, which is linear interpolation
 * between slices. So a strand point's light costs one texture sample, not
 * four: in software the per-point light of a brush dab's strands was most
 * of its GPU time. Built once per rebuild of the maps.
 */
export class OpacityVolume {
  private readonly target: WebGL3DRenderTarget;
  private readonly quad = new FullscreenQuad();
  private readonly material: RawShaderMaterial;

  constructor(size: number, readonly layers: number) {
    this.target = new WebGL3DRenderTarget(size, size, layers, {
      type: HalfFloatType,
      format: RedFormat,
      depthBuffer: false,
      minFilter: LinearFilter,
      magFilter: LinearFilter,
      generateMipmaps: false,
    });
    const texture = this.target.texture;
    texture.wrapS = texture.wrapT = texture.wrapR = ClampToEdgeWrapping;
    texture.name = 'opacity volume';
    this.material = new RawShaderMaterial({
      glslVersion: GLSL3,
      vertexShader: fullscreenVertex,
      fragmentShader: volumeFragment,
      uniforms: { uGroup: { value: null as Texture | null }, uChannel: { value: 0 } },
      depthTest: false,
      depthWrite: false,
    });
  }

  get texture(): Texture {
    return this.target.texture;
  }

  /** The render target, for read-back of a slice in tests (set it with the slice as its layer). */
  get renderTarget(): WebGL3DRenderTarget {
    return this.target;
  }

  /** Copies layer 4g + c of `groups` (group g's channel c) into slice 4g + c. Leaves the renderer's target to the caller. */
  fill(renderer: WebGLRenderer, groups: readonly Texture[]): void {
    for (let layer = 0; layer < this.layers; layer++) {
      this.material.uniforms.uGroup!.value = groups[layer >> 2]!;
      this.material.uniforms.uChannel!.value = layer & 3;
      this.quad.draw(renderer, this.material, this.target, null, layer);
    }
  }

  dispose(): void {
    this.target.dispose();
    this.material.dispose();
    this.quad.dispose();
  }
}
