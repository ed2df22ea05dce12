import { describe, expect, it } from 'vitest';
import { importedHeadId, readHeadRecord, type HeadRecord } from '../../../src/io/head/headRecord';
import { encodeSession, sessionHead } from '../../../src/io/savedSession';
import { emptyStyle } from '../../../src/model/HairStyle';

function tetrahedron(): HeadRecord {
  const positions = Float32Array.from([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]);
  const indices = Uint32Array.from([0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3]);
  return { format: 'hair-studio-head', version: 1, id: importedHeadId({ positions, indices }), name: 'tetra.obj', positions, indices, scalp: Uint8Array.from([1, 1, 0, 0]) };
}

describe('head records', () => {
  it('names a mesh by its content', () => {
    const a = tetrahedron();
    expect(a.id).toMatch(/^imported-[0-9a-f]{8}$/);
    const moved = Float32Array.from(a.positions);
    moved[0] = 0.5;
    expect(importedHeadId({ positions: moved, indices: a.indices })).not.toBe(a.id);
  });

  it('keeps how the mesh is stood up: another orientation is another head, named so, and a record says which it is', () => {
    const upright = tetrahedron();
    const zUp: HeadRecord = { ...upright, id: importedHeadId(upright, { up: '+z', turn: 90 }), orientation: { up: '+z', turn: 90 } };
    expect(zUp.id).toBe(`${upright.id}-pz90`);
    expect(importedHeadId(upright, { up: '+y', turn: 180 })).toBe(`${upright.id}-y180`);
    expect(importedHeadId(upright, { up: '+y', turn: 0 })).toBe(upright.id);
    expect(readHeadRecord(zUp)).toEqual({ ok: true, record: zUp });
    // A record kept before there was a choice has no orientation: upright.
    expect(readHeadRecord(upright)).toEqual({ ok: true, record: upright });
    for (const orientation of [{ up: 'up', turn: 0 }, { up: '+z', turn: 45 }, null]) {
      const read = readHeadRecord({ ...zUp, orientation });
      expect(read.ok).toBe(false);
      if (!read.ok) expect(read.message).toMatch(/orientation is not an up axis and a turn/);
    }
    // The orientation and the id must agree, as the mesh and the id must.
    const read = readHeadRecord({ ...zUp, orientation: { up: '-x', turn: 90 } });
    expect(read.ok).toBe(false);
  });

  it('keeps a size and shift asked for: another head, named so, read back only within the limits and as its id says', () => {
    const upright = tetrahedron();
    const adjust = { size: 1.25, raise: -0.012, forward: 0.0035 };
    const sized: HeadRecord = { ...upright, id: importedHeadId(upright, undefined, adjust), adjust };
    expect(sized.id).toBe(`${upright.id}-a1250_-120_35`);
    expect(importedHeadId(upright, undefined, { size: 1, raise: 0, forward: 0 })).toBe(upright.id);
    expect(readHeadRecord(sized)).toEqual({ ok: true, record: sized });
    for (const wrong of [{ size: 3, raise: 0, forward: 0 }, { size: 1, raise: 0.5, forward: 0 }, { size: Number.NaN, raise: 0, forward: 0 }, { size: '1', raise: 0, forward: 0 }, { size: 1.00001, raise: 0, forward: 0 }, null]) {
      const read = readHeadRecord({ ...sized, adjust: wrong });
      expect(read.ok, JSON.stringify(wrong)).toBe(false);
      if (!read.ok) expect(read.message).toMatch(/size and shift are not numbers within their limits/);
    }
    const read = readHeadRecord({ ...sized, adjust: { ...adjust, size: 1.5 } });
    expect(read.ok).toBe(false);
    if (!read.ok) expect(read.message).toMatch(/does not match its id/);
  });

  it('reads a good record back and refuses a changed or broken one with a reason', () => {
    const good = tetrahedron();
    expect(readHeadRecord(good)).toEqual({ ok: true, record: good });
    const cases: Array<[unknown, RegExp]> = [
      [null, /not a record/],
      [{ ...good, format: 'other' }, /not a head record/],
      [{ ...good, id: 'mannequin' }, /id/],
      [{ ...good, positions: [0, 0, 0] }, /vertices/],
      [{ ...good, indices: Uint32Array.from([0, 1, 9]) }, /names a vertex/],
      [{ ...good, positions: Float32Array.from([NaN, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]) }, /vertex 0/],
      [{ ...good, scalp: Uint8Array.from([2]) }, /scalp/],
      [{ ...good, positions: Float32Array.from([0, 0, 0, 2, 0, 0, 0, 1, 0, 0, 0, 1]) }, /does not match its id/],
    ];
    for (const [value, message] of cases) {
      const read = readHeadRecord(value);
      expect(read.ok).toBe(false);
      if (!read.ok) expect(read.message).toMatch(message);
    }
  });

  it('tells the head a kept session was made on, without reading the rest', () => {
    const style = emptyStyle({ id: 'imported-0123abcd', version: 1 }, 'On a scan');
    const text = encodeSession({ history: { current: style, undo: [], redo: [] }, unsaved: false, savedAt: 1 });
    expect(sessionHead(text)).toEqual({ id: 'imported-0123abcd', version: 1 });
    expect(sessionHead('not json')).toBeNull();
    expect(sessionHead(42)).toBeNull();
    expect(sessionHead('{"docs":[{"meta":5}],"current":0,"parts":{"meta":[]}}')).toBeNull();
  });
});
