import { hash32 } from '../../random';
import { writeModifiedPoints, type MemberOffset } from '../memberPath';
import type { KeyStrandSampling } from '../sampleKeyStrand';
import { clump } from './clump';
import { cutAtPlane } from './cut';
import { frizz } from './frizz';
import { MemberStrand } from './MemberStrand';
import { profileTable, type ModifierSpec } from './ModifierSpec';
import { helix } from './periodic';
import { wave } from './wave';

/** One modifier made ready for a wisp: its profile sampled at the strand's points and its per-wisp draws made. */
type Step =
  | { readonly type: 'clump'; readonly strength: Float64Array }
  | { readonly type: 'curl'; readonly radius: Float64Array; readonly fadeIn: number; readonly omega: number; readonly phase: number; readonly spread: number; readonly salt: number }
  | { readonly type: 'wave'; readonly amplitude: Float64Array; readonly omega: number; readonly phase: number; readonly direction: number }
  | { readonly type: 'frizz'; readonly amplitude: Float64Array; readonly cellsPerMetre: number; readonly fraction: number; readonly salt: number }
  | { readonly type: 'cut-plane'; readonly origin: readonly [number, number, number]; readonly normal: readonly [number, number, number] };

/**
 * A wisp's modifier stack, ready to run on its members: the steps that
 * move points (taper only changes how strands are drawn), a scratch member,
 * and how far the steps can move a point (so the head collision knows which
 * points may need a look).
 */
export interface PreparedStack {
  readonly steps: readonly Step[];
  readonly member: MemberStrand;
  /**
   * m: the length cuts leave (the shortest of them; ∞ without one). A cut by
   * length trims the strand's path — what it measures combed out, before
   * curl, wave and frizz wind it — wherever it stands in the stack: members
   * simply read the key strand that far, as shorter members do.
   */
  readonly cutLength: number;
  /** Scratch for a plane cut: the member's points (its root first), metres along it, its fields before it is relaid. */
  readonly points: Float32Array;
  /** Scratch: the points of a member that may touch the skin. */
  readonly near: Int32Array;
  readonly lengths: Float64Array;
  readonly scratch: Float64Array;
}

const TWO_PI = 2 * Math.PI;
const unit = (u: number): number => u / 4294967296;

/**
 * Prepares `stack` for a wisp whose members have `pointsPerStrand` points;
 * `wispSeed` (the style's seed and the wisp's identity) gives the per-wisp
 * draws, so editing one wisp never changes another's. Null when nothing in
 * the stack moves points: the members are then the paper's, to the bit.
 */
export function prepareStack(stack: readonly ModifierSpec[], pointsPerStrand: number, wispSeed: number): PreparedStack | null {
  const steps: Step[] = [];
  let cutLength = Infinity;
  stack.forEach((m, index) => {
    const salt = hash32(wispSeed, index, 0x6d6f6466);
    switch (m.type) {
      case 'clump': {
        const strength = profileTable(m.profile, pointsPerStrand);
        const amount = m.amount * (1 - m.variation * unit(hash32(salt, 1)));
        for (let j = 0; j < strength.length; j++) strength[j] = strength[j]! * amount;
        if (amount > 0) steps.push({ type: 'clump', strength });
        return;
      }
      case 'curl': {
        if (m.radius === 0) return;
        const radius = profileTable(m.profile, pointsPerStrand);
        for (let j = 0; j < radius.length; j++) radius[j] = radius[j]! * m.radius;
        steps.push({ type: 'curl', radius, fadeIn: m.fadeIn, omega: TWO_PI * m.turnsPer10cm * 10, phase: TWO_PI * unit(hash32(salt, 2)), spread: m.phaseSpread, salt });
        return;
      }
      case 'wave': {
        if (m.amplitude === 0) return;
        const amplitude = profileTable(m.profile, pointsPerStrand);
        for (let j = 0; j < amplitude.length; j++) amplitude[j] = amplitude[j]! * m.amplitude;
        steps.push({ type: 'wave', amplitude, omega: TWO_PI / m.wavelength, phase: TWO_PI * unit(hash32(salt, 3)), direction: (m.direction * Math.PI) / 180 });
        return;
      }
      case 'frizz': {
        if (m.amplitude === 0 || m.fraction === 0) return;
        const amplitude = profileTable(m.profile, pointsPerStrand);
        for (let j = 0; j < amplitude.length; j++) amplitude[j] = amplitude[j]! * m.amplitude;
        steps.push({ type: 'frizz', amplitude, cellsPerMetre: m.frequency * 10, fraction: m.fraction, salt });
        return;
      }
      case 'cut': {
        if (m.mode === 'length') cutLength = Math.min(cutLength, m.length);
        else {
          const [x, y, z] = m.plane.normal;
          const l = Math.hypot(x, y, z);
          steps.push({ type: 'cut-plane', origin: m.plane.origin, normal: [x / l, y / l, z / l] });
        }
        return;
      }
      case 'taper':
        return;
    }
  });
  if (steps.length === 0 && cutLength === Infinity) return null;
  return {
    steps,
    cutLength,
    member: new MemberStrand(pointsPerStrand),
    points: new Float32Array(pointsPerStrand * 3),
    near: new Int32Array(pointsPerStrand),
    lengths: new Float64Array(pointsPerStrand),
    scratch: new Float64Array(pointsPerStrand * 4),
  };
}

/**
 * Runs the prepared steps, in the stack's order, on the member in
 * `stack.member` (reset by the caller to where its points read along the key
 * strand; `offset`, its own offset from the key strand, and its root at
 * point `root` of `points`, are what a plane cut needs to find its points). `memberSeed` is the member's own identity (its
 * root's): its phase and its noise depend on nothing else.
 */
export function applyStack(stack: PreparedStack, key: KeyStrandSampling, memberSeed: number, offset: MemberOffset, points: Float32Array, root: number): void {
  const member = stack.member;
  for (const step of stack.steps) {
    switch (step.type) {
      case 'clump':
        clump(member, step.strength);
        break;
      case 'curl': {
        const phase = step.phase + TWO_PI * step.spread * (unit(hash32(memberSeed, step.salt)) - 0.5);
        helix(member, key, step.radius, step.fadeIn, phase, step.omega);
        break;
      }
      case 'wave':
        wave(member, key, step.amplitude, step.omega, step.phase, step.direction);
        break;
      case 'frizz': {
        const draw = hash32(memberSeed, step.salt, 0x66727a7a);
        if (unit(draw) < step.fraction) frizz(member, key, step.amplitude, step.cellsPerMetre, hash32(draw, 1));
        break;
      }
      case 'cut-plane':
        for (let c = 0; c < 3; c++) stack.points[c] = points[root * 3 + c]!;
        writeModifiedPoints(key, offset, member, stack.points, 0);
        cutAtPlane(member, stack.points, step.origin, step.normal, stack.lengths, stack.scratch);
        break;
    }
  }
}
