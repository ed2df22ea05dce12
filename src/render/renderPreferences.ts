import { ANTI_ALIASING, type AntiAliasing } from './post/FramePipeline';
import { DEFAULT_RENDER_SETTINGS, HAIR_SHADINGS, type HairShading, type RenderSettings } from './StudioScene';

const KEY = 'hair-studio.render.v1';

/** Reads the remembered render settings; anything missing or malformed falls back to the default. */
export function loadRenderPreferences(storage: Pick<Storage, 'getItem'> | null = safeStorage()): RenderSettings {
  const d = DEFAULT_RENDER_SETTINGS;
  let raw: unknown;
  try {
    const text = storage?.getItem(KEY);
    if (!text || text.length > 2000) return d;
    raw = JSON.parse(text);
  } catch {
    return d;
  }
  if (typeof raw !== 'object' || raw === null) return d;
  const r = raw as Record<string, unknown>;
  const finite = (v: unknown, min: number, max: number, fallback: number): number =>
    typeof v === 'number' && Number.isFinite(v) && v >= min && v <= max ? v : fallback;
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

export function saveRenderPreferences(settings: RenderSettings, storage: Pick<Storage, 'setItem'> | null = safeStorage()): void {
  try {
    storage?.setItem(KEY, JSON.stringify(settings));
  } catch {
    // Storage full or disabled: the settings simply are not remembered.
  }
}

function safeStorage(): Storage | null {
  try {
    return typeof localStorage === 'undefined' ? null : localStorage;
  } catch {
    return null;
  }
}
