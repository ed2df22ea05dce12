import { readFileSync } from 'node:fs';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { readShareFragment, shareFragment } from '../../src/io/shareLink';
import { readStyleText } from '../../src/io/readStyle';
import { median, type BenchResults } from '../table';
import { fullScalpStyle } from './fullScalpStyle';

/** A typical address in front of the fragment: what a person pastes is the whole URL. */
export const SHARE_ORIGIN = 'https://hairstudio.app/';

/** Bytes of the whole share URL of each built-in style and of a 100-wisp, whole-scalp style; encode and decode times. */
export function benchShareLinks(head: HeadMesh): { results: BenchResults; notes: Record<string, string> } {
  const results: BenchResults = {};
  const notes: Record<string, string> = {};
  const bytes = (fragment: string): number => new TextEncoder().encode(`${SHARE_ORIGIN}#${fragment}`).length;

  const full = fullScalpStyle(head);
  const fragment = shareFragment(full, head);
  const back = readShareFragment(fragment, head);
  if (!back.ok || JSON.stringify(back.style) !== JSON.stringify(full)) throw new Error('the 100-wisp share link does not round-trip');
  results['share.url_bytes_100wisps'] = bytes(fragment);
  notes['share.url_bytes_100wisps'] = `whole URL, 100 wisps covering the scalp, 6 control points each; goal <= 8192`;
  const encode: number[] = [];
  const decode: number[] = [];
  for (let i = 0; i < 7; i++) {
    let t = performance.now();
    shareFragment(full, head);
    encode.push(performance.now() - t);
    t = performance.now();
    readShareFragment(fragment, head);
    decode.push(performance.now() - t);
  }
  results['share.encode_100wisps_ms'] = median(encode);
  results['share.decode_100wisps_ms'] = median(decode);
  notes['share.encode_100wisps_ms'] = 'making that link, median of 7';
  notes['share.decode_100wisps_ms'] = 'reading it back, validation included, median of 7';

  const index = JSON.parse(readFileSync('public/styles/index.json', 'utf8')) as Array<{ id: string; file: string }>;
  for (const { id, file } of index) {
    const read = readStyleText(readFileSync(`public/styles/${file}`, 'utf8'), head, file);
    if (!read.ok) throw new Error(read.error.message);
    const key = `share.url_bytes_${id.replace(/-/g, '_')}`;
    results[key] = bytes(shareFragment(read.style, head));
    notes[key] = `whole URL of the built-in style ${id}`;
  }
  return { results, notes };
}
