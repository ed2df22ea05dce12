import { Box2, DataTexture, FloatType, NearestFilter, RGBAFormat, Vector2, type WebGLRenderer } from 'three';
import type { Profile } from '../../model/modifiers';
import { RowRanges } from './RowRanges';

/** RGBA texels per profile: five knots (at, value), two to a texel, the last two floats unused. */
export const TAPER_TEXELS = 3;
/** Knots a row holds (the document's most); shorter profiles repeat their last knot. */
export const TAPER_KNOTS = 5;
/** The row of every strand without a taper of its own: the shader draws the style's default taper for it. */
export const DEFAULT_TAPER_ROW = 0;

const FLOATS = TAPER_TEXELS * 4;
const scratch = new Float32Array(FLOATS);

/** What `set` changed: nothing, the knots of the key's row, or which row the key has (its strands must say so). */
export type TaperChange = 'none' | 'knots' | 'row';

/**
 * Per-wisp width profiles (taper modifiers) on the GPU: one texture row of
 * knots per wisp that has one, row 0 for all that have none. The ribbon
 * shader evaluates a row's knots exactly as `profileAt` does (straight
 * between knots, flat beyond the ends), so what is drawn is the profile
 * itself rather than a sampling of it. A wisp keeps its row while its
 * profile changes, so an edit of the profile rewrites that row alone and
 * the strands' per-instance row numbers stay as they are.
 */
export class TaperTable<Key> {
  texture: DataTexture;
  private data: Float32Array;
  private capacity: number;
  private readonly rows = new Map<Key, number>();
  /** Rows given back, reused lowest first. */
  private free: number[] = [];
  private end = DEFAULT_TAPER_ROW + 1;
  private readonly dirty = new RowRanges();
  private fullUpload = true;
  private uploaded = 0;

  /** `tipFraction`: the default taper's width at the tip (row 0, for completeness: the shader draws it from its uniform). */
  constructor(tipFraction: number, rows = 16) {
    this.capacity = Math.max(2, rows);
    this.data = new Float32Array(this.capacity * FLOATS);
    pack(
      [
        [0, 1],
        [1, tipFraction],
      ],
      this.data.subarray(0, FLOATS),
    );
    this.texture = this.makeTexture();
  }

  /** The row `key` is drawn with: its own, or DEFAULT_TAPER_ROW. */
  rowOf(key: Key): number {
    return this.rows.get(key) ?? DEFAULT_TAPER_ROW;
  }

  /** Rows in use, the default's included. */
  get rowsInUse(): number {
    return this.rows.size + 1;
  }

  /** Rows the texture has. */
  get rowCount(): number {
    return this.capacity;
  }

  /** GPU bytes of the texture. */
  get bytes(): number {
    return this.data.byteLength;
  }

  /** The knots held in `row`, as [at, value] pairs (five: a short profile's last knot repeated). */
  knots(row: number): Array<[number, number]> {
    const out: Array<[number, number]> = [];
    for (let k = 0; k < TAPER_KNOTS; k++) out.push([this.data[row * FLOATS + 2 * k]!, this.data[row * FLOATS + 2 * k + 1]!]);
    return out;
  }

  /** Gives `key` this profile (null: the default taper again). */
  set(key: Key, profile: Profile | null): TaperChange {
    const row = this.rows.get(key);
    if (!profile) {
      if (row === undefined) return 'none';
      this.rows.delete(key);
      this.release(row);
      return 'row';
    }
    pack(profile, scratch);
    if (row !== undefined) {
      const at = row * FLOATS;
      let same = true;
      for (let i = 0; i < FLOATS && same; i++) same = this.data[at + i] === scratch[i];
      if (same) return 'none';
      this.data.set(scratch, at);
      this.dirty.add(row, row + 1);
      return 'knots';
    }
    const fresh = this.allocate();
    this.rows.set(key, fresh);
    this.data.set(scratch, fresh * FLOATS);
    this.dirty.add(fresh, fresh + 1);
    return 'row';
  }

  /** Uploads the whole texture next time (after a lost context). */
  restore(): void {
    this.fullUpload = true;
  }

  /** Sends what changed: the whole texture after it grew (or on first use), else only the rows written. */
  upload(renderer: WebGLRenderer): void {
    const dirty = this.dirty.take();
    if (this.fullUpload) {
      this.texture.needsUpdate = true;
      renderer.initTexture(this.texture);
      this.uploaded += this.data.byteLength;
      this.fullUpload = false;
      return;
    }
    for (const { from, to } of dirty) {
      const rows = this.data.subarray(from * FLOATS, to * FLOATS);
      const source = new DataTexture(rows, TAPER_TEXELS, to - from, RGBAFormat, FloatType);
      renderer.copyTextureToTexture(source, this.texture, new Box2(new Vector2(0, 0), new Vector2(TAPER_TEXELS, to - from)), new Vector2(0, from));
      this.uploaded += (to - from) * FLOATS * 4;
    }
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

  private allocate(): number {
    if (this.free.length > 0) return this.free.shift()!;
    if (this.end === this.capacity) {
      const data = new Float32Array(this.capacity * 2 * FLOATS);
      data.set(this.data);
      this.data = data;
      this.capacity *= 2;
      this.texture.dispose();
      this.texture = this.makeTexture();
      this.fullUpload = true;
    }
    return this.end++;
  }

  private release(row: number): void {
    this.free.push(row);
    this.free.sort((a, b) => a - b);
    // Free rows at the end shrink the used size.
    while (this.free.length > 0 && this.free[this.free.length - 1] === this.end - 1) {
      this.free.pop();
      this.end--;
    }
  }

  private makeTexture(): DataTexture {
    const texture = new DataTexture(this.data, TAPER_TEXELS, this.capacity, RGBAFormat, FloatType);
    texture.minFilter = NearestFilter;
    texture.magFilter = NearestFilter;
    texture.generateMipmaps = false;
    texture.internalFormat = 'RGBA32F';
    texture.name = 'strand tapers';
    return texture;
  }
}

/** A profile's knots into one row: (at, value) pairs, the last knot repeated up to TAPER_KNOTS. */
function pack(profile: Profile, out: Float32Array): void {
  out.fill(0);
  const n = Math.min(profile.length, TAPER_KNOTS);
  for (let k = 0; k < TAPER_KNOTS; k++) {
    const knot = profile[Math.min(k, n - 1)]!;
    out[2 * k] = knot[0];
    out[2 * k + 1] = knot[1];
  }
}
