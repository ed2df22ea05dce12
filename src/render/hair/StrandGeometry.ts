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
 * line, and each instance names the strand slot it draws and the row of the
 * taper table its width follows (0: the default taper). Everything else
 * comes from the strand texture, so the only per-strand GPU data is two floats.
 */
export class StrandGeometry extends InstancedBufferGeometry {
  private slots: InstancedBufferAttribute;
  private tapers: InstancedBufferAttribute;

  constructor(
    pointsPerStrand: number,
    readonly primitive: StrandPrimitive = 'ribbons',
  ) {
    super();
    this.setRibbon(pointsPerStrand);
    this.slots = new InstancedBufferAttribute(new Float32Array(1), 1);
    this.setAttribute('aSlot', this.slots);
    this.tapers = new InstancedBufferAttribute(new Float32Array(1), 1);
    this.setAttribute('aTaper', this.tapers);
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

  /** The strands to draw: the first `count` entries of `slots` and, per strand, its taper row in `tapers`. */
  setSlots(slots: Float32Array, tapers: Float32Array, count: number): void {
    if (count > this.slots.array.length) {
      // Grow with room to spare; the old buffers go with their attributes.
      const size = Math.ceil(count * 1.25);
      this.slots = new InstancedBufferAttribute(new Float32Array(size), 1);
      this.tapers = new InstancedBufferAttribute(new Float32Array(size), 1);
      this.deleteAttribute('aSlot');
      this.deleteAttribute('aTaper');
      this.setAttribute('aSlot', this.slots);
      this.setAttribute('aTaper', this.tapers);
      // three caps instanced draws at the instance attribute's length, but
      // measures it only once per geometry: let it measure the new one.
      (this as unknown as { _maxInstanceCount?: number })._maxInstanceCount = undefined;
    }
    for (const [attribute, values] of [
      [this.slots, slots],
      [this.tapers, tapers],
    ] as const) {
      (attribute.array as Float32Array).set(values.subarray(0, count));
      attribute.clearUpdateRanges();
      attribute.addUpdateRange(0, count);
      attribute.needsUpdate = true;
    }
    this.instanceCount = count;
  }

  /** Rewrites the taper rows of instances [from, from + count) from `tapers` (same indices), uploading only those. */
  setTapers(tapers: Float32Array, from: number, count: number): void {
    if (count <= 0) return;
    (this.tapers.array as Float32Array).set(tapers.subarray(from, from + count), from);
    // three uploads the ranges added since the last upload, then forgets them.
    this.tapers.addUpdateRange(from, count);
    this.tapers.needsUpdate = true;
  }

  /**
   * Draws the strands `other` draws, from the same instance buffers (one
   * upload and one GPU copy for both, e.g. the ribbons and the lines of one hair).
   */
  shareSlots(other: StrandGeometry): void {
    if (this.slots !== other.slots || this.tapers !== other.tapers) {
      this.deleteAttribute('aSlot');
      this.deleteAttribute('aTaper');
      this.slots = other.slots;
      this.tapers = other.tapers;
      this.setAttribute('aSlot', other.slots);
      this.setAttribute('aTaper', other.tapers);
      (this as unknown as { _maxInstanceCount?: number })._maxInstanceCount = undefined;
      this.sharesSlots = true;
    }
    this.instanceCount = other.instanceCount;
  }

  private sharesSlots = false;

  /** GPU bytes of the per-strand lists (unless shared: counted once, where they are owned) and the base ribbon. */
  get bytes(): number {
    const corner = this.getAttribute('corner');
    return (this.sharesSlots ? 0 : this.slots.array.byteLength + this.tapers.array.byteLength) + (corner ? corner.array.byteLength : 0) + (this.index ? this.index.array.byteLength : 0);
  }
}
