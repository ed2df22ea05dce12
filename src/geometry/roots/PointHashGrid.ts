/**
 * Points in space bucketed by a hashed uniform grid, for "how close is the
 * nearest point" queries while points are being added (root sampling).
 * Typed arrays only: open addressing over cells, a linked list per cell.
 */
export class PointHashGrid {
  private readonly slotKeys: Int32Array; // 3 per slot: the cell's ix, iy, iz
  private readonly slotHead: Int32Array; // first point in the cell; −1 an empty slot, −2 a claimed cell's list end
  private readonly next: Int32Array;
  private readonly points: Float64Array;
  private readonly mask: number;
  private count = 0;

  constructor(
    private readonly cell: number,
    capacity: number,
  ) {
    let slots = 1024;
    while (slots < capacity * 2) slots *= 2;
    this.mask = slots - 1;
    this.slotKeys = new Int32Array(slots * 3);
    this.slotHead = new Int32Array(slots).fill(-1);
    this.next = new Int32Array(capacity);
    this.points = new Float64Array(capacity * 3);
  }

  get size(): number {
    return this.count;
  }

  add(x: number, y: number, z: number): void {
    const ix = Math.floor(x / this.cell);
    const iy = Math.floor(y / this.cell);
    const iz = Math.floor(z / this.cell);
    const slot = this.findSlot(ix, iy, iz, true);
    const id = this.count++;
    this.points[id * 3] = x;
    this.points[id * 3 + 1] = y;
    this.points[id * 3 + 2] = z;
    this.next[id] = this.slotHead[slot]!;
    this.slotHead[slot] = id;
  }

  /** Distance to the nearest point, or `cap` if none is nearer (cap ≤ one cell is exact). */
  nearestDistance(x: number, y: number, z: number, cap: number): number {
    const ix = Math.floor(x / this.cell);
    const iy = Math.floor(y / this.cell);
    const iz = Math.floor(z / this.cell);
    let best = cap * cap;
    for (let dz = -1; dz <= 1; dz++) {
      for (let dy = -1; dy <= 1; dy++) {
        for (let dx = -1; dx <= 1; dx++) {
          const slot = this.findSlot(ix + dx, iy + dy, iz + dz, false);
          if (slot < 0) continue;
          for (let p = this.slotHead[slot]!; p >= 0; p = this.next[p]!) {
            const ex = this.points[p * 3]! - x;
            const ey = this.points[p * 3 + 1]! - y;
            const ez = this.points[p * 3 + 2]! - z;
            const d2 = ex * ex + ey * ey + ez * ez;
            if (d2 < best) best = d2;
          }
        }
      }
    }
    return Math.sqrt(best);
  }

  private findSlot(ix: number, iy: number, iz: number, create: boolean): number {
    let slot = (Math.imul(ix, 73856093) ^ Math.imul(iy, 19349663) ^ Math.imul(iz, 83492791)) & this.mask;
    for (;;) {
      if (this.slotHead[slot] === -1) {
        if (!create) return -1;
        this.slotKeys[slot * 3] = ix;
        this.slotKeys[slot * 3 + 1] = iy;
        this.slotKeys[slot * 3 + 2] = iz;
        this.slotHead[slot] = -2; // claimed, still empty
        return slot;
      }
      if (this.slotKeys[slot * 3] === ix && this.slotKeys[slot * 3 + 1] === iy && this.slotKeys[slot * 3 + 2] === iz) {
        return slot;
      }
      slot = (slot + 1) & this.mask;
    }
  }
}
