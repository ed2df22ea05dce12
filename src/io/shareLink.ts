import { deflateSync, Inflate } from 'fflate';
import type { HeadMesh } from '../geometry/head/HeadMesh';
import type { HairStyle } from '../model/HairStyle';
import { DecodeError } from './bytes';
import { crc32 } from './crc32';
import { IO_LIMITS } from './ioLimits';
import { checkRawStyle, type ReadResult } from './readStyle';
import { packStyle, unpackStyle, type PackLayout } from './stylePack';
import { isShareFragment, LINK_KEY } from './shareFragment';

export { isShareFragment };

/**
 * A style in a link's fragment, `#s=2.<data>`: the envelope version, then
 * the packed style (stylePack) and its CRC-32, deflated (fflate) and in
 * base64url. The
 * fragment never reaches a server, and the round trip is exact.
 */
const ENVELOPE_VERSION = '2';
/** Each envelope version ever made, with the packing layout inside it: links already shared keep opening. */
const LAYOUTS: Readonly<Record<string, PackLayout>> = { '1': 1, '2': 2 };

/** Input is fed to the inflater this many bytes at a time, so a bomb is caught within a few MB. */
const INFLATE_CHUNK = 1024;

function toBase64Url(bytes: Uint8Array): string {
  let binary = '';
  for (let i = 0; i < bytes.length; i += 0x8000) binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

/*
 * A link cut short and made-up text after "#s=1." look alike to the decoder
 * (both run out of data), so what it says names both.
 */
const CUT_SHORT = 'it is cut short, or it is not a link to a style';
const DATA_CUT_SHORT = 'its data ends too soon: the link was cut short, or it is not a link to a style';

function fromBase64Url(text: string): Uint8Array {
  if (!/^[A-Za-z0-9_-]*$/.test(text)) throw new DecodeError('it holds characters that are not part of a link');
  if (text.length % 4 === 1) throw new DecodeError(CUT_SHORT);
  const binary = atob(text.replace(/-/g, '+').replace(/_/g, '/') + '==='.slice((text.length + 3) % 4));
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
  return bytes;
}

/** Inflates at most `limit` bytes; more, or a stream that does not end, is a DecodeError. */
export function boundedInflate(data: Uint8Array, limit: number): Uint8Array {
  const chunks: Uint8Array[] = [];
  let total = 0;
  let ended = false;
  const inflater = new Inflate((chunk, final) => {
    total += chunk.length;
    if (total > limit) throw new DecodeError(`it unpacks to more than ${limit} bytes`);
    chunks.push(chunk);
    if (final) ended = true;
  });
  try {
    for (let i = 0; i < data.length; i += INFLATE_CHUNK) {
      inflater.push(data.subarray(i, i + INFLATE_CHUNK), i + INFLATE_CHUNK >= data.length);
    }
    if (data.length === 0) inflater.push(new Uint8Array(0), true);
  } catch (error) {
    if (error instanceof DecodeError) throw error;
    // fflate's code 0 is "unexpected EOF": the usual end of a link cut short when pasted.
    if ((error as { code?: unknown } | null)?.code === 0) throw new DecodeError(DATA_CUT_SHORT);
    throw new DecodeError('its data is damaged (it does not unpack)');
  }
  if (!ended) throw new DecodeError(DATA_CUT_SHORT);
  const out = new Uint8Array(total);
  let at = 0;
  for (const chunk of chunks) {
    out.set(chunk, at);
    at += chunk.length;
  }
  return out;
}

/** The packed style and its CRC-32 after it (raw deflate has no check of its own, so a changed character could otherwise decode to a different style). */
function withCheck(packed: Uint8Array): Uint8Array {
  const out = new Uint8Array(packed.length + 4);
  out.set(packed);
  new DataView(out.buffer).setUint32(packed.length, crc32(packed), true);
  return out;
}

function verified(data: Uint8Array): Uint8Array {
  if (data.length < 4) throw new DecodeError(DATA_CUT_SHORT);
  const packed = data.subarray(0, data.length - 4);
  const expected = new DataView(data.buffer, data.byteOffset + data.length - 4, 4).getUint32(0, true);
  if (crc32(packed) !== expected) throw new DecodeError('it has been changed or damaged on the way (its check does not match)');
  return packed;
}

/** The fragment (without '#') that carries `style`. */
export function shareFragment(style: HairStyle, head: HeadMesh): string {
  return `${LINK_KEY}=${ENVELOPE_VERSION}.${toBase64Url(deflateSync(withCheck(packStyle(style, head)), { level: 9 }))}`;
}

/** Whether a fragment (with or without '#') is meant to carry a style. */

/** Reads a share link's fragment (with or without '#') into a validated style, or says what is wrong with it. */
export function readShareFragment(fragment: string, head: HeadMesh): ReadResult {
  const fail = (message: string): ReadResult => ({ ok: false, error: { path: '', message: `This link does not hold a style that can be opened: ${message}.` } });
  try {
    if (typeof fragment !== 'string') return fail('it is not text');
    const body = fragment.replace(/^#/, '');
    if (!body.startsWith(`${LINK_KEY}=`)) return fail('it has no style in it');
    if (body.length > IO_LIMITS.linkChars + 8) return fail(`it is longer than ${IO_LIMITS.linkChars} characters`);
    const value = body.slice(LINK_KEY.length + 1);
    const dot = value.indexOf('.');
    if (dot < 0) return fail('its version is missing');
    const version = value.slice(0, dot);
    const layout = Object.prototype.hasOwnProperty.call(LAYOUTS, version) ? LAYOUTS[version] : undefined;
    if (layout === undefined) {
      return /^\d{1,6}$/.test(version) && Number(version) > Number(ENVELOPE_VERSION)
        ? fail(`it was made by a newer version of the studio (link version ${version}); update the studio to open it`)
        : fail(`its version "${version.slice(0, 12)}" is not one the studio knows`);
    }
    const packed = verified(boundedInflate(fromBase64Url(value.slice(dot + 1)), IO_LIMITS.linkInflatedBytes));
    const raw = unpackStyle(packed, head, layout);
    const checked = checkRawStyle(raw, head);
    if (!checked.ok) return fail(checked.error.message);
    return checked;
  } catch (error) {
    if (error instanceof DecodeError) return fail(error.message);
    return fail(`it could not be read (${error instanceof Error ? error.message : String(error)})`.slice(0, 300));
  }
}
