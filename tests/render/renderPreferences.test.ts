import { describe, expect, it } from 'vitest';
import { loadRenderPreferences, saveRenderPreferences } from '../../src/render/renderPreferences';
import { DEFAULT_RENDER_SETTINGS, type RenderSettings } from '../../src/render/StudioScene';

const storage = (text: string | null) => ({ getItem: () => text });

describe('remembered render settings', () => {
  it('round-trip through storage', () => {
    const saved: RenderSettings = {
      shading: 'marschner',
      shadows: false,
      placement: 'deep',
      build: 'four-pass',
      antiAliasing: 'msaa4',
      keyLight: { azimuth: 1, elevation: -0.2 },
    };
    let text = '';
    saveRenderPreferences(saved, { setItem: (_k, v) => (text = v) });
    expect(loadRenderPreferences(storage(text))).toEqual(saved);
  });

  it('fall back field by field when the saved values are unknown or malformed', () => {
    const loaded = loadRenderPreferences(storage(JSON.stringify({ shading: 'phong', shadows: 'yes', antiAliasing: 'msaa4', keyLight: { azimuth: 1e9, elevation: 0.3 } })));
    expect(loaded.shading).toBe(DEFAULT_RENDER_SETTINGS.shading);
    expect(loaded.shadows).toBe(DEFAULT_RENDER_SETTINGS.shadows);
    expect(loaded.antiAliasing).toBe('msaa4');
    expect(loaded.keyLight).toEqual({ azimuth: DEFAULT_RENDER_SETTINGS.keyLight.azimuth, elevation: 0.3 });
  });

  it('ignore text that is not JSON, too long, or missing', () => {
    for (const text of ['{', 'x'.repeat(5000), null, '42', 'null']) expect(loadRenderPreferences(storage(text))).toEqual(DEFAULT_RENDER_SETTINGS);
  });

  it('survive storage that throws', () => {
    expect(loadRenderPreferences({ getItem: () => { throw new Error('denied'); } })).toEqual(DEFAULT_RENDER_SETTINGS);
    expect(() => saveRenderPreferences(DEFAULT_RENDER_SETTINGS, { setItem: () => { throw new Error('full'); } })).not.toThrow();
  });
});
