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

  /**
   * Squared distance to the nearest point, or `cap2` if none is nearer; or,
   * as soon as a point at most √`beaten2` away turns up, that point's
   * squared distance (the caller only asks whether the query can beat a
   * best-so-far, and it cannot). Exact for any cap and cell size: it visits
   * every cell the cap's ball reaches (with a cell of at least twice the
   * cap, at most 2 × 2 × 2), and the minimum over the same points does not
   * depend on how they are bucketed.
   */
  nearestSquared(x: number, y: number, z: number, cap2: number, beaten2 = -1): number {
    const cell = this.cell;
    const cap = Math.sqrt(cap2);
    const x0 = Math.floor((x - cap) / cell);
    const x1 = Math.floor((x + cap) / cell);
    const y0 = Math.floor((y - cap) / cell);
    const y1 = Math.floor((y + cap) / cell);
    const z0 = Math.floor((z - cap) / cell);
    const z1 = Math.floor((z + cap) / cell);
    let best = cap2;
    for (let iz = z0; iz <= z1; iz++) {
      for (let iy = y0; iy <= y1; iy++) {
        for (let ix = x0; ix <= x1; ix++) {
          const slot = this.findSlot(ix, iy, iz, false);
          if (slot < 0) continue;
          for (let p = this.slotHead[slot]!; p >= 0; p = this.next[p]!) {
            const ex = this.points[p * 3]! - x;
            const ey = this.points[p * 3 + 1]! - y;
            const ez = this.points[p * 3 + 2]! - z;
            const d2 = ex * ex + ey * ey + ez * ez;
            if (d2 < best) {
              if (d2 <= beaten2) return d2;
              best = d2;
            }
          }
        }
      }
    }
    return best;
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
