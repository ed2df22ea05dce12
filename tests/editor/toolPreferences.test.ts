import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { EditorState } from '../../src/editor/EditorState';
import { loadToolPreferences, rememberToolPreferences, toolPreferencesOf } from '../../src/editor/toolPreferences';

/** A Storage stand-in: a map, optionally refusing writes as a full or disabled one does. */
function memory(refuse = false) {
  const items = new Map<string, string>();
  return {
    items,
    getItem: (k: string) => items.get(k) ?? null,
    setItem: (k: string, v: string) => {
      if (refuse) throw new Error('QuotaExceededError');
      items.set(k, v);
    },
  };
}

describe('the brush and Fill settings across reloads', () => {
  it('come back as they were set', () => {
    const storage = memory();
    const first = new EditorState();
    rememberToolPreferences(first, storage);
    first.brushRadiusUnit = 'scene';
    first.brushPixels = 36;
    first.brushRadius = 0.0125;
    first.brushStrength = 0.8;
    first.brushFalloff = 'none';
    first.brushDensity = 220;
    first.fillArea = 8;
    first.changed();
    const next = new EditorState();
    rememberToolPreferences(next, storage);
    expect(toolPreferencesOf(next)).toEqual({ brushRadiusUnit: 'scene', brushPixels: 36, brushRadius: 0.0125, brushStrength: 0.8, brushFalloff: 'none', brushDensity: 220, fillArea: 8 });
  });

  it('keep the defaults where nothing, or something broken, is stored', () => {
    const defaults = toolPreferencesOf(new EditorState());
    for (const text of [null, '', 'not json', '[1,2]', 'null', '"x"', '{}', 'x'.repeat(2000)]) {
      const storage = memory();
      if (text !== null) storage.items.set('hair-studio.tools.v1', text);
      const state = new EditorState();
      rememberToolPreferences(state, storage);
      expect(toolPreferencesOf(state), String(text).slice(0, 20)).toEqual(defaults);
    }
  });

  it('take each valid setting on its own and leave out the bad ones', () => {
    const storage = memory();
    storage.items.set('hair-studio.tools.v1', JSON.stringify({ brushRadiusUnit: 'feet', brushPixels: 30, brushRadius: 3, brushStrength: 0.25, brushFalloff: 'sideways', brushDensity: -5, fillArea: 4 }));
    expect(loadToolPreferences(storage)).toEqual({ brushPixels: 30, brushStrength: 0.25, fillArea: 4 });
  });

  it('never give a value out of range, whatever is stored', () => {
    fc.assert(
      fc.property(fc.oneof(fc.json(), fc.jsonValue().map((v) => JSON.stringify({ brushRadiusUnit: v, brushPixels: v, brushRadius: v, brushStrength: v, brushFalloff: v, brushDensity: v, fillArea: v }))), (text) => {
        const storage = memory();
        storage.items.set('hair-studio.tools.v1', text);
        const p = loadToolPreferences(storage);
        if (p.brushRadius !== undefined) expect(p.brushRadius >= 0.0005 && p.brushRadius <= 0.05).toBe(true);
        if (p.brushPixels !== undefined) expect(p.brushPixels >= 2 && p.brushPixels <= 400).toBe(true);
        if (p.brushRadiusUnit !== undefined) expect(['view', 'scene']).toContain(p.brushRadiusUnit);
        if (p.brushStrength !== undefined) expect(p.brushStrength >= 0 && p.brushStrength <= 1).toBe(true);
        if (p.brushFalloff !== undefined) expect(['smooth', 'linear', 'none']).toContain(p.brushFalloff);
        if (p.brushDensity !== undefined) expect(p.brushDensity >= 0 && p.brushDensity <= 400).toBe(true);
        if (p.fillArea !== undefined) expect([1, 2, 4, 8, 16]).toContain(p.fillArea);
      }),
    );
  });

  it('are only written when they change, and a storage that refuses writes changes nothing else', () => {
    const storage = memory();
    const writes: string[] = [];
    const counting = {
      getItem: storage.getItem,
      setItem: (k: string, v: string) => {
        writes.push(v);
        storage.setItem(k, v);
      },
    };
    const state = new EditorState();
    rememberToolPreferences(state, counting);
    state.changed();
    state.symmetry = true;
    state.changed();
    expect(writes).toHaveLength(0);
    state.brushStrength = 0.9;
    state.changed();
    expect(writes).toHaveLength(1);
    const full = new EditorState();
    rememberToolPreferences(full, memory(true));
    full.brushStrength = 0.3;
    expect(() => full.changed()).not.toThrow();
    expect(full.brushStrength).toBe(0.3);
  });
});
