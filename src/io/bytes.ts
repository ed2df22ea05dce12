/**
 * Little-endian byte streams of unsigned LEB128 varints and float64s: the
 * binary half of a share link. The reader checks every read against the
 * bytes left, so a truncated or hostile stream ends in a DecodeError, never
 * in an out-of-range read or a giant allocation.
 */

/** Why bytes could not be decoded; the message is for people. */
export class DecodeError extends Error {
  override readonly name = 'DecodeError';
}

/** Largest varint we write or read: 2^53 − 1 (every such number is exact in a double). */
const MAX_VARINT_BYTES = 8;

export class ByteWriter {
  private buffer = new Uint8Array(1024);
  private length = 0;
  private readonly scratch = new DataView(new ArrayBuffer(8));

  private reserve(extra: number): void {
    if (this.length + extra <= this.buffer.length) return;
    let size = this.buffer.length * 2;
    while (size < this.length + extra) size *= 2;
    const next = new Uint8Array(size);
    next.set(this.buffer.subarray(0, this.length));
    this.buffer = next;
  }

  /** A whole number from 0 to 2^53 − 1. */
  varint(value: number): void {
    if (!Number.isSafeInteger(value) || value < 0) throw new RangeError(`varint needs a whole number ≥ 0 (got ${value})`);
    this.reserve(MAX_VARINT_BYTES);
    let v = value;
    while (v >= 0x80) {
      this.buffer[this.length++] = (v % 0x80) | 0x80;
      v = Math.floor(v / 0x80);
    }
    this.buffer[this.length++] = v;
  }

  /** A signed whole number, zigzag-coded so small magnitudes stay short. */
  signed(value: number): void {
    this.varint(value >= 0 ? value * 2 : -value * 2 - 1);
  }

  float64(value: number): void {
    this.scratch.setFloat64(0, value, true);
    this.bytes(new Uint8Array(this.scratch.buffer));
  }

  bytes(data: Uint8Array): void {
    this.reserve(data.length);
    this.buffer.set(data, this.length);
    this.length += data.length;
  }

  finish(): Uint8Array {
    return this.buffer.slice(0, this.length);
  }
}

export class ByteReader {
  private offset = 0;
  private readonly view: DataView;

  constructor(private readonly data: Uint8Array) {
    this.view = new DataView(data.buffer, data.byteOffset, data.byteLength);
  }

  get remaining(): number {
    return this.data.length - this.offset;
  }

  varint(what: string): number {
    let value = 0;
    let scale = 1;
    for (let i = 0; i < MAX_VARINT_BYTES; i++) {
      if (this.offset >= this.data.length) throw new DecodeError(`the data ends in the middle of ${what}`);
      const byte = this.data[this.offset++]!;
      value += (byte & 0x7f) * scale;
      if (byte < 0x80) {
        if (!Number.isSafeInteger(value)) throw new DecodeError(`${what} is too large`);
        return value;
      }
      scale *= 0x80;
    }
    throw new DecodeError(`${what} is too large`);
  }

  signed(what: string): number {
    const z = this.varint(what);
    return z % 2 === 0 ? z / 2 : -(z + 1) / 2;
  }

  /** A count of items that each take at least `bytesEach` bytes: checked against `max` and against the bytes left before anyone allocates for it. */
  count(what: string, max: number, bytesEach = 1): number {
    const n = this.varint(what);
    if (n > max) throw new DecodeError(`${what} is ${n}, more than the limit of ${max}`);
    if (n * bytesEach > this.remaining) throw new DecodeError(`${what} is ${n}, but the data ends before that many`);
    return n;
  }

  float64(what: string): number {
    if (this.remaining < 8) throw new DecodeError(`the data ends in the middle of ${what}`);
    const value = this.view.getFloat64(this.offset, true);
    this.offset += 8;
    return value;
  }

  bytes(n: number, what: string): Uint8Array {
    if (n > this.remaining) throw new DecodeError(`the data ends in the middle of ${what}`);
    const out = this.data.subarray(this.offset, this.offset + n);
    this.offset += n;
    return out;
  }
}
