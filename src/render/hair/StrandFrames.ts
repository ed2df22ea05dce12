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
  WebGLRenderTarget,
  type IUniform,
  type WebGLRenderer,
} from 'three';
import framesFragment from '../../../shaders/strand_frames.frag?raw';
import framesVertex from '../../../shaders/strand_frames.vert?raw';
import { registerShaderChunks } from '../shaderChunks';
import { frameSlivers } from './frameSlivers';
import type { RowRange } from './RowRanges';
import { STRAND_TEXTURE_WIDTH } from './StrandTexture';

/** Bytes a point: one 32-bit word (hair_frame.glsl packs it). */
const BYTES_PER_POINT = 4;

/**
 * Per strand point, worked out once rather than for every ribbon vertex that
 * uses it: the unit tangent and the light reaching the point through the
 * hair (strand_frames.frag), in a 32-bit texture, pairs of points one
 * above the other (hair_frame_texel). The points uploaded are recomputed,
 * and all of them when the shadow maps change: every range of points in one
 * pass, as slivers over exactly its texels (frameSlivers). A pass over a
 * render target costs about as much in software as some ten rows of
 * frames, and a scissored full-screen triangle pays for all the target's
 * rows: a dab's eight wisps, eight ranges apart, took 50 ms so, 20 as bands
 * of whole rows; in pairs, ten runs of a row's length take 3 ms, not 5.
 */
export class StrandFrames {
  readonly material: RawShaderMaterial;
  private target: WebGLRenderTarget;
  private readonly scene = new Scene();
  private readonly camera = new OrthographicCamera(-1, 1, 1, -1, 0, 1);
  private readonly bands: BufferGeometry;
  /** Room for this many ranges' slivers, three a range at most (grown when a pass needs more). */
  private bandCorners = new Float32Array(64 * 27);

  constructor(ribbonUniforms: Record<string, IUniform>) {
    registerShaderChunks();
    this.target = this.makeTarget(2);
    this.material = new RawShaderMaterial({
      glslVersion: GLSL3,
      vertexShader: framesVertex,
      fragmentShader: framesFragment,
      defines: { HAIR_TEXTURE_WIDTH: STRAND_TEXTURE_WIDTH, HEAD_SHADOW_SHARP: 1 },
      uniforms: { uPoints: ribbonUniforms.uPoints!, uPointsPerStrand: ribbonUniforms.uPointsPerStrand! },
      depthTest: false,
      depthWrite: false,
    });
    this.bands = new BufferGeometry();
    this.bands.setAttribute('position', new BufferAttribute(this.bandCorners, 3));
    const bands = new Mesh(this.bands, this.material);
    bands.frustumCulled = false;
    this.scene.add(bands);
  }

  /** The texture the ribbons read (replaced when the strand texture grows). */
  get texture() {
    return this.target.texture;
  }

  /** The render target the frames are worked out into (read back in tests). */
  get renderTarget(): WebGLRenderTarget {
    return this.target;
  }

  get bytes(): number {
    return this.target.width * this.target.height * BYTES_PER_POINT;
  }

  /** Follows the strand texture's row count (the frames of its points take as many rows, rounded up to whole bands); a new target holds nothing until `update` fills it. */
  resize(rows: number): void {
    const height = 2 * Math.ceil(rows / 2);
    if (this.target.height === height) return;
    this.target.dispose();
    this.target = this.makeTarget(height);
  }

  /** Recomputes the points of `ranges` (point indices; all of them by default), in one pass. */
  update(renderer: WebGLRenderer, ranges: readonly RowRange[] = [{ from: 0, to: this.target.height * STRAND_TEXTURE_WIDTH }]): void {
    const vertices = this.setBands(ranges);
    if (vertices === 0) return;
    const previous = renderer.getRenderTarget();
    const autoClear = renderer.autoClear;
    renderer.autoClear = false;
    renderer.setRenderTarget(this.target);
    renderer.render(this.scene, this.camera);
    renderer.setRenderTarget(previous);
    renderer.autoClear = autoClear;
  }

  dispose(): void {
    this.target.dispose();
    this.bands.dispose();
    this.material.dispose();
  }

  /** Writes the slivers over the ranges' texels; returns the vertices to draw. */
  private setBands(ranges: readonly RowRange[]): number {
    if (this.bandCorners.length < ranges.length * 27) {
      this.bandCorners = new Float32Array(ranges.length * 27 * 2);
      this.bands.setAttribute('position', new BufferAttribute(this.bandCorners, 3));
    }
    const vertices = frameSlivers(ranges, STRAND_TEXTURE_WIDTH, this.target.height, this.bandCorners);
    this.bands.setDrawRange(0, vertices);
    this.bands.attributes.position!.needsUpdate = true;
    return vertices;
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
