import { Box2, DataTexture, FloatType, NearestFilter, RGBFormat, Vector2, type WebGLRenderer } from 'three';
import { RowRanges, type RowRange } from './RowRanges';

/** Texels per row: within every WebGL2's MAX_TEXTURE_SIZE (8192 on SwiftShader). */
export const STRAND_TEXTURE_WIDTH = 4096;

/**
 * Every strand point of the hair in one RGB32F texture (12 bytes a point),
 * strand after strand, pulled by the vertex shader by index: no vertex
 * attributes are duplicated per ribbon vertex. A CPU mirror keeps what was
 * written; only the rows a wisp touched are uploaded again.
 */
export class StrandTexture {
  texture: DataTexture;
  private data: Float32Array;
  private rows: number;
  private readonly dirty = new RowRanges();
  /** The points written since the last upload (their rows go up whole; their frames are worked out point by point). */
  private readonly written = new RowRanges();
  private fullUpload = true;
  /** Uploaded bytes since the last call to takeUploadedBytes(): tests check edits stay local. */
  private uploaded = 0;

  constructor(points = STRAND_TEXTURE_WIDTH) {
    this.rows = Math.max(1, Math.ceil(points / STRAND_TEXTURE_WIDTH));
    this.data = new Float32Array(this.rows * STRAND_TEXTURE_WIDTH * 3);
    this.texture = this.makeTexture();
  }

  /** Points the texture holds. */
  get capacity(): number {
    return this.rows * STRAND_TEXTURE_WIDTH;
  }

  /** GPU bytes of the texture. */
  get bytes(): number {
    return this.data.byteLength;
  }

  /** Makes room for `points` points (keeping what is there); a grown texture is uploaded whole. */
  reserve(points: number): void {
    if (points <= this.capacity) return;
    const rows = Math.ceil((points * 1.5) / STRAND_TEXTURE_WIDTH);
    const data = new Float32Array(rows * STRAND_TEXTURE_WIDTH * 3);
    data.set(this.data);
    this.data = data;
    this.rows = rows;
    this.texture.dispose();
    this.texture = this.makeTexture();
    this.fullUpload = true;
  }

  /** Uploads the whole texture next time (the GPU copy was lost with its context; the CPU mirror holds it all). */
  restore(): void {
    this.fullUpload = true;
  }

  /** Writes xyz points starting at point index `first`. */
  write(first: number, positions: Float32Array): void {
    this.data.set(positions, first * 3);
    const points = positions.length / 3;
    if (points === 0) return;
    this.written.add(first, first + points);
    this.dirty.add(Math.floor(first / STRAND_TEXTURE_WIDTH), Math.floor((first + points - 1) / STRAND_TEXTURE_WIDTH) + 1);
  }

  /** A copy of `count` points from point index `first` (from the CPU mirror). */
  read(first: number, count: number): Float32Array {
    return this.data.slice(first * 3, (first + count) * 3);
  }

  /** Rows the texture has. */
  get rowCount(): number {
    return this.rows;
  }

  /**
   * Sends what changed to the GPU: the whole texture after a resize, else
   * only the rows written, range by range. Returns the points that changed
   * (point indices [from, to)): all of them after a whole upload.
   */
  upload(renderer: WebGLRenderer): RowRange[] {
    const dirty = this.dirty.take();
    const written = this.written.take();
    if (this.fullUpload) {
      this.texture.needsUpdate = true;
      renderer.initTexture(this.texture);
      this.uploaded += this.data.byteLength;
      this.fullUpload = false;
      return [{ from: 0, to: this.capacity }];
    }
    if (dirty.length === 0) return dirty;
    for (const { from, to } of dirty) {
      // A CPU-side view of just these rows, uploaded with texSubImage2D by
      // copyTextureToTexture (the view itself is never a texture): the call
      // is handed these rows' bytes, not the whole mirror and an offset.
      const rows = this.data.subarray(from * STRAND_TEXTURE_WIDTH * 3, to * STRAND_TEXTURE_WIDTH * 3);
      const source = new DataTexture(rows, STRAND_TEXTURE_WIDTH, to - from, RGBFormat, FloatType);
      const region = new Box2(new Vector2(0, 0), new Vector2(STRAND_TEXTURE_WIDTH, to - from));
      renderer.copyTextureToTexture(source, this.texture, region, new Vector2(0, from));
      this.uploaded += (to - from) * STRAND_TEXTURE_WIDTH * 12;
    }
    return written;
  }

  /** Bytes uploaded since the last call. */
  takeUploadedBytes(): number {
    const bytes = this.uploaded;
    this.uploaded = 0;
    return bytes;
  }

  dispose(): void {
    this.texture.dispose();
  }

  private makeTexture(): DataTexture {
    const texture = new DataTexture(this.data, STRAND_TEXTURE_WIDTH, this.rows, RGBFormat, FloatType);
    texture.minFilter = NearestFilter;
    texture.magFilter = NearestFilter;
    texture.generateMipmaps = false;
    texture.unpackAlignment = 4;
    // three maps RGB + float to no sized format of its own; name it.
    texture.internalFormat = 'RGB32F';
    texture.name = 'strand points';
    return texture;
  }
}
