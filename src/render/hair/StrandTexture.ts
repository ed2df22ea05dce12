import { Box2, DataTexture, FloatType, NearestFilter, RGBFormat, Vector2, type WebGLRenderer } from 'three';
import { RowRanges, type RowRange } from './RowRanges';

/** Texels per row: within every WebGL2's MAX_TEXTURE_SIZE (8192 on SwiftShader). */
export const STRAND_TEXTURE_WIDTH = 4096;

/** What StrandTexture.upload hands copyTextureToTexture, piece by piece: its image is set to each piece's points. */
const piece = new DataTexture(null, 1, 1, RGBFormat, FloatType);
piece.unpackAlignment = 4;
const pieceRegion = new Box2(new Vector2(0, 0), new Vector2());
const piecePosition = new Vector2();

/**
 * Every strand point of the hair in one RGB32F texture (12 bytes a point),
 * strand after strand, pulled by the vertex shader by index: no vertex
 * attributes are duplicated per ribbon vertex. A CPU mirror keeps what was
 * written; only the points written are uploaded again.
 */
export class StrandTexture {
  texture: DataTexture;
  private data: Float32Array;
  private rows: number;
  /** The points written since the last upload (they go up, and their frames are worked out, point by point). */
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
    const written = this.written.take();
    if (this.fullUpload) {
      this.texture.needsUpdate = true;
      renderer.initTexture(this.texture);
      this.uploaded += this.data.byteLength;
      this.fullUpload = false;
      return [{ from: 0, to: this.capacity }];
    }
    // Each range as the part of its first row, its whole rows and the part
    // of its last: a wisp's preview strands are about a row of points,
    // which whole rows would send twice over.
    for (const { from, to } of written) {
      for (let at = from; at < to; ) {
        const row = Math.floor(at / STRAND_TEXTURE_WIDTH);
        const column = at - row * STRAND_TEXTURE_WIDTH;
        const whole = column === 0 ? Math.floor((to - at) / STRAND_TEXTURE_WIDTH) : 0;
        const width = whole > 0 ? STRAND_TEXTURE_WIDTH : Math.min(to, (row + 1) * STRAND_TEXTURE_WIDTH) - at;
        const rows = Math.max(1, whole);
        this.send(renderer, at, width, rows);
        at += width * rows;
      }
    }
    return written;
  }

  /** The `rows` × `width` points from point `from` (one row's part, or whole rows from a row's start). */
  private send(renderer: WebGLRenderer, from: number, width: number, rows: number): void {
    // A CPU-side view of just these points, uploaded with texSubImage2D by
    // copyTextureToTexture (the view itself is never a texture, so one
    // serves every piece): the call is handed these points' bytes, not the
    // whole mirror and an offset.
    piece.image = { data: this.data.subarray(from * 3, (from + width * rows) * 3), width, height: rows };
    pieceRegion.max.set(width, rows);
    const row = Math.floor(from / STRAND_TEXTURE_WIDTH);
    renderer.copyTextureToTexture(piece, this.texture, pieceRegion, piecePosition.set(from - row * STRAND_TEXTURE_WIDTH, row));
    this.uploaded += width * rows * 12;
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
