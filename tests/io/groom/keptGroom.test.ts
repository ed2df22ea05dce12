import { describe, expect, it } from 'vitest';
import { readKeptGroomFile, readKeptGroomView } from '../../../src/io/groom/keptGroom';

const placement = { scale: 0.001, offset: [0, 0.02, -0.01], up: '+y', turn: 0, unit: 'mm' };
const view = { headId: 'mannequin', placement, widthScale: 1.5, widthChosen: false, styledShown: true };

describe('the kept groom, read back from storage', () => {
  it('reads a file record and a view record as they were written', () => {
    const blob = new Blob([new Uint8Array([1, 2, 3])]);
    expect(readKeptGroomFile({ name: 'cap.hair', blob })).toEqual({ ok: true, value: { name: 'cap.hair', blob } });
    expect(readKeptGroomView(view)).toEqual({ ok: true, value: view });
    const framed = { ...view, placement: { ...placement, frame: Array.from({ length: 16 }, (_, i) => (i % 5 === 0 ? 1 : 0)) } };
    expect(readKeptGroomView(framed)).toEqual({ ok: true, value: framed });
  });

  it('refuses what does not fit, saying what', () => {
    const blob = new Blob([]);
    for (const [bad, why] of [
      [null, /not a record/],
      [{ name: '', blob }, /name/],
      [{ name: 'x'.repeat(300), blob }, /name/],
      [{ name: 'cap.hair', blob: 'bytes' }, /no file/],
      [{ name: 'cap.hair', bytes: new Uint8Array(3) }, /no file/],
    ] as const) {
      const read = readKeptGroomFile(bad);
      expect(read.ok).toBe(false);
      if (!read.ok) expect(read.message).toMatch(why);
    }
    for (const [bad, why] of [
      [[], /not a record/],
      [{ ...view, headId: 3 }, /no head/],
      [{ ...view, widthScale: 0 }, /width scale/],
      [{ ...view, widthScale: Number.NaN }, /width scale/],
      [{ ...view, styledShown: 'yes' }, /style view/],
      [{ ...view, placement: null }, /no placement/],
      [{ ...view, placement: { ...placement, scale: -1 } }, /scale/],
      [{ ...view, placement: { ...placement, scale: Infinity } }, /scale/],
      [{ ...view, placement: { ...placement, offset: [0, 0] } }, /offset/],
      [{ ...view, placement: { ...placement, offset: [0, 0, 1e300] } }, /offset/],
      [{ ...view, placement: { ...placement, up: 'up' } }, /up axis/],
      [{ ...view, placement: { ...placement, turn: '90' } }, /turn/],
      [{ ...view, placement: { ...placement, unit: 'furlong' } }, /unit/],
      [{ ...view, placement: { ...placement, unit: 'constructor' } }, /unit/],
      [{ ...view, placement: { ...placement, frame: [1, 0, 0] } }, /frame/],
    ] as const) {
      const read = readKeptGroomView(bad);
      expect(read.ok, JSON.stringify(bad)).toBe(false);
      if (!read.ok) expect(read.message).toMatch(why);
    }
  });
});
