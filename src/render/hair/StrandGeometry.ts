import { BufferAttribute, InstancedBufferAttribute, InstancedBufferGeometry, Sphere, Vector3 } from 'three';

/**
 * How a strand is drawn: a ribbon (two vertices per point, indexed into
 * triangles) or, where every strand is narrower than a pixel, a 1-pixel line
 * through its points, which is what such a ribbon is drawn as anyway, at half
 * the vertices and a fraction of the rasterising cost.
 */
export type StrandPrimitive = 'ribbons' | 'lines';

/**
 * One strand per instance: the base mesh is a single strand's ribbon or
 * line, and each instance names the strand slot it draws. Everything else
 * comes from the strand texture, so the only per-strand GPU data is one float.
 */
export class StrandGeometry extends InstancedBufferGeometry {
  private slots: InstancedBufferAttribute;

  constructor(
    pointsPerStrand: number,
    readonly primitive: StrandPrimitive = 'ribbons',
  ) {
    super();
    this.setRibbon(pointsPerStrand);
    this.slots = new InstancedBufferAttribute(new Float32Array(1), 1);
    this.setAttribute('aSlot', this.slots);
    this.instanceCount = 0;
    // Hair is culled by hand (it is never far outside the head's bounds).
    this.boundingSphere = new Sphere(new Vector3(0, -0.05, 0), 0.6);
  }

  /** Rebuilds the base ribbon (or line) for a new number of points per strand. */
  setRibbon(pointsPerStrand: number): void {
    if (this.primitive === 'lines') {
      // corner.y = 0: the vertex sits on the strand, not to a side of it.
      const corners = new Float32Array(pointsPerStrand * 2);
      for (let j = 0; j < pointsPerStrand; j++) corners[j * 2] = j;
      const index = new Uint16Array((pointsPerStrand - 1) * 2);
      for (let j = 0; j < pointsPerStrand - 1; j++) index.set([j, j + 1], j * 2);
      this.setAttribute('corner', new BufferAttribute(corners, 2));
      this.setIndex(new BufferAttribute(index, 1));
      return;
    }
    const corners = new Float32Array(pointsPerStrand * 2 * 2);
    for (let j = 0; j < pointsPerStrand; j++) {
      corners.set([j, -1, j, 1], j * 4);
    }
    const index = new Uint16Array((pointsPerStrand - 1) * 6);
    for (let j = 0; j < pointsPerStrand - 1; j++) {
      const a = j * 2;
      index.set([a, a + 1, a + 2, a + 1, a + 3, a + 2], j * 6);
    }
    this.setAttribute('corner', new BufferAttribute(corners, 2));
    this.setIndex(new BufferAttribute(index, 1));
  }

  /** The strand slots to draw, the first `count` entries of `slots`. */
  setSlots(slots: Float32Array, count: number): void {
    if (count > this.slots.array.length) {
      // Grow with room to spare; the old buffer goes with the attribute.
      const grown = new InstancedBufferAttribute(new Float32Array(Math.ceil(count * 1.25)), 1);
      this.deleteAttribute('aSlot');
      this.slots = grown;
      this.setAttribute('aSlot', grown);
      // three caps instanced draws at the instance attribute's length, but
      // measures it only once per geometry: let it measure the new one.
      (this as unknown as { _maxInstanceCount?: number })._maxInstanceCount = undefined;
    }
    (this.slots.array as Float32Array).set(slots.subarray(0, count));
    this.slots.clearUpdateRanges();
    this.slots.addUpdateRange(0, count);
    this.slots.needsUpdate = true;
    this.instanceCount = count;
  }

  /**
   * Draws the strands `other` draws, from the same slot buffer (one upload
   * and one GPU copy for both, e.g. the ribbons and the lines of one hair).
   */
  shareSlots(other: StrandGeometry): void {
    if (this.slots !== other.slots) {
      this.deleteAttribute('aSlot');
      this.slots = other.slots;
      this.setAttribute('aSlot', other.slots);
      (this as unknown as { _maxInstanceCount?: number })._maxInstanceCount = undefined;
      this.sharesSlots = true;
    }
    this.instanceCount = other.instanceCount;
  }

  private sharesSlots = false;

  /** GPU bytes of the per-strand list (unless shared: counted once, where it is owned) and the base ribbon. */
  get bytes(): number {
    const corner = this.getAttribute('corner');
    return (this.sharesSlots ? 0 : this.slots.array.byteLength) + (corner ? corner.array.byteLength : 0) + (this.index ? this.index.array.byteLength : 0);
  }
}
