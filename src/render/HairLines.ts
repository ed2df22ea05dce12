import { BufferAttribute, BufferGeometry, Color, Group, LineBasicMaterial, LineSegments } from 'three';
import type { WispId } from '../model/HairStyle';
import type { ArrivedStrands } from '../worker/HairClient';

/**
 * The hair drawn as plain lines, one object per wisp, so a wisp's new
 * strands replace only its own buffers. (The strand renderer with shading
 * and shadows replaces this.)
 */
export class HairLines {
  readonly group = new Group();
  private readonly material = new LineBasicMaterial({ color: '#3b2416' });
  private readonly wisps = new Map<WispId, LineSegments>();

  constructor() {
    this.group.name = 'hair';
  }

  setColour(colour: string): void {
    this.material.color = new Color(colour);
  }

  /** Replaces one wisp's strands (null removes the wisp). */
  setWisp(wispId: WispId, strands: ArrivedStrands | null): void {
    const old = this.wisps.get(wispId);
    if (old) {
      this.group.remove(old);
      old.geometry.dispose();
      this.wisps.delete(wispId);
    }
    if (!strands || strands.strandCount === 0) return;
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new BufferAttribute(strands.positions, 3));
    geometry.setIndex(this.segmentIndex(strands.strandCount, strands.pointsPerStrand));
    geometry.computeBoundingSphere();
    const lines = new LineSegments(geometry, this.material);
    lines.name = `wisp ${wispId}`;
    lines.userData.strandCount = strands.strandCount;
    this.group.add(lines);
    this.wisps.set(wispId, lines);
  }

  /** The positions shown for a wisp (the array received from the worker), or null. */
  wispPositions(wispId: WispId | string): Float32Array | null {
    const lines = this.wisps.get(wispId as WispId);
    return lines ? (lines.geometry.getAttribute('position').array as Float32Array) : null;
  }

  /** Totals over all wisps shown. */
  counts(): { wisps: number; strands: number; points: number } {
    let strands = 0;
    let points = 0;
    for (const lines of this.wisps.values()) {
      const p = lines.geometry.getAttribute('position').count;
      points += p;
      strands += (lines.userData.strandCount as number | undefined) ?? 0;
    }
    return { wisps: this.wisps.size, strands, points };
  }

  /** Segment (j, j + 1) of every strand. */
  private segmentIndex(strandCount: number, pointsPerStrand: number): BufferAttribute {
    const array = new Uint32Array(strandCount * (pointsPerStrand - 1) * 2);
    let o = 0;
    for (let s = 0; s < strandCount; s++) {
      const base = s * pointsPerStrand;
      for (let j = 0; j < pointsPerStrand - 1; j++) {
        array[o++] = base + j;
        array[o++] = base + j + 1;
      }
    }
    return new BufferAttribute(array, 1);
  }
}
