import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { ByteReader, ByteWriter, DecodeError } from '../../src/io/bytes';

const write = (fill: (w: ByteWriter) => void): Uint8Array => {
  const w = new ByteWriter();
  fill(w);
  return w.finish();
};

/** The error a read throws, checked to be a DecodeError with a message. */
function decodeError(read: () => unknown): DecodeError {
  try {
    read();
  } catch (error) {
    expect(error).toBeInstanceOf(DecodeError);
    expect((error as DecodeError).message).not.toBe('');
    return error as DecodeError;
  }
  throw new Error('the read did not throw');
}

/** Largest |value| signed() takes: its zigzag code 2|v| (− 1) must stay a safe integer. */
const SIGNED_MAX = 2 ** 52 - 1;

describe('ByteWriter and ByteReader', () => {
  it('round-trip unsigned varints over every safe integer, consuming exactly what was written', () => {
    fc.assert(
      fc.property(fc.array(fc.oneof(fc.maxSafeNat(), fc.nat(300))), (values) => {
        const bytes = write((w) => values.forEach((v) => w.varint(v)));
        const r = new ByteReader(bytes);
        expect(values.map(() => r.varint('a number'))).toEqual(values);
        expect(r.remaining).toBe(0);
      }),
    );
  });

  it('write small numbers short and the largest in 8 bytes', () => {
    expect(write((w) => w.varint(0))).toEqual(new Uint8Array([0]));
    expect(write((w) => w.varint(127))).toEqual(new Uint8Array([127]));
    expect(write((w) => w.varint(128))).toEqual(new Uint8Array([0x80, 1]));
    expect(write((w) => w.varint(Number.MAX_SAFE_INTEGER)).length).toBe(8);
    // Zigzag: 0, −1, 1, −2 … become 0, 1, 2, 3 …
    expect(Array.from(write((w) => [0, -1, 1, -2, 63, -64].forEach((v) => w.signed(v))))).toEqual([0, 1, 2, 3, 126, 127]);
  });

  it('round-trip signed numbers, −0 reading back as 0', () => {
    fc.assert(
      fc.property(fc.array(fc.oneof(fc.integer({ min: -SIGNED_MAX - 1, max: SIGNED_MAX }), fc.integer({ min: -200, max: 200 }))), (values) => {
        const r = new ByteReader(write((w) => values.forEach((v) => w.signed(v))));
        expect(values.map(() => r.signed('a step'))).toEqual(values);
        expect(r.remaining).toBe(0);
      }),
    );
    expect(Object.is(new ByteReader(write((w) => w.signed(-0))).signed('x'), 0)).toBe(true);
  });

  it('refuse to write what a varint cannot hold', () => {
    for (const bad of [-1, 0.5, Number.MAX_SAFE_INTEGER + 1, NaN, Infinity]) expect(() => write((w) => w.varint(bad))).toThrow(RangeError);
    expect(() => write((w) => w.signed(2 ** 52))).toThrow(RangeError);
  });

  it('round-trip every double, −0 and NaN included', () => {
    fc.assert(
      fc.property(fc.array(fc.double()), (values) => {
        const r = new ByteReader(write((w) => values.forEach((v) => w.float64(v))));
        for (const v of values) expect(Object.is(r.float64('a coordinate'), v)).toBe(true);
        expect(r.remaining).toBe(0);
      }),
    );
  });

  it('carry any 8 bytes through float64 unchanged, NaN payloads included', () => {
    const nan = new Uint8Array([1, 2, 3, 4, 5, 6, 0xf8, 0x7f]);
    expect(Number.isNaN(new ByteReader(nan).float64('x'))).toBe(true);
    expect(write((w) => w.float64(new ByteReader(nan).float64('x')))).toEqual(nan);
    fc.assert(
      fc.property(fc.uint8Array({ minLength: 8, maxLength: 8 }), (bits) => {
        expect(write((w) => w.float64(new ByteReader(bits).float64('x')))).toEqual(bits);
      }),
    );
  });

  it('grow past their first buffer and read from a view into a larger one', () => {
    const big = new Uint8Array(3000).map((_, i) => i * 7);
    const bytes = write((w) => {
      for (let i = 0; i < 2000; i++) w.varint(i * 1000);
      w.bytes(big);
      w.float64(Math.PI);
    });
    const framed = new Uint8Array(bytes.length + 10);
    framed.set(bytes, 5);
    const r = new ByteReader(framed.subarray(5, 5 + bytes.length));
    for (let i = 0; i < 2000; i++) expect(r.varint('n')).toBe(i * 1000);
    expect(r.bytes(3000, 'the block')).toEqual(big);
    expect(r.float64('pi')).toBe(Math.PI);
    expect(r.remaining).toBe(0);
  });

  it('throw a DecodeError naming what was cut short at every truncation', () => {
    const bytes = write((w) => {
      w.varint(Number.MAX_SAFE_INTEGER);
      w.float64(-1.5);
      w.signed(-123456);
    });
    for (let cut = 0; cut < bytes.length; cut++) {
      const r = new ByteReader(bytes.subarray(0, cut));
      const error = decodeError(() => [r.varint('the count'), r.float64('the width'), r.signed('the step')]);
      expect(error.message).toMatch(/^the data ends in the middle of the (count|width|step)$/);
    }
    expect(decodeError(() => new ByteReader(new Uint8Array(3)).bytes(4, 'the header')).message).toBe('the data ends in the middle of the header');
  });

  it('refuse varints that are longer or larger than 2^53 − 1', () => {
    // Eight continuation bytes: never ends within the longest form.
    expect(decodeError(() => new ByteReader(new Uint8Array(9).fill(0xff)).varint('the count')).message).toBe('the count is too large');
    // Ends in the eighth byte, but above 2^53 − 1.
    expect(decodeError(() => new ByteReader(new Uint8Array([0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0x7f])).varint('n')).message).toBe('n is too large');
    // 2^53 exactly: one past the largest.
    const r = new ByteReader(new Uint8Array([0x80, 0x80, 0x80, 0x80, 0x80, 0x80, 0x80, 0x10]));
    expect(decodeError(() => r.varint('n')).message).toBe('n is too large');
  });

  it('count() refuses counts above its limit or above the bytes left, before anything is allocated', () => {
    const counted = (n: number, tail: number) => {
      const w = new ByteWriter();
      w.varint(n);
      w.bytes(new Uint8Array(tail));
      return new ByteReader(w.finish());
    };
    expect(counted(10, 10).count('the wisps', 10)).toBe(10);
    expect(counted(5, 20).count('the wisps', 10, 4)).toBe(5);
    expect(decodeError(() => counted(11, 100).count('the wisps', 10)).message).toBe('the wisps is 11, more than the limit of 10');
    expect(decodeError(() => counted(10, 9).count('the wisps', 10)).message).toBe('the wisps is 10, but the data ends before that many');
    expect(decodeError(() => counted(6, 20).count('the wisps', 10, 4)).message).toBe('the wisps is 6, but the data ends before that many');
    expect(decodeError(() => counted(Number.MAX_SAFE_INTEGER, 3).count('the wisps', Infinity)).message).toMatch(/data ends before/);
  });
});
