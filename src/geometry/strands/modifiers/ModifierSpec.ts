/**
 * The modifiers as the strand generator reads them: the same shapes as the
 * style document's (model/modifiers.ts), declared here so geometry needs
 * nothing above it. Lengths in metres.
 */

/** Knots [at, value], `at` rising over 0..1 (root … tip). */
export type ProfileSpec = readonly (readonly [number, number])[];

export type ModifierSpec =
  | { readonly type: 'clump'; readonly amount: number; readonly variation: number; readonly profile: ProfileSpec }
  | {
      readonly type: 'curl';
      readonly radius: number;
      readonly turnsPer10cm: number;
      readonly phaseSpread: number;
      readonly fadeIn: number;
      readonly profile: ProfileSpec;
    }
  | { readonly type: 'wave'; readonly amplitude: number; readonly wavelength: number; readonly direction: number; readonly profile: ProfileSpec }
  | { readonly type: 'frizz'; readonly amplitude: number; readonly frequency: number; readonly fraction: number; readonly profile: ProfileSpec }
  | {
      readonly type: 'cut';
      readonly mode: 'length' | 'plane';
      readonly length: number;
      readonly plane: { readonly origin: readonly [number, number, number]; readonly normal: readonly [number, number, number] };
    }
  | { readonly type: 'taper'; readonly profile: ProfileSpec };

/** The profile's value at `at`: straight between knots, flat beyond the ends. */
export function profileValue(profile: ProfileSpec, at: number): number {
  const first = profile[0]!;
  if (at <= first[0]) return first[1];
  for (let k = 1; k < profile.length; k++) {
    const b = profile[k]!;
    if (at <= b[0]) {
      const a = profile[k - 1]!;
      return a[1] + ((at - a[0]) / (b[0] - a[0])) * (b[1] - a[1]);
    }
  }
  return profile[profile.length - 1]![1];
}

/** The profile at each of `count` points spread evenly from root to tip. */
export function profileTable(profile: ProfileSpec, count: number): Float64Array {
  const table = new Float64Array(count);
  for (let j = 0; j < count; j++) table[j] = profileValue(profile, count > 1 ? j / (count - 1) : 0);
  return table;
}
