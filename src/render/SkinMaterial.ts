import { GLSL3, RawShaderMaterial, type IUniform } from 'three';
import skinFragment from '../../shaders/skin.frag?raw';
import skinVertex from '../../shaders/skin.vert?raw';
import { registerShaderChunks } from './shaderChunks';

/** The head's plain skin, lit by the studio lights and shadowed by the hair (linear output). */
export class SkinMaterial extends RawShaderMaterial {
  constructor(shared: Record<string, IUniform>) {
    registerShaderChunks();
    super({
      glslVersion: GLSL3,
      vertexShader: skinVertex,
      fragmentShader: skinFragment,
      uniforms: { ...shared },
      vertexColors: true,
    });
    this.name = 'skin';
  }
}
