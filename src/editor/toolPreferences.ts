import { ROOT_FALLOFFS, type RootFalloff } from '../model/ops/brushes/BrushDab';
import { numberWithin, readPreferenceObject, safeStorage, writePreference, type PreferenceReader, type PreferenceWriter } from '../io/preferenceStorage';
import { BRUSH_METRES, BRUSH_PIXELS, BRUSH_RADIUS_UNITS, type BrushRadiusUnit } from '../model/ops/brushes/brushSize';
import type { EditorState } from './EditorState';

const KEY = 'hair-studio.tools.v1';

/** cm²: the wisp sizes Fill and the Add brush offer (4 cm² covers the mannequin's scalp with about 180 wisps). */
export const FILL_SIZES: readonly number[] = [1, 2, 4, 8, 16];

/** The brush and Fill settings a person sets once and expects to find again after a reload. */
export interface ToolPreferences {
  readonly brushRadiusUnit: BrushRadiusUnit;
  readonly brushPixels: number;
  readonly brushRadius: number;
  readonly brushStrength: number;
  readonly brushFalloff: RootFalloff;
  readonly brushDensity: number;
  readonly fillArea: number;
}

/** Strands per cm² the density brush may paint (the panel's range). */
const DENSITY = { min: 0, max: 400 };

/**
 * The remembered settings that are valid, each on its own (a bad one is
 * left out and keeps its default); nothing when nothing is stored or it
 * is not a small JSON object.
 */
export function loadToolPreferences(storage: PreferenceReader | null = safeStorage()): Partial<ToolPreferences> {
  const r = readPreferenceObject(storage, KEY, 1000);
  if (!r) return {};
  const out: { -readonly [K in keyof ToolPreferences]?: ToolPreferences[K] } = {};
  if (BRUSH_RADIUS_UNITS.includes(r.brushRadiusUnit as BrushRadiusUnit)) out.brushRadiusUnit = r.brushRadiusUnit as BrushRadiusUnit;
  const pixels = numberWithin(r.brushPixels, BRUSH_PIXELS.min, BRUSH_PIXELS.max);
  if (pixels !== undefined) out.brushPixels = pixels;
  const radius = numberWithin(r.brushRadius, BRUSH_METRES.min, BRUSH_METRES.max);
  if (radius !== undefined) out.brushRadius = radius;
  const strength = numberWithin(r.brushStrength, 0, 1);
  if (strength !== undefined) out.brushStrength = strength;
  if (ROOT_FALLOFFS.includes(r.brushFalloff as RootFalloff)) out.brushFalloff = r.brushFalloff as RootFalloff;
  const density = numberWithin(r.brushDensity, DENSITY.min, DENSITY.max);
  if (density !== undefined) out.brushDensity = density;
  if (typeof r.fillArea === 'number' && FILL_SIZES.includes(r.fillArea)) out.fillArea = r.fillArea;
  return out;
}

export function toolPreferencesOf(state: EditorState): ToolPreferences {
  return {
    brushRadiusUnit: state.brushRadiusUnit,
    brushPixels: state.brushPixels,
    brushRadius: state.brushRadius,
    brushStrength: state.brushStrength,
    brushFalloff: state.brushFalloff,
    brushDensity: state.brushDensity,
    fillArea: state.fillArea,
  };
}

/**
 * Gives the editor the remembered settings, then remembers them whenever
 * they change (the editor's state changes far more often: only a change of
 * these writes). Returns what stops remembering.
 */
export function rememberToolPreferences(state: EditorState, storage: (PreferenceReader & PreferenceWriter) | null = safeStorage()): () => void {
  Object.assign(state, loadToolPreferences(storage));
  let saved = JSON.stringify(toolPreferencesOf(state));
  return state.subscribe(() => {
    const now = JSON.stringify(toolPreferencesOf(state));
    if (now === saved) return;
    saved = now;
    writePreference(storage, KEY, now);
  });
}
