import type { HeadMesh } from '../../geometry/head/HeadMesh';
import { DEFAULT_HAIR, emptyStyle, type HairStyle, type Vec3, type WispParams } from '../HairStyle';
import type { Modifier } from '../modifiers';
import { bobFringe } from './bobFringe';
import { fuzzy } from './fuzzy';
import { longStraight } from './longStraight';
import { anchor, liftOutOfHead, wispsOf } from './presetWisps';
import { shortCrop } from './shortCrop';
import { controlPointsAlong, traceStrandPath } from './traceStrandPath';

/** The built-in styles, made with the app's own model: wisps over the whole scalp, key strands combed by rule. */
export const PRESETS = {
  'smooth-medium': { name: 'Smooth medium length', build: smoothMedium },
  'curly-short': { name: 'Curly short', build: curlyShort },
  'long-straight': { name: 'Long straight', build: longStraight },
  'bob-fringe': { name: 'Bob with a fringe', build: bobFringe },
  fuzzy: { name: 'Fuzzy', build: fuzzy },
  'short-crop': { name: 'Short crop', build: shortCrop },
} as const;

export type PresetId = keyof typeof PRESETS;

/**
 * Smooth medium length (the paper's figure 10, right): parted in the
 * middle, combed down and away from the part over the head, falling to a
 * hem at the jaw; front hair sweeps back so the face stays clear.
 */
function smoothMedium(head: HeadMesh): HairStyle {
  const params: WispParams = { maxOffset: 0.0025, offsetGrowth: 1.2, lengthVariation: 0.08, distribution: 'linear-offset' };
  const wisps = wispsOf(
    head,
    160,
    (triangle) => {
      const { root, normal } = anchor(head, triangle);
      const side = root[0] >= 0 ? 1 : -1;
      // Hair in front of the ears sweeps back over them, so the face stays clear.
      const back = 0.15 + 1.6 * Math.min(1, Math.max(0, (root[2] + 0.02) / 0.09));
      const path = traceStrandPath(head.distance, root, normal, {
        length: 0.3,
        lift: 0.006,
        hemY: -0.105,
        comb: (p) => {
          const onTop = Math.min(1, Math.max(0, (p[1] - 0.01) / 0.08));
          return [side * (0.25 + 1.1 * onTop), -1, -back];
        },
      });
      return controlPointsAlong(path, 7);
    },
    params,
    [{ type: 'clump', amount: 0.35, variation: 0.4, profile: [[0, 0], [0.4, 0.3], [1, 1]] }],
  );
  return { ...emptyStyle(head, 'Smooth medium length'), hair: { ...DEFAULT_HAIR, colour: '#5a3a22', pointsPerStrand: 24 }, wisps };
}

/**
 * Curly short (the paper's figure 10, left): short hair standing a little
 * off the head, each wisp wound into ringlets by a curl modifier on a
 * five-point key strand (the curl's phase is drawn per wisp, its members
 * nearly in step), clumped toward the tips so every wisp reads as one curl.
 */
function curlyShort(head: HeadMesh): HairStyle {
  const params: WispParams = { maxOffset: 0.0018, offsetGrowth: 0.8, lengthVariation: 0.2, distribution: 'linear-offset' };
  const centre: Vec3 = [0, 0.02, -0.01];
  const modifiers: Modifier[] = [
    { type: 'clump', amount: 0.45, variation: 0.3, profile: [[0, 0], [1, 1]] },
    { type: 'curl', radius: 0.0055, turnsPer10cm: 5.9, phaseSpread: 0.08, fadeIn: 0.01, profile: [[0, 1], [1, 1]] },
  ];
  const wisps = wispsOf(
    head,
    240,
    (triangle) => {
      const { root, normal } = anchor(head, triangle);
      // Shorter over the forehead, so the curls frame the face instead of covering the eyes.
      const fringe = Math.min(1, Math.max(0, (root[2] - 0.02) / 0.05));
      const path = traceStrandPath(head.distance, root, normal, {
        length: 0.065 - 0.025 * fringe,
        // Lifted clear of the skin by more than the curl's radius, so the ringlets stand off the head.
        lift: 0.009,
        stiffness: 40,
        comb: (p) => {
          const out = [p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]];
          return [out[0]!, out[1]! - 0.06, out[2]! - 0.02];
        },
      });
      return controlPointsAlong(path, 5).map((p, i) => (i === 0 ? p : liftOutOfHead(head, p, 0.008)));
    },
    params,
    modifiers,
  );
  return { ...emptyStyle(head, 'Curly short'), hair: { ...DEFAULT_HAIR, colour: '#2e1d14', pointsPerStrand: 40 }, wisps };
}
