import { Mesh, type WebGLRenderer } from 'three';
import type { WispId } from '../../model/HairStyle';
import type { ArrivedStrands } from '../../worker/HairClient';
import { HairMaterial } from './HairMaterial';
import { StrandGeometry } from './StrandGeometry';
import { StrandSlots } from './StrandSlots';
import { StrandTexture } from './StrandTexture';

/**
 * The hair on the GPU: every wisp's strands in one strand texture (a run of
 * slots per wisp), drawn as instanced ribbons in one draw call. A new wisp
 * result rewrites that wisp's texture rows and nothing else.
 */
export class HairStrands {
  readonly mesh: Mesh<StrandGeometry, HairMaterial>;
  private readonly slots = new StrandSlots<WispId>();
  private readonly texture = new StrandTexture();
  private pointsPerStrand = 0;
  private slotList = new Float32Array(1024);
  private slotListDirty = false;

  constructor() {
    this.mesh = new Mesh(new StrandGeometry(2), new HairMaterial(this.texture.texture));
    this.mesh.name = 'hair';
    this.mesh.frustumCulled = false;
  }

  get visible(): boolean {
    return this.mesh.visible;
  }

  set visible(on: boolean) {
    this.mesh.visible = on;
  }

  setColour(colour: string): void {
    this.mesh.material.setColour(colour);
  }

  setStrandWidth(metres: number): void {
    this.mesh.material.setStrandWidth(metres);
  }

  /** Replaces one wisp's strands (null removes the wisp). */
  setWisp(wispId: WispId, strands: ArrivedStrands | null): void {
    if (!strands || strands.strandCount === 0) {
      if (this.slots.get(wispId)) {
        this.slots.release(wispId);
        this.slotListDirty = true;
      }
      return;
    }
    if (strands.pointsPerStrand !== this.pointsPerStrand) this.restart(strands.pointsPerStrand);
    const before = this.slots.get(wispId);
    const beforeCount = before?.count;
    const { range, moved } = this.slots.place(wispId, strands.strandCount);
    this.texture.reserve(this.slots.size * this.pointsPerStrand);
    this.texture.write(range.start * this.pointsPerStrand, strands.positions);
    if (moved || beforeCount !== range.count) this.slotListDirty = true;
  }

  /** Uploads what changed; call before drawing. */
  prepare(renderer: WebGLRenderer): void {
    const material = this.mesh.material;
    if (material.uniforms.uPoints!.value !== this.texture.texture) material.setPoints(this.texture.texture);
    this.texture.upload(renderer);
    if (this.slotListDirty) this.rebuildSlotList();
  }

  /** The positions held for a wisp, or null (a copy, from the CPU mirror). */
  wispPositions(wispId: WispId | string): Float32Array | null {
    const range = this.slots.get(wispId as WispId);
    if (!range) return null;
    return this.texture.read(range.start * this.pointsPerStrand, range.count * this.pointsPerStrand);
  }

  counts(): { wisps: number; strands: number; points: number } {
    let wisps = 0;
    let strands = 0;
    for (const [, range] of this.slots.entries()) {
      wisps++;
      strands += range.count;
    }
    return { wisps, strands, points: strands * this.pointsPerStrand };
  }

  /** GPU bytes held for the hair: strand texture, slot list, base ribbon. */
  get gpuBytes(): number {
    return this.texture.bytes + this.mesh.geometry.bytes;
  }

  /** Bytes uploaded since the last call (tests check that an edit stays local). */
  takeUploadedBytes(): number {
    return this.texture.takeUploadedBytes();
  }

  dispose(): void {
    this.mesh.geometry.dispose();
    this.mesh.material.dispose();
    this.texture.dispose();
  }

  /** A new number of points per strand changes every slot's layout: start empty. */
  private restart(pointsPerStrand: number): void {
    this.pointsPerStrand = pointsPerStrand;
    for (const [key] of [...this.slots.entries()]) this.slots.release(key);
    this.mesh.geometry.setRibbon(pointsPerStrand);
    this.mesh.material.setPointsPerStrand(pointsPerStrand);
    this.slotListDirty = true;
  }

  private rebuildSlotList(): void {
    let total = 0;
    for (const [, range] of this.slots.entries()) total += range.count;
    if (this.slotList.length < total) this.slotList = new Float32Array(Math.ceil(total * 1.25));
    let n = 0;
    for (const [, range] of this.slots.entries()) {
      for (let s = 0; s < range.count; s++) this.slotList[n++] = range.start + s;
    }
    this.mesh.geometry.setSlots(this.slotList, n);
    this.slotListDirty = false;
  }
}
