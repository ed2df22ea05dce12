import { deflateSync, Inflate, inflateSync } from 'fflate';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { afterEach, beforeAll, describe, expect, it, vi } from 'vitest';
import { fullScalpStyle } from '../../bench/share/fullScalpStyle';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import { ByteWriter } from '../../src/io/bytes';
import { IO_LIMITS } from '../../src/io/ioLimits';
import { boundedInflate, isShareFragment, readShareFragment, shareFragment } from '../../src/io/shareLink';
import { packStyle } from '../../src/io/stylePack';
import type { HairStyle } from '../../src/model/HairStyle';
import { PRESETS } from '../../src/model/presets/presetStyles';
import { validateStyle } from '../../src/model/validateStyle';
import { freezeAll, styleWithWisps } from '../model/styleFixtures';
import { LINK_PREFIX, linkOfDeflated, linkOfPacked, longFormStyle } from './ioFixtures';

let head: HeadMesh;
beforeAll(() => {
  head = buildMannequinHead();
});
afterEach(() => {
  vi.restoreAllMocks();
});


/** The reason readShareFragment gives, checked to be a refusal in the shape every caller relies on. */
function refusal(fragment: unknown): string {
  const result = readShareFragment(fragment as string, head);
  if (result.ok) throw new Error(`the link was read: ${String(fragment).slice(0, 80)}`);
  expect(result.error.path).toBe('');
  expect(result.error.message.startsWith(`${LINK_PREFIX} `)).toBe(true);
  expect(result.error.message.endsWith('.')).toBe(true);
  return result.error.message.slice(LINK_PREFIX.length + 1);
}

/** Packed bytes with the given header text in front of a valid style's body. */
function withHeader(headerText: string | Uint8Array): Uint8Array {
  const header = typeof headerText === 'string' ? new TextEncoder().encode(headerText) : headerText;
  const w = new ByteWriter();
  w.varint(header.length);
  w.bytes(header);
  w.varint(0); // no wisps
  return w.finish();
}

/**
 * A raw deflate stream (one fixed-Huffman block) of 1 + 258 × `repeats` zero
 * bytes: a literal 0, then "copy 258 from 1 back" over and over, 13 bits
 * each. Made bit by bit, so a bomb of 100+ MB costs no more to build than its
 * own few hundred kB.
 */
function zeroBomb(repeats: number): Uint8Array {
  const out = new Uint8Array(Math.ceil((3 + 8 + 13 * repeats + 7) / 8));
  let bit = 0;
  const put = (value: number, bits: number) => {
    for (let i = 0; i < bits; i++, bit++) if ((value >> i) & 1) out[bit >> 3]! |= 1 << (bit & 7);
  };
  // Huffman codes go most significant bit first.
  const code = (value: number, bits: number) => {
    for (let i = bits - 1; i >= 0; i--, bit++) if ((value >> i) & 1) out[bit >> 3]! |= 1 << (bit & 7);
  };
  put(1, 1); // BFINAL
  put(1, 2); // BTYPE 01: fixed Huffman codes
  code(0x30, 8); // literal 0
  for (let i = 0; i < repeats; i++) {
    code(0xc5, 8); // length symbol 285: 258 bytes
    code(0, 5); // distance symbol 0: 1 back
  }
  code(0, 7); // end of block
  return out;
}

describe('share links', () => {
  it.each(Object.keys(PRESETS) as (keyof typeof PRESETS)[])('carry the %s preset exactly', (preset) => {
    const style = PRESETS[preset].build(head);
    const result = readShareFragment(`#${shareFragment(style, head)}`, head);
    expect(result.ok && JSON.stringify(result.style)).toBe(JSON.stringify(style));
    expect(result.ok && result.style).toEqual(style);
  });

  it('carry every wisp\'s modifier stack and the default stack exactly', () => {
    const raw = JSON.parse(readFileSync(join(__dirname, '../model/fixtures/style-v2.json'), 'utf8'));
    const checked = validateStyle(raw, head);
    if (!checked.ok) throw new Error(checked.error.message);
    const style = checked.style;
    const fragment = shareFragment(style, head);
    expect(fragment.startsWith('s=2.')).toBe(true);
    const result = readShareFragment(fragment, head);
    expect(result.ok && JSON.stringify(result.style)).toBe(JSON.stringify(style));
  });

  it('open a link made before modifiers (link version 1) as the style it held, with empty stacks', () => {
    const link = readFileSync(join(__dirname, 'fixtures/link-v1.txt'), 'utf8').trim();
    expect(link.startsWith('s=1.')).toBe(true);
    const result = readShareFragment(link, head);
    if (!result.ok) throw new Error(result.error.message);
    const v1 = JSON.parse(readFileSync(join(__dirname, '../model/fixtures/style-v1.json'), 'utf8'));
    expect(result.style.name).toBe(v1.name);
    expect(result.style.wisps.map((w) => [w.id, w.triangles, w.keyStrand, w.params, w.modifiers])).toEqual(
      v1.wisps.map((w: { id: string; triangles: number[]; keyStrand: number[][]; params: unknown }) => [w.id, w.triangles, w.keyStrand, w.params, []]),
    );
    expect(result.style.defaultModifiers).toEqual([]);
  });

  it('carry a 100-wisp whole-scalp style in a URL of at most 8 kB', () => {
    const style = fullScalpStyle(head);
    const fragment = shareFragment(style, head);
    const url = `https://hair.example/#${fragment}`;
    // base64url is ASCII: characters are bytes.
    expect(url.length).toBeLessThanOrEqual(8192);
    const result = readShareFragment(new URL(url).hash, head);
    expect(result.ok && result.style).toEqual(style);
  });

  it('carry the style with every long form, with or without "#"', () => {
    const style = longFormStyle(head);
    for (const fragment of [shareFragment(style, head), `#${shareFragment(style, head)}`]) {
      const result = readShareFragment(fragment, head);
      expect(result.ok && result.style).toEqual(style);
      expect(isShareFragment(fragment)).toBe(true);
    }
  });

  it('tell fragments meant to carry a style from others', () => {
    expect(isShareFragment('#s=1.abc')).toBe(true);
    expect(isShareFragment('s=')).toBe(true);
    for (const other of ['', '#', '#s', '#view=front', '#ss=1.abc', 'x#s=1']) expect(isShareFragment(other)).toBe(false);
  });

  it('refuse what is not a style link, saying why', () => {
    expect(refusal(42)).toBe('it is not text.');
    expect(refusal(null)).toBe('it is not text.');
    expect(refusal('')).toBe('it has no style in it.');
    expect(refusal('#view=front')).toBe('it has no style in it.');
    expect(refusal('#s=abc')).toBe('its version is missing.');
    expect(refusal('#s=')).toBe('its version is missing.');
  });

  it('refuse links of a newer or unknown envelope version', () => {
    expect(refusal('#s=3.abc')).toMatch(/^it was made by a newer version of the studio \(link version 3\); update the studio/);
    expect(refusal('#s=999999.abc')).toMatch(/newer version/);
    for (const v of ['0', 'v1', '', '01', '-1', '1234567', 'x'.repeat(100)]) {
      const message = refusal(`#s=${v}.abc`);
      expect(message).toMatch(/^its version ".*" is not one the studio knows\.$/);
      expect(message.length).toBeLessThan(80);
    }
  });

  it('refuse characters that are not base64url', () => {
    for (const bad of ['ab+c', 'ab/c', 'abc=', 'ab c', 'ab%20', 'abé', 'ab\nc']) expect(refusal(`#s=1.${bad}`)).toBe('it holds characters that are not part of a link.');
  });

  it('refuse a link cut short anywhere with a reason from the decoder, never by throwing', () => {
    const fragment = shareFragment(styleWithWisps(head, 3), head);
    const body = fragment.length - 'x=1.'.length;
    const cuts = new Set<number>();
    for (let c = 0; c <= 40; c++) cuts.add(c).add(body - 1 - c);
    for (let c = 0; c < body; c += 7) cuts.add(c);
    const reasons = new Set<string>();
    for (const cut of cuts) {
      const message = refusal(fragment.slice(0, 'x=1.'.length + cut));
      // A DecodeError's message, not the fallback for anything else thrown.
      expect(message).not.toMatch(/could not be read/);
      reasons.add(message.replace(/\d+/g, 'N'));
    }
    // Cut within a base64 quantum, or within the deflate stream.
    expect(reasons).toContain('it is cut short, or it is not a link to a style.');
    expect(reasons).toContain('its data ends too soon: the link was cut short, or it is not a link to a style.');
  });

  it('refuse a link whose data changed on the way, rather than open another style', () => {
    const style = styleWithWisps(head, 3);
    const fragment = shareFragment(style, head);
    const alphabet = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_';
    let refused = 0;
    for (let at = 4; at < fragment.length; at += 3) {
      const changed = fragment.slice(0, at) + alphabet[(alphabet.indexOf(fragment[at]!) + 1 + (at % 63)) % 64] + fragment.slice(at + 1);
      const result = readShareFragment(changed, head);
      // The last character's spare bits may change nothing; any other change is refused.
      if (result.ok) expect(result.style).toEqual(style);
      else refused++;
    }
    expect(refused).toBeGreaterThan((fragment.length - 4) / 3 - 2);
    const packed = packStyle(style, head);
    const sealed = Buffer.from(inflateSync(Buffer.from(fragment.slice(4), 'base64url')));
    expect(sealed.subarray(0, -4)).toEqual(Buffer.from(packed));
    sealed[sealed.length - 1]! ^= 1;
    expect(refusal(linkOfDeflated(deflateSync(sealed)))).toBe('it has been changed or damaged on the way (its check does not match).');
    expect(refusal(linkOfDeflated(deflateSync(new Uint8Array(3))))).toBe('its data ends too soon: the link was cut short, or it is not a link to a style.');
  });

  it('refuse made-up text after the version without calling it a link cut short, and without throwing', () => {
    for (const junk of ['hello-world', 'abc', 'A', 'x'.repeat(40)]) expect(refusal(`#s=1.${junk}`)).toMatch(/not a link to a style|damaged|changed or damaged/);
  });

  it('refuse damaged deflate data', () => {
    // First byte 0b111: the final block, of the reserved block type 3.
    expect(refusal(linkOfDeflated(new Uint8Array([0x07, 0x12, 0x34])))).toBe('its data is damaged (it does not unpack).');
    expect(refusal(linkOfDeflated(new Uint8Array([0x07, 0x12, 0x34, 0x56]).subarray(0, 1)))).toBe('its data is damaged (it does not unpack).');
    expect(() => boundedInflate(new Uint8Array([0x07]), 100)).toThrow(/damaged/);
    expect(() => boundedInflate(deflateSync(new Uint8Array(5000).fill(7)).subarray(0, 5), 1e6)).toThrow(/^its data ends too soon: the link was cut short/);
  });

  it('refuse a deflate bomb that unpacks past the limit', () => {
    const bomb = deflateSync(new Uint8Array(IO_LIMITS.linkInflatedBytes + 1));
    expect(bomb.length).toBeLessThan(64 * 1024);
    expect(refusal(linkOfDeflated(bomb))).toBe(`it unpacks to more than ${IO_LIMITS.linkInflatedBytes} bytes.`);
    // Exactly at the limit it unpacks (to bytes that are no style).
    expect(boundedInflate(deflateSync(new Uint8Array(1000)), 1000).length).toBe(1000);
    expect(() => boundedInflate(deflateSync(new Uint8Array(1001)), 1000)).toThrow(/more than 1000 bytes/);
  });

  it('stop a 130 MB bomb at the limit, without holding what it would unpack to', () => {
    expect(boundedInflate(zeroBomb(1000), 1e6)).toEqual(new Uint8Array(1 + 258 * 1000));
    const repeats = 500_000; // 129 MB of zeros from 813 kB of deflate
    const bomb = zeroBomb(repeats);
    const fragment = linkOfDeflated(bomb);
    expect(fragment.length).toBeLessThan(IO_LIMITS.linkChars);
    // Counted at the inflater: deflate bytes fed in, bytes it unpacked.
    let peak = 0;
    let fed = 0;
    let inflated = 0;
    const counted = new WeakSet<Inflate>();
    const push = Inflate.prototype.push;
    vi.spyOn(Inflate.prototype, 'push').mockImplementation(function (this: Inflate, chunk, final) {
      if (!counted.has(this)) {
        counted.add(this);
        const ondata = this.ondata;
        this.ondata = (data, last) => {
          inflated += data.length;
          ondata(data, last);
        };
      }
      fed += chunk.length;
      push.call(this, chunk, final);
      peak = Math.max(peak, process.memoryUsage().arrayBuffers);
    });
    const before = process.memoryUsage().arrayBuffers;
    expect(refusal(fragment)).toBe(`it unpacks to more than ${IO_LIMITS.linkInflatedBytes} bytes.`);
    // Stopped within a chunk of the limit (one 1 kB chunk of this bomb unpacks to about 160 kB) ...
    expect(inflated).toBeGreaterThan(IO_LIMITS.linkInflatedBytes);
    expect(inflated).toBeLessThan(IO_LIMITS.linkInflatedBytes + 1024 * 1024);
    // ... having read about an eighth of the bomb, not all of it.
    expect(fed).toBeLessThan(bomb.length / 4);
    // Unpacked in full it would hold 129 MB; stopped at the limit it holds the 16 MB and a chunk or so (measured: 18 MB).
    expect(peak - before).toBeLessThan(3 * IO_LIMITS.linkInflatedBytes);
  });

  it('refuse a fragment longer than the limit before decoding it', () => {
    const push = vi.spyOn(Inflate.prototype, 'push');
    const atob = vi.spyOn(globalThis, 'atob');
    expect(refusal(`#s=1.${'A'.repeat(IO_LIMITS.linkChars + 10)}`)).toBe(`it is longer than ${IO_LIMITS.linkChars} characters.`);
    expect(atob).not.toHaveBeenCalled();
    expect(push).not.toHaveBeenCalled();
  });

  it('refuse bytes left over after the style', () => {
    const packed = packStyle(styleWithWisps(head, 2), head);
    const longer = new Uint8Array(packed.length + 3);
    longer.set(packed);
    expect(refusal(linkOfPacked(longer))).toBe('3 bytes are left over after the style.');
  });

  it('refuse a header that is not JSON, not text, or not an object', () => {
    expect(refusal(linkOfPacked(withHeader('{"name": oops}')))).toBe('the header is not readable text.');
    expect(refusal(linkOfPacked(withHeader(new Uint8Array([0x7b, 0xff, 0xfe, 0x7d]))))).toBe('the header is not readable text.');
    for (const notObject of ['null', '[1,2]', '3', '"style"']) expect(refusal(linkOfPacked(withHeader(notObject)))).toBe('the header is not an object.');
    expect(refusal(linkOfPacked(withHeader('{"params": 3, "ids": []}')))).toBe("the header's params is not a list within limits.");
    expect(refusal(linkOfPacked(withHeader('{"params": [], "ids": [], "densities": {}}')))).toBe("the header's densities are not a list within limits.");
    expect(refusal(linkOfPacked(new Uint8Array([0x85, 0x80, 0x40])))).toMatch(/^the header length is \d+, more than the limit of \d+\.$/);
    expect(refusal(linkOfPacked(new Uint8Array([0x30, 0x7b])))).toBe('the header length is 48, but the data ends before that many.');
  });

  it('refuse a style made on another head, with the validator’s reason', () => {
    const style = styleWithWisps(head, 2);
    for (const other of [{ id: 'other-head', version: 1 }, { id: head.id, version: head.version + 1 }]) {
      const moved = freezeAll({ ...style, head: other });
      const expected = validateStyle(moved, head);
      expect(expected.ok).toBe(false);
      expect(refusal(shareFragment(moved, head))).toBe(`${!expected.ok && expected.error.message}.`);
      expect(refusal(shareFragment(moved, head))).toMatch(/made on head/);
    }
  });

  it('refuse a style whose triangles do not fit the head, with the validator’s reason', () => {
    const base = styleWithWisps(head, 2);
    let offScalp = 0;
    while (head.scalpMask[offScalp] === 1) offScalp++;
    const cases: HairStyle[] = [
      // A triangle that grows no hair.
      freezeAll({ ...base, wisps: [{ ...base.wisps[0]!, triangles: [...base.wisps[0]!.triangles, offScalp] }, base.wisps[1]!] }),
      // Two wisps on one triangle.
      freezeAll({ ...base, wisps: [base.wisps[0]!, { ...base.wisps[1]!, triangles: [...base.wisps[1]!.triangles, base.wisps[0]!.triangles[3]!] }] }),
      // A density painted off the scalp.
      freezeAll({ ...base, density: { default: 150, overrides: [[offScalp, 10]] } }),
    ];
    for (const style of cases) {
      const expected = validateStyle(style, head);
      if (expected.ok) throw new Error('the case should be invalid');
      expect(refusal(shareFragment(style, head))).toBe(`${expected.error.message}.`);
    }
    // An anchor past the end of the head is caught while unpacking.
    const past = freezeAll({ ...base, wisps: [{ ...base.wisps[0]!, triangles: [head.indices.length / 3 + 5] }] });
    expect(refusal(shareFragment(past, head))).toMatch(/^wisp 1 is anchored on triangle \d+, but the head has \d+\.$/);
  });
});
