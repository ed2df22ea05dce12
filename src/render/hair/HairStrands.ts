import { Box3, LineSegments, Mesh, type IUniform, type WebGLRenderer } from 'three';
import { PREVIEW_FRACTION, type WispPart } from '../../model/HairGenerator';
import type { WispId } from '../../model/HairStyle';
import type { Profile } from '../../model/modifiers';
import { DEFAULT_TIP_FRACTION, HairMaterial, ribbonUniforms } from './HairMaterial';
import { StrandFrames } from './StrandFrames';
import { StrandGeometry, type StrandPrimitive } from './StrandGeometry';
import { StrandInstances } from './StrandInstances';
import { StrandSlots } from './StrandSlots';
import { StrandTexture } from './StrandTexture';
import { TaperTable } from './TaperTable';

export { PREVIEW_FRACTION };

/** One wisp's strands to draw: xyz per point, `strandCount` strands of `pointsPerStrand` points. */
export interface WispStrandData {
  readonly positions: Float32Array;
  readonly strandCount: number;
  readonly pointsPerStrand: number;
  /** The preview strands lead: this many (grown wisps); absent, a hashed share of the slots is the preview (imported strands). */
  readonly previewCount?: number;
  /** 'preview': the positions are the leading preview strands only, the rest stay as they are. */
  readonly part?: WispPart;
}

/**
 * The hair on the GPU: every wisp's strands in one strand texture (a run of
 * slots per wisp) with a texture of per-point tangents and light beside it,
 * drawn as instanced ribbons (or, when every strand is under a pixel wide,
 * 1-pixel lines) in one draw call. A new wisp result rewrites that wisp's
 * texture rows and nothing else. A wisp with a taper of its own is drawn
 * with it (a row of the taper table, named per strand beside its slot).
 */
export class HairStrands {
  readonly mesh: Mesh<StrandGeometry, HairMaterial>;
  /** A stable subset of the strands, drawn instead of all of them while something moves. */
  readonly previewMesh: Mesh<StrandGeometry, HairMaterial>;
  /** The same strands as 1-pixel lines, shaded alike (see StrandPrimitive). */
  readonly lines: LineSegments<StrandGeometry, HairMaterial>;
  readonly previewLines: LineSegments<StrandGeometry, HairMaterial>;
  private primitiveShown: StrandPrimitive = 'ribbons';
  private readonly slots = new StrandSlots<WispId>();
  private readonly texture = new StrandTexture();
  /** Tangents and light per point, derived from the strand texture. */
  readonly frames: StrandFrames;
  private readonly tapers = new TaperTable<WispId>(DEFAULT_TIP_FRACTION);
  private pointsPerStrand = 0;
  private readonly instances = new StrandInstances<WispId>();
  private slotListDirty = false;
  /** Wisps whose taper row changed since the instance lists were last written. */
  private readonly retagged = new Set<WispId>();
  private readonly wispBounds = new Map<WispId, Box3>();
  /** Per grown wisp, how many of its strands lead as its preview. */
  private readonly leading = new Map<WispId, number>();
  private boundsCache: Box3 | null = null;
  private changes = 0;
  /** Shared by the hair material and the shadow passes: where ribbons are and how wide. */
  readonly ribbonUniforms: Record<string, IUniform>;

  constructor(shared: Record<string, IUniform> = {}) {
    this.ribbonUniforms = ribbonUniforms(this.texture.texture, this.tapers.texture);
    this.frames = new StrandFrames(this.ribbonUniforms);
    this.mesh = new Mesh(new StrandGeometry(2), new HairMaterial(this.ribbonUniforms, shared));
    this.mesh.name = 'hair';
    this.mesh.frustumCulled = false;
    this.previewMesh = new Mesh(new StrandGeometry(2), this.mesh.material);
    this.previewMesh.name = 'hair preview';
    this.previewMesh.frustumCulled = false;
    this.previewMesh.visible = false;
    // The line material shares the ribbon material's uniforms: one set of settings for both.
    const lineMaterial = new HairMaterial(this.ribbonUniforms, shared, 'lines');
    lineMaterial.uniforms = this.mesh.material.uniforms;
    this.lines = new LineSegments(new StrandGeometry(2, 'lines'), lineMaterial);
    this.previewLines = new LineSegments(new StrandGeometry(2, 'lines'), lineMaterial);
    for (const object of [this.lines, this.previewLines]) {
      object.name = object === this.lines ? 'hair lines' : 'hair preview lines';
      object.frustumCulled = false;
      object.visible = false;
    }
    this.objects = [this.mesh, this.previewMesh, this.lines, this.previewLines];
    this.materials = [this.mesh.material, lineMaterial];
  }

  /** The scene objects that draw the hair (one of them is shown at a time). */
  readonly objects: readonly (Mesh<StrandGeometry, HairMaterial> | LineSegments<StrandGeometry, HairMaterial>)[];

  /** Both hair materials (ribbons, lines): render settings that change defines go to each. */
  readonly materials: readonly HairMaterial[];

  /** Ribbons, or lines where every strand is under a pixel wide (see StudioScene). */
  get primitive(): StrandPrimitive {
    return this.primitiveShown;
  }

  set primitive(primitive: StrandPrimitive) {
    if (primitive !== this.primitiveShown) this.lookChanges++;
    this.primitiveShown = primitive;
    this.visible = this.shown;
  }

  /** Draws PREVIEW_FRACTION of the strands (their coverage raised to keep the look), or all of them. */
  setPreview(on: boolean): void {
    if (on === this.drawFull) this.lookChanges++;
    this.drawFull = !on;
    this.mesh.material.setCoverageScale(on ? 1 / PREVIEW_FRACTION : 1);
    this.visible = this.shown;
  }

  /** Whether the preview subset is drawn instead of all strands. */
  get previewing(): boolean {
    return !this.drawFull;
  }

  private drawFull = true;

  get visible(): boolean {
    return this.shown;
  }

  set visible(on: boolean) {
    if (on !== this.shown) this.lookChanges++;
    this.shown = on;
    const ribbons = this.primitiveShown === 'ribbons';
    this.mesh.visible = on && this.drawFull && ribbons;
    this.previewMesh.visible = on && !this.drawFull && ribbons;
    this.lines.visible = on && this.drawFull && !ribbons;
    this.previewLines.visible = on && !this.drawFull && !ribbons;
  }

  private shown = true;

  setColour(colour: string): void {
    if (this.mesh.material.setColour(colour)) this.lookChanges++;
  }

  setStrandWidth(metres: number): void {
    if (this.mesh.material.uniforms.uRootWidth!.value === metres) return;
    this.mesh.material.setStrandWidth(metres);
    this.lookChanges++;
  }

  /**
   * Bumped whenever how the strands are drawn changes without their
   * geometry changing (colour, width, shown or hidden, preview, lines or
   * ribbons): with `version`, what a frame's hair layer is drawn from.
   */
  get looks(): number {
    return this.lookChanges;
  }

  private lookChanges = 0;

  /** Width at the tip as a share of the root's. */
  get tipFraction(): number {
    return this.ribbonUniforms.uTipWidth!.value as number;
  }

  /** Bumped whenever the hair's geometry changes: what the shadow maps depend on. */
  get version(): number {
    return this.changes;
  }

  /** Bounds of all hair shown, metres. */
  get bounds(): Box3 {
    if (!this.boundsCache) {
      this.boundsCache = new Box3();
      for (const [key, box] of this.wispBounds) if (this.isShown(key)) this.boundsCache.union(box);
    }
    return this.boundsCache;
  }

  /**
   * Which wisps are drawn (and cast shadows): all by default; an imported
   * groom can be shown instead of the styled hair. Hidden wisps keep their
   * strands on the GPU, so showing them again costs nothing.
   */
  setShown(shown: ((key: WispId) => boolean) | null): void {
    this.shownFilter = shown;
    this.changes++;
    this.boundsCache = null;
    this.slotListDirty = true;
  }

  private shownFilter: ((key: WispId) => boolean) | null = null;

  private isShown(key: WispId): boolean {
    return this.shownFilter === null || this.shownFilter(key);
  }

  /**
   * The width profile one wisp is drawn with, root to tip, as shares of the
   * strand width (its taper modifier), or null for the default taper. Held
   * apart from the strands: it may come before them, and outlives a
   * regrowth. A new profile for a wisp that has one rewrites one small row;
   * gaining or losing one rewrites that wisp's run of the instance lists.
   */
  setWispTaper(wispId: WispId, profile: Profile | null): void {
    const change = this.tapers.set(wispId, profile);
    if (change === 'none') return;
    this.changes++;
    if (change === 'row') this.retagged.add(wispId);
  }

  /** The taper-table row a wisp's strands are drawn with (0: the default taper). */
  taperRow(wispId: WispId | string): number {
    return this.tapers.rowOf(wispId as WispId);
  }

  /**
   * Replaces one wisp's strands (null removes the wisp), or (part
   * 'preview') only its leading preview strands. Returns false where a
   * preview does not fit what is held (no strands yet, another count): it
   * is dropped, and the full strands that follow replace it.
   */
  setWisp(wispId: WispId, strands: WispStrandData | null): boolean {
    if (strands?.part === 'preview') return this.setPreviewStrands(wispId, strands);
    this.changes++;
    this.boundsCache = null;
    if (!strands || strands.strandCount === 0) {
      this.wispBounds.delete(wispId);
      this.leading.delete(wispId);
      if (this.slots.get(wispId)) {
        this.slots.release(wispId);
        this.slotListDirty = true;
      }
      return true;
    }
    this.wispBounds.set(wispId, boundsOf(strands.positions));
    if (strands.pointsPerStrand !== this.pointsPerStrand) this.restart(strands.pointsPerStrand);
    const before = this.slots.get(wispId);
    const beforeCount = before?.count;
    const { range, moved } = this.slots.place(wispId, strands.strandCount);
    this.texture.reserve(this.slots.size * this.pointsPerStrand);
    this.texture.write(range.start * this.pointsPerStrand, strands.positions);
    const leadBefore = this.leading.get(wispId);
    if (strands.previewCount === undefined) this.leading.delete(wispId);
    else this.leading.set(wispId, strands.previewCount);
    if (moved || beforeCount !== range.count || leadBefore !== strands.previewCount) this.slotListDirty = true;
    return true;
  }

  /** A wisp's leading preview strands, written over the first of its slots; its bounds only grow until its full strands come. */
  private setPreviewStrands(wispId: WispId, strands: WispStrandData): boolean {
    const range = this.slots.get(wispId);
    if (!range || strands.pointsPerStrand !== this.pointsPerStrand || this.leading.get(wispId) !== strands.strandCount || strands.strandCount > range.count) return false;
    this.changes++;
    this.boundsCache = null;
    const box = boundsOf(strands.positions);
    const held = this.wispBounds.get(wispId);
    this.wispBounds.set(wispId, held ? box.union(held) : box);
    this.texture.write(range.start * this.pointsPerStrand, strands.positions);
    return true;
  }

  /** Uploads what changed and works out its tangents and light; call before drawing. */
  prepare(renderer: WebGLRenderer): void {
    if (this.ribbonUniforms.uPoints!.value !== this.texture.texture) this.ribbonUniforms.uPoints!.value = this.texture.texture;
    const sent = this.texture.upload(renderer);
    this.tapers.upload(renderer);
    if (this.ribbonUniforms.uTapers!.value !== this.tapers.texture) this.ribbonUniforms.uTapers!.value = this.tapers.texture;
    this.frames.resize(this.texture.rowCount);
    this.ribbonUniforms.uFrames!.value = this.frames.texture;
    // The light of new points comes from the maps as they are; the maps
    // themselves are rebuilt when the studio is next idle.
    if (sent.length > 0) this.frames.update(renderer, sent);
    if (this.slotListDirty) this.rebuildSlotList();
    else if (this.retagged.size > 0) this.retag();
  }

  /**
   * After a lost context came back: the strand texture is uploaded whole from
   * the CPU mirror on the next prepare(), and with it every point's frame is
   * worked out again (the frames' target came back empty). The slot lists
   * need nothing: three re-creates vertex buffers from their arrays.
   */
  restore(): void {
    this.texture.restore();
    this.tapers.restore();
  }

  /** Looks up every point's light again: after the shadow maps changed. */
  relight(renderer: WebGLRenderer): void {
    this.frames.update(renderer);
  }

  /** The positions held for a wisp, or null (a copy, from the CPU mirror). */
  wispPositions(wispId: WispId | string): Float32Array | null {
    const range = this.slots.get(wispId as WispId);
    if (!range) return null;
    return this.texture.read(range.start * this.pointsPerStrand, range.count * this.pointsPerStrand);
  }

  /** Wisps, strands and points drawn (hidden wisps left out). */
  /** Bounds of one wisp's strands, or null. */
  wispBox(wispId: WispId | string): Box3 | null {
    return this.wispBounds.get(wispId as WispId) ?? null;
  }

  /** Strands held for a wisp (0 when none). */
  strandCount(wispId: WispId | string): number {
    return this.slots.get(wispId as WispId)?.count ?? 0;
  }

  /** Wisps, strands and points drawn (hidden wisps left out). */
  counts(): { wisps: number; strands: number; points: number } {
    let wisps = 0;
    let strands = 0;
    for (const [key, range] of this.slots.entries()) {
      if (!this.isShown(key)) continue;
      wisps++;
      strands += range.count;
    }
    return { wisps, strands, points: strands * this.pointsPerStrand };
  }

  /** GPU bytes held for the hair: strand texture, taper table, instance lists, base ribbons. */
  get gpuBytes(): number {
    return this.texture.bytes + this.frames.bytes + this.tapers.bytes + this.objects.reduce((sum, object) => sum + object.geometry.bytes, 0);
  }

  /** Points the strand texture has room for (it grows with the hair and keeps its size when less is drawn, to grow back without a reallocation). */
  get pointCapacity(): number {
    return this.texture.capacity;
  }

  /** Bytes uploaded to the strand texture and the taper table since the last call (tests check that an edit stays local). */
  takeUploadedBytes(): number {
    return this.texture.takeUploadedBytes() + this.tapers.takeUploadedBytes();
  }

  dispose(): void {
    for (const object of this.objects) object.geometry.dispose();
    for (const material of this.materials) material.dispose();
    this.texture.dispose();
    this.tapers.dispose();
    this.frames.dispose();
  }

  /** A new number of points per strand changes every slot's layout: start empty. */
  private restart(pointsPerStrand: number): void {
    this.pointsPerStrand = pointsPerStrand;
    for (const [key] of [...this.slots.entries()]) {
      this.slots.release(key);
      this.wispBounds.delete(key);
    }
    for (const object of this.objects) object.geometry.setRibbon(pointsPerStrand);
    this.mesh.material.setPointsPerStrand(pointsPerStrand);
    this.slotListDirty = true;
  }

  private rebuildSlotList(): void {
    const lists = this.instances;
    lists.rebuild(this.slots.entries(), (key) => this.isShown(key), (key) => this.tapers.rowOf(key), (key) => this.leading.get(key));
    this.mesh.geometry.setSlots(lists.slots, lists.tapers, lists.count);
    this.lines.geometry.shareSlots(this.mesh.geometry);
    this.previewMesh.geometry.setSlots(lists.previewSlots, lists.previewTapers, lists.previewCount);
    this.previewLines.geometry.shareSlots(this.previewMesh.geometry);
    this.slotListDirty = false;
    this.retagged.clear();
  }

  /** Wisps that gained or lost a taper of their own: only their runs of the taper lists are written and sent. */
  private retag(): void {
    for (const key of this.retagged) {
      const span = this.instances.retag(key, this.tapers.rowOf(key));
      if (!span) continue;
      this.mesh.geometry.setTapers(this.instances.tapers, span.start, span.count);
      this.previewMesh.geometry.setTapers(this.instances.previewTapers, span.previewStart, span.previewCount);
    }
    this.retagged.clear();
  }
}

function boundsOf(positions: Float32Array): Box3 {
  const box = new Box3();
  for (let i = 0; i < positions.length; i += 3) {
    const x = positions[i]!;
    const y = positions[i + 1]!;
    const z = positions[i + 2]!;
    if (x < box.min.x) box.min.x = x;
    if (y < box.min.y) box.min.y = y;
    if (z < box.min.z) box.min.z = z;
    if (x > box.max.x) box.max.x = x;
    if (y > box.max.y) box.max.y = y;
    if (z > box.max.z) box.max.z = z;
  }
  return box;
}
