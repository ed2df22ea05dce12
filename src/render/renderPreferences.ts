import { numberWithin, readPreferenceObject, safeStorage, writePreference, type PreferenceReader, type PreferenceWriter } from '../io/preferenceStorage';
import { ANTI_ALIASING, type AntiAliasing } from './post/FramePipeline';
import { DEFAULT_RENDER_SETTINGS, HAIR_SHADINGS, type HairShading, type RenderSettings } from './StudioScene';

const KEY = 'hair-studio.render.v1';

/** Reads the remembered render settings; anything missing or malformed falls back to the default. */
export function loadRenderPreferences(storage: PreferenceReader | null = safeStorage()): RenderSettings {
  const d = DEFAULT_RENDER_SETTINGS;
  const r = readPreferenceObject(storage, KEY, 2000);
  if (!r) return d;
  const finite = (v: unknown, min: number, max: number, fallback: number): number => numberWithin(v, min, max) ?? fallback;
  const light = typeof r.keyLight === 'object' && r.keyLight !== null ? (r.keyLight as Record<string, unknown>) : {};
  return {
    shading: HAIR_SHADINGS.includes(r.shading as HairShading) ? (r.shading as HairShading) : d.shading,
    shadows: typeof r.shadows === 'boolean' ? r.shadows : d.shadows,
    placement: r.placement === 'deep' || r.placement === 'uniform' ? r.placement : d.placement,
    build: r.build === 'mrt' || r.build === 'four-pass' ? r.build : d.build,
    antiAliasing: ANTI_ALIASING.includes(r.antiAliasing as AntiAliasing) ? (r.antiAliasing as AntiAliasing) : d.antiAliasing,
    keyLight: {
      azimuth: finite(light.azimuth, -Math.PI * 2, Math.PI * 2, d.keyLight.azimuth),
      elevation: finite(light.elevation, -Math.PI / 2, Math.PI / 2, d.keyLight.elevation),
    },
  };
}

export function saveRenderPreferences(settings: RenderSettings, storage: PreferenceWriter | null = safeStorage()): void {
  writePreference(storage, KEY, JSON.stringify(settings));
}
