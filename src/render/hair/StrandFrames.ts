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
import fullscreenVertex from '../../../shaders/post/fullscreen.vert?raw';
import framesFragment from '../../../shaders/strand_frames.frag?raw';
import { registerShaderChunks } from '../shaderChunks';
import type { RowRange } from './RowRanges';
import { STRAND_TEXTURE_WIDTH } from './StrandTexture';

/** Bytes a point: one 32-bit word (hair_frame.glsl packs it). */
const BYTES_PER_POINT = 4;
/** Clip-space x of a band's far corner (see setBands): a power of two, exact in float32. */
const FAR = 2 ** 20;

/**
 * Per strand point, worked out once rather than for every ribbon vertex that
 * uses it: the unit tangent and the light reaching the point through the
 * hair (strand_frames.frag), in a half-float texture laid out like the
 * strand texture. Rows are recomputed where points were uploaded, and all
 * of them when the shadow maps change: every range of rows in one pass, as
 * a band of one triangle each (a pass over a render target costs about as
 * much in software as some ten rows of frames, and a scissored full-screen
 * triangle pays for all the target's rows: a dab's eight wisps, eight
 * ranges apart, took 50 ms so, 20 this way).
 */
export class StrandFrames {
  readonly material: RawShaderMaterial;
  private target: WebGLRenderTarget;
  private readonly scene = new Scene();
  private readonly camera = new OrthographicCamera(-1, 1, 1, -1, 0, 1);
  private readonly bands: BufferGeometry;
  /** Room for this many ranges' bands (grown when a pass needs more). */
  private bandCorners = new Float32Array(64 * 9);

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

  get bytes(): number {
    return this.target.width * this.target.height * BYTES_PER_POINT;
  }

  /** Follows the strand texture's row count; a new target holds nothing until `update` fills it. */
  resize(rows: number): void {
    if (this.target.height === rows) return;
    this.target.dispose();
    this.target = this.makeTarget(rows);
  }

  /** Recomputes the rows of `ranges` (all rows by default), in one pass. */
  update(renderer: WebGLRenderer, ranges: readonly RowRange[] = [{ from: 0, to: this.target.height }]): void {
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

  /**
   * Writes one triangle over each range's rows (clip space); returns the
   * vertices to draw. Each is a sliver: its bottom edge runs along the
   * band's first row, its top from the band's last row at the left edge
   * to a point far off to the right, so the clipped part (x ≤ 1) is the
   * band, its top edge off by under a hundredth of a pixel over the 4096
   * texels. Not two triangles: in software their shared diagonal crosses
   * some two thousand 2x2 pixel quads, each shaded once for either side,
   * about two rows of frames more per band (ten bands of four rows took
   * 32 ms so in SwiftShader, 26 as slivers: as much as one band of forty).
   */
  private setBands(ranges: readonly RowRange[]): number {
    const rows = this.target.height;
    if (this.bandCorners.length < ranges.length * 9) {
      this.bandCorners = new Float32Array(ranges.length * 9 * 2);
      this.bands.setAttribute('position', new BufferAttribute(this.bandCorners, 3));
    }
    const corners = this.bandCorners;
    let v = 0;
    for (const { from, to } of ranges) {
      const lo = Math.max(0, from);
      const hi = Math.min(rows, to);
      if (hi <= lo) continue;
      const y0 = (lo / rows) * 2 - 1;
      const y1 = (hi / rows) * 2 - 1;
      // (-1,y0) (FAR,y0) (-1,y1); z stays 0.
      const o = v * 3;
      corners[o] = -1;
      corners[o + 1] = y0;
      corners[o + 3] = FAR;
      corners[o + 4] = y0;
      corners[o + 6] = -1;
      corners[o + 7] = y1;
      v += 3;
    }
    this.bands.setDrawRange(0, v);
    this.bands.attributes.position!.needsUpdate = true;
    return v;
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
