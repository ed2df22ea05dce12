import { profileValue } from '../geometry/strands/modifiers/ModifierSpec';
import type { Vec3 } from './HairStyle';

/**
 * A wisp's modifiers: non-destructive steps that shape its member strands
 * after the paper's offsets (clump, curl, wave, frizz, cut) or how they are
 * drawn (taper), applied in the order of the wisp's stack. A person shapes a
 * few key strands and lets the stack make the detail, as groomers do with
 * Blender's hair nodes or XGen's modifiers. Lengths are metres, like the
 * rest of the document; the panel shows millimetres and centimetres.
 */

/**
 * A strength along the strand, root (0) to tip (1): 2 to 5 knots
 * [at, value], `at` rising, values 0..1, straight between knots and flat
 * beyond the first and last.
 */
export type Profile = readonly (readonly [at: number, value: number])[];

/** Members drawn toward the key strand: `amount` × the profile (1 puts them on it), each wisp up to `variation` less. */
export interface ClumpModifier {
  readonly type: 'clump';
  readonly amount: number;
  readonly variation: number;
  readonly profile: Profile;
}

/** A helix around each member's path: `radius` (m) × the profile, faded in over `fadeIn` (m) from the root. */
export interface CurlModifier {
  readonly type: 'curl';
  readonly radius: number;
  /** Turns per 10 cm of strand. */
  readonly turnsPer10cm: number;
  /** 0..1: how far the members' phases spread around the wisp's own (random) phase; 0 curls them in step, as a ringlet. */
  readonly phaseSpread: number;
  readonly fadeIn: number;
  readonly profile: Profile;
}

/** A planar wave: `amplitude` (m) × the profile, one wave per `wavelength` (m), in the styling frame at `direction` degrees from the scalp normal about the strand. */
export interface WaveModifier {
  readonly type: 'wave';
  readonly amplitude: number;
  readonly wavelength: number;
  readonly direction: number;
  readonly profile: Profile;
}

/** Per-member noise: at most `amplitude` (m) × the profile, `frequency` bumps per 10 cm, on a `fraction` of the members. */
export interface FrizzModifier {
  readonly type: 'frizz';
  readonly amplitude: number;
  readonly frequency: number;
  readonly fraction: number;
  readonly profile: Profile;
}

/** A plane in head space: what lies on the side `normal` points to is cut away. */
export interface CutPlane {
  readonly origin: Vec3;
  readonly normal: Vec3;
}

/**
 * Members trimmed to `length` (m along the strand's path: what it measures
 * combed out, before curl, wave and frizz wind it, wherever the cut stands
 * in the stack), or where the strand, as the modifiers before the cut shape
 * it, crosses `plane` (a fringe cut straight across).
 */
export interface CutModifier {
  readonly type: 'cut';
  readonly mode: 'length' | 'plane';
  readonly length: number;
  readonly plane: CutPlane;
}

/** The strand's drawn width from root to tip, as a share of the style's strand width. */
export interface TaperModifier {
  readonly type: 'taper';
  readonly profile: Profile;
}

export type Modifier = ClumpModifier | CurlModifier | WaveModifier | FrizzModifier | CutModifier | TaperModifier;
export type ModifierType = Modifier['type'];

export const MODIFIER_TYPES: readonly ModifierType[] = ['clump', 'curl', 'wave', 'frizz', 'cut', 'taper'];

/** A number field of a modifier: its range (what the validator and the ops enforce) and how the panel shows it. */
export interface ModifierField {
  readonly min: number;
  readonly max: number;
  /** The panel shows value × scale in `unit`, stepped by `step` (shown units). */
  readonly scale: number;
  readonly unit: string;
  readonly step: number;
  readonly label: string;
}

const field = (min: number, max: number, label: string, unit = '', scale = 1, step = 0.01): ModifierField => ({ min, max, scale, unit, step, label });

/** Every number field of every modifier, with its limits: one table for the validator, the ops and the panel. */
export const MODIFIER_FIELDS = {
  clump: {
    amount: field(0, 1, 'amount'),
    variation: field(0, 1, 'variation'),
  },
  curl: {
    radius: field(0, 0.03, 'radius', 'mm', 1000, 0.1),
    turnsPer10cm: field(0, 20, 'turns / 10 cm', '', 1, 0.1),
    phaseSpread: field(0, 1, 'phase spread'),
    fadeIn: field(0, 0.2, 'fade in', 'cm', 100, 0.1),
  },
  wave: {
    amplitude: field(0, 0.03, 'amplitude', 'mm', 1000, 0.1),
    wavelength: field(0.005, 0.5, 'wavelength', 'cm', 100, 0.1),
    direction: field(-180, 180, 'direction', '°', 1, 1),
  },
  frizz: {
    amplitude: field(0, 0.01, 'amplitude', 'mm', 1000, 0.1),
    frequency: field(0, 20, 'bumps / 10 cm', '', 1, 0.1),
    fraction: field(0, 1, 'share of strands'),
  },
  cut: {
    length: field(0.002, 1, 'length', 'cm', 100, 0.1),
  },
  taper: {},
} as const satisfies Record<ModifierType, Record<string, ModifierField>>;

/** Which modifiers have a root-to-tip profile, and what its values mean. */
export const PROFILE_MEANING: Readonly<Record<ModifierType, string | null>> = {
  clump: 'strength',
  curl: 'radius',
  wave: 'amplitude',
  frizz: 'amplitude',
  cut: null,
  taper: 'width',
};

export const MIN_PROFILE_KNOTS = 2;
export const MAX_PROFILE_KNOTS = 5;
/** Modifiers in one stack (a wisp's, or the one new wisps start with). */
export const MAX_MODIFIERS = 8;

const rising: Profile = [
  [0, 0],
  [1, 1],
];
const flat: Profile = [
  [0, 1],
  [1, 1],
];

/** A modifier as the panel adds it: values that show what it does on a typical wisp. */
export function defaultModifier(type: ModifierType): Modifier {
  switch (type) {
    case 'clump':
      return { type, amount: 0.7, variation: 0.2, profile: rising };
    case 'curl':
      return { type, radius: 0.006, turnsPer10cm: 3, phaseSpread: 0.1, fadeIn: 0.02, profile: flat };
    case 'wave':
      return { type, amplitude: 0.006, wavelength: 0.06, direction: 90, profile: flat };
    case 'frizz':
      return { type, amplitude: 0.002, frequency: 8, fraction: 0.4, profile: rising };
    case 'cut':
      return { type, mode: 'length', length: 0.1, plane: { origin: [0, 0, 0], normal: [0, -1, 0] } };
    case 'taper':
      return { type, profile: [[0, 1], [1, 0.35]] };
  }
}

/** The profile's value at `at` (0 root … 1 tip): straight between knots, flat beyond the ends — the generator's own reading of it. */
export const profileAt: (profile: Profile, at: number) => number = profileValue;

/**
 * A stack as it reads on the other side of the symmetry plane (x = 0): a
 * cut plane reflected, a wave's direction turned the other way about the
 * strand (the styling frame's binormal flips with the mirror). The same
 * array comes back when nothing changes, so mirrored wisps share it.
 */
export function mirrorModifiers(stack: readonly Modifier[]): readonly Modifier[] {
  if (!stack.some((m) => m.type === 'cut' || (m.type === 'wave' && m.direction !== 0))) return stack;
  return stack.map((m): Modifier => {
    if (m.type === 'wave') return { ...m, direction: m.direction === 0 ? 0 : -m.direction };
    if (m.type === 'cut') {
      const { origin, normal } = m.plane;
      return { ...m, plane: { origin: [-origin[0], origin[1], origin[2]], normal: [-normal[0], normal[1], normal[2]] } };
    }
    return m;
  });
}

/** The width profile a stack draws its strands with: the last taper's (a later one overrides an earlier), or null for the style's default. */
export function drawnTaper(stack: readonly Modifier[]): Profile | null {
  for (let i = stack.length - 1; i >= 0; i--) {
    const m = stack[i]!;
    if (m.type === 'taper') return m.profile;
  }
  return null;
}

/** Whether two stacks hold the same modifiers (by value: stacks made apart can still be equal). */
export function sameStack(a: readonly Modifier[], b: readonly Modifier[]): boolean {
  return a === b || JSON.stringify(a) === JSON.stringify(b);
}
