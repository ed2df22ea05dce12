import { planeCutIndex, planePatch } from '../model/cutPlane';
import type { HairStyle, Vec3, Wisp } from '../model/HairStyle';
import type { CutModifier } from '../model/modifiers';
import type { EditorState } from './EditorState';
import { keyStrandSamples } from './ownership';
import type { CutPlaneGizmo } from './tools/Tool';

/** Bounds of a wisp's strands as drawn (m), or null where none are. */
export type WispBounds = (wispId: string) => { readonly min: Vec3; readonly max: Vec3 } | null;

/**
 * The cut-plane gizmo over the first selected wisp, when the Style tool is
 * on and that wisp has a cut in plane mode (the one `state.cutIndex` names,
 * else its last), sized to the wisp (its key strand and its strands as
 * drawn) and never much smaller on screen than the arrow along its normal.
 * `arrowLength`: metres that arrow spans on screen at a point now.
 */
export function cutPlaneGizmo(doc: HairStyle, state: EditorState, bounds: WispBounds | undefined, arrowLength: (at: Vec3) => number): CutPlaneGizmo | null {
  if (state.tool !== 'style' || !state.wisp) return null;
  const wisp = doc.wisps.find((w) => w.id === state.wisp);
  if (!wisp) return null;
  const index = planeCutIndex(wisp.modifiers, state.cutIndex);
  if (index === null) return null;
  const { plane } = wisp.modifiers[index] as CutModifier;
  const fitted = planePatch(plane, wispBox(wisp, bounds?.(wisp.id) ?? null));
  const length = arrowLength(fitted.centre);
  // However small the wisp looks, the edge handles keep clear of the centre's.
  const least = MIN_HALF_OF_ARROW * length;
  const patch = { ...fitted, halfU: Math.max(fitted.halfU, least), halfV: Math.max(fitted.halfV, least) };
  return { index, plane, patch, length };
}

/** The patch spans at least this share of the arrow's screen length either side of its centre. */
const MIN_HALF_OF_ARROW = 0.6;

/** The box round a wisp's key strand and, where it is drawn, its strands (which a cut shortens, the key strand never). */
function wispBox(wisp: Wisp, drawn: { readonly min: Vec3; readonly max: Vec3 } | null): { min: Vec3; max: Vec3 } {
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  const points = drawn ? [...keyStrandSamples(wisp), drawn.min, drawn.max] : keyStrandSamples(wisp);
  for (const p of points) {
    for (let k = 0; k < 3; k++) {
      min[k] = Math.min(min[k]!, p[k]!);
      max[k] = Math.max(max[k]!, p[k]!);
    }
  }
  return { min: [min[0]!, min[1]!, min[2]!], max: [max[0]!, max[1]!, max[2]!] };
}
