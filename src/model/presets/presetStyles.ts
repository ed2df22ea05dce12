import type { HeadMesh } from '../../geometry/head/HeadMesh';
import { hash32, Random } from '../../geometry/random';
import { rotationMinimizingFrames } from '../../geometry/spline/rotationMinimizingFrames';
import { DEFAULT_HAIR, emptyStyle, type HairStyle, type Vec3, type WispParams } from '../HairStyle';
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
  );
  return { ...emptyStyle(head, 'Smooth medium length'), hair: { ...DEFAULT_HAIR, colour: '#5a3a22', pointsPerStrand: 24 }, wisps };
}

/**
 * Curly short (the paper's figure 10, left): short hair standing a little
 * off the head, each wisp wound into a helix of a few turns, the curl's
 * phase varied from wisp to wisp.
 */
function curlyShort(head: HeadMesh): HairStyle {
  const params: WispParams = { maxOffset: 0.0018, offsetGrowth: 0.8, lengthVariation: 0.2, distribution: 'linear-offset' };
  const centre: Vec3 = [0, 0.02, -0.01];
  const radius = 0.0055;
  const pitch = 0.017;
  const wisps = wispsOf(
    head,
    240,
    (triangle, index) => {
      const { root, normal } = anchor(head, triangle);
      // Shorter over the forehead, so the curls frame the face instead of covering the eyes.
      const fringe = Math.min(1, Math.max(0, (root[2] - 0.02) / 0.05));
      const path = traceStrandPath(head.distance, root, normal, {
        length: 0.065 - 0.025 * fringe,
        lift: 0.004,
        stiffness: 40,
        comb: (p) => {
          const out = [p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]];
          return [out[0]!, out[1]! - 0.06, out[2]! - 0.02];
        },
      });
      return curl(head, path, radius, pitch, new Random(hash32(7, index)).next() * 2 * Math.PI);
    },
    params,
  );
  return { ...emptyStyle(head, 'Curly short'), hair: { ...DEFAULT_HAIR, colour: '#2e1d14', pointsPerStrand: 48 }, wisps };
}

/** Winds a helix of the given radius and pitch around a path; four control points per turn. */
function curl(head: HeadMesh, path: readonly Vec3[], radius: number, pitch: number, phase: number): Vec3[] {
  const count = path.length;
  const positions = new Float64Array(count * 3);
  const tangents = new Float64Array(count * 3);
  path.forEach((p, i) => positions.set(p, i * 3));
  for (let i = 0; i < count; i++) {
    const a = path[Math.max(0, i - 1)]!;
    const b = path[Math.min(count - 1, i + 1)]!;
    const t = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    const l = Math.hypot(...(t as [number, number, number])) || 1;
    tangents.set([t[0]! / l, t[1]! / l, t[2]! / l], i * 3);
  }
  const { normals, binormals } = rotationMinimizingFrames(positions, tangents, count);
  const wound: Vec3[] = [];
  let travelled = 0;
  for (let i = 0; i < count; i++) {
    if (i > 0) {
      const a = path[i - 1]!;
      const b = path[i]!;
      travelled += Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    }
    // The curl opens over the first centimetre so the root stays put.
    const r = radius * Math.min(1, travelled / 0.01);
    const angle = phase + (2 * Math.PI * travelled) / pitch;
    const c = Math.cos(angle) * r;
    const s = Math.sin(angle) * r;
    wound.push([
      path[i]![0] + c * normals[i * 3]! + s * binormals[i * 3]!,
      path[i]![1] + c * normals[i * 3 + 1]! + s * binormals[i * 3 + 1]!,
      path[i]![2] + c * normals[i * 3 + 2]! + s * binormals[i * 3 + 2]!,
    ]);
  }
  const turns = travelled / pitch;
  const points = controlPointsAlong(wound, Math.max(6, Math.round(turns * 4) + 2));
  // Curls that dip toward the skin are lifted back out of it.
  return points.map((p, i) => (i === 0 ? p : liftOutOfHead(head, p, 0.003)));
}
