import {
  BufferAttribute,
  BufferGeometry,
  GLSL3,
  Mesh,
  NearestFilter,
  OrthographicCamera,
  RawShaderMaterial,
  RedIntegerFormat,
  Scene,
  UnsignedIntType,
  Vector4,
  WebGLRenderTarget,
  type IUniform,
  type WebGLRenderer,
} from 'three';
import fullscreenVertex from '../../../shaders/post/fullscreen.vert?raw';
import framesFragment from '../../../shaders/strand_frames.frag?raw';
import { registerShaderChunks } from '../shaderChunks';
import { STRAND_TEXTURE_WIDTH } from './StrandTexture';

/** Bytes a point: one 32-bit word (hair_frame.glsl packs it). */
const BYTES_PER_POINT = 4;

/**
 * Per strand point, worked out once rather than for every ribbon vertex that
 * uses it: the unit tangent and the light reaching the point through the
 * hair (strand_frames.frag), in a half-float texture laid out like the
 * strand texture. Rows are recomputed where points were uploaded, and all
 * of them when the shadow maps change.
 */
export class StrandFrames {
  readonly material: RawShaderMaterial;
  private target: WebGLRenderTarget;
  private readonly scene = new Scene();
  private readonly camera = new OrthographicCamera(-1, 1, 1, -1, 0, 1);
  private readonly scissor = new Vector4();

  constructor(ribbonUniforms: Record<string, IUniform>) {
    registerShaderChunks();
    this.target = this.makeTarget(1);
    this.material = new RawShaderMaterial({
      glslVersion: GLSL3,
      vertexShader: fullscreenVertex,
      fragmentShader: framesFragment,
      defines: { HAIR_TEXTURE_WIDTH: STRAND_TEXTURE_WIDTH, HEAD_SHADOW_SHARP: 1 },
      uniforms: { uPoints: ribbonUniforms.uPoints!, uPointsPerStrand: ribbonUniforms.uPointsPerStrand! },
      depthTest: false,
      depthWrite: false,
    });
    const triangle = new BufferGeometry();
    triangle.setAttribute('position', new BufferAttribute(new Float32Array([-1, -1, 0, 3, -1, 0, -1, 3, 0]), 3));
    const quad = new Mesh(triangle, this.material);
    quad.frustumCulled = false;
    this.scene.add(quad);
  }

  /** The texture the ribbons read (replaced when the strand texture grows). */
  get texture() {
    return this.target.texture;
  }

  get bytes(): number {
    return this.target.width * this.target.height * BYTES_PER_POINT;
  }

  /** Follows the strand texture's row count; a new target holds nothing until `update` fills it. */
  resize(rows: number): void {
    if (this.target.height === rows) return;
    this.target.dispose();
    this.target = this.makeTarget(rows);
  }

  /** Recomputes the rows [from, to) (all rows by default). */
  update(renderer: WebGLRenderer, from = 0, to = this.target.height): void {
    if (to <= from) return;
    const previous = renderer.getRenderTarget();
    const autoClear = renderer.autoClear;
    renderer.autoClear = false;
    renderer.setRenderTarget(this.target);
    this.scissor.set(0, from, STRAND_TEXTURE_WIDTH, to - from);
    renderer.setScissor(this.scissor);
    renderer.setScissorTest(true);
    renderer.render(this.scene, this.camera);
    renderer.setScissorTest(false);
    renderer.setRenderTarget(previous);
    renderer.autoClear = autoClear;
  }

  dispose(): void {
    this.target.dispose();
    this.material.dispose();
  }

  private makeTarget(rows: number): WebGLRenderTarget {
    const target = new WebGLRenderTarget(STRAND_TEXTURE_WIDTH, rows, {
      type: UnsignedIntType,
      format: RedIntegerFormat,
      depthBuffer: false,
      minFilter: NearestFilter,
      magFilter: NearestFilter,
      generateMipmaps: false,
    });
    target.texture.internalFormat = 'R32UI';
    target.texture.name = 'strand frames';
    return target;
  }
}
