import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../../src/geometry/head/mannequin';
import { mannequinSdf } from '../../../src/geometry/head/mannequinSdf';
import { generateMembers, type MemberParams } from '../../../src/geometry/strands/generateMembers';
import type { ModifierSpec } from '../../../src/geometry/strands/modifiers/ModifierSpec';
import { prepareStack } from '../../../src/geometry/strands/modifiers/stack';
import { sampleKeyStrand, type KeyStrandSampling } from '../../../src/geometry/strands/sampleKeyStrand';
import { HairGenerator } from '../../../src/model/HairGenerator';
import { emptyStyle, type Wisp } from '../../../src/model/HairStyle';
import { MODIFIER_FIELDS, type Modifier } from '../../../src/model/modifiers';
import { createWisp } from '../../../src/model/ops';

/**
 * Each modifier measured against what it promises, on generated points:
 * members of a straight key strand down −y (frame: normal +z at the root),
 * no head unless stated, so what moved a point is the modifier alone.
 */
type P3 = [number, number, number];
const SEED = 9;
const POINTS = 64;
const straight: P3[] = [[0, 0, 0], [0, -0.05, 0], [0, -0.1, 0], [0, -0.2, 0]];
const still: MemberParams = { maxOffset: 0, lengthVariation: 0, distribution: 'linear-offset' };
const flat = [[0, 1], [1, 1]] as const;

function members(stack: readonly ModifierSpec[], options: { roots?: P3[]; params?: MemberParams; points?: number; key?: KeyStrandSampling } = {}): Float32Array {
  const points = options.points ?? POINTS;
  const key = options.key ?? sampleKeyStrand(straight, points, 0, [0, 0, 1], null);
  const roots = options.roots ?? Array.from({ length: 40 }, (_, m): P3 => [0.004 * Math.cos(m), 0, 0.004 * Math.sin(m)]);
  const out = new Float32Array(roots.length * points * 3);
  generateMembers(key, Float32Array.from(roots.flat()), Uint32Array.from(roots.map((_, i) => i + 7)), options.params ?? still, points, SEED, null, out, prepareStack(stack, points, 1234));
  return out;
}

const at = (a: Float32Array, strand: number, j: number, points = POINTS): P3 => {
  const o = (strand * points + j) * 3;
  return [a[o]!, a[o + 1]!, a[o + 2]!];
};

function polylineLength(a: Float32Array, strand: number, points = POINTS): number {
  let total = 0;
  for (let j = 1; j < points; j++) {
    const p = at(a, strand, j - 1, points);
    const q = at(a, strand, j, points);
    total += Math.hypot(q[0] - p[0], q[1] - p[1], q[2] - p[2]);
  }
  return total;
}

describe('curl', () => {
  const radius = 0.008;
  const turns = 3; // per 10 cm
  const curl: ModifierSpec = { type: 'curl', radius, turnsPer10cm: turns, phaseSpread: 1, fadeIn: 0, profile: flat };

  it('winds a helix of its radius around each member\'s path', () => {
    const out = members([curl]);
    for (let m = 0; m < 40; m++) {
      const root = at(out, m, 0);
      for (let j = 1; j < POINTS; j++) {
        const p = at(out, m, j);
        // The path is the straight line down from the root: the helix's distance from it is the radius.
        const r = Math.hypot(p[0] - root[0], p[2] - root[2]);
        expect(Math.abs(r - radius) / radius).toBeLessThan(0.05);
      }
    }
  });

  it('turns as many times per 10 cm as it says', () => {
    const out = members([curl]);
    for (const m of [0, 11, 29]) {
      const root = at(out, m, 0);
      let turned = 0;
      let previous = Math.atan2(at(out, m, 1)[2] - root[2], at(out, m, 1)[0] - root[0]);
      for (let j = 2; j < POINTS; j++) {
        const p = at(out, m, j);
        const angle = Math.atan2(p[2] - root[2], p[0] - root[0]);
        let step = angle - previous;
        while (step > Math.PI) step -= 2 * Math.PI;
        while (step < -Math.PI) step += 2 * Math.PI;
        turned += step;
        previous = angle;
      }
      const metres = -(at(out, m, POINTS - 1)[1] - at(out, m, 1)[1]);
      const measured = (Math.abs(turned) / (2 * Math.PI)) * (0.1 / metres);
      expect(Math.abs(measured - turns) / turns).toBeLessThan(0.05);
    }
  });

  it('fades in from the root, and gives members their own phase', () => {
    const out = members([{ ...curl, fadeIn: 0.05 }]);
    const root = at(out, 0, 0);
    const near = at(out, 0, 4); // ~1.3 cm down: well inside the fade
    expect(Math.hypot(near[0] - root[0], near[2] - root[2])).toBeLessThan(radius * 0.5);
    const phase = (m: number) => {
      const r = at(out, m, 0);
      const p = at(out, m, 40);
      return Math.atan2(p[2] - r[2], p[0] - r[0]);
    };
    const phases = new Set([0, 1, 2, 3, 4].map((m) => phase(m).toFixed(2)));
    expect(phases.size).toBe(5);
  });
});

describe('clump', () => {
  it('at 1 puts every member on the key strand', () => {
    const key = sampleKeyStrand(straight, POINTS, 0, [0, 0, 1], null);
    const out = members([{ type: 'clump', amount: 1, variation: 0, profile: flat }], { key, params: { maxOffset: 0.004, lengthVariation: 0, distribution: 'linear-offset' } });
    for (let m = 0; m < 40; m++) {
      for (let j = 1; j < POINTS; j++) {
        const p = at(out, m, j);
        const f = j * 4; // FINE_PER_SEGMENT samples per output segment
        const k: P3 = [key.positions[f * 3]!, key.positions[f * 3 + 1]!, key.positions[f * 3 + 2]!];
        expect(Math.hypot(p[0] - k[0], p[1] - k[1], p[2] - k[2])).toBeLessThan(1e-6);
      }
    }
  });

  it('at 0.5 halves every point\'s distance from the key strand, and the roots stay', () => {
    const params: MemberParams = { maxOffset: 0.004, lengthVariation: 0, distribution: 'linear-offset' };
    const free = members([], { params });
    const half = members([{ type: 'clump', amount: 0.5, variation: 0, profile: flat }], { params });
    for (let m = 0; m < 40; m++) {
      expect(at(half, m, 0)).toEqual(at(free, m, 0));
      const p = at(free, m, 30);
      const q = at(half, m, 30);
      expect(Math.hypot(q[0], q[2])).toBeCloseTo(Math.hypot(p[0], p[2]) / 2, 6);
    }
  });
});

describe('cut', () => {
  const cut = (length: number): ModifierSpec => ({ type: 'cut', mode: 'length', length, plane: { origin: [0, 0, 0], normal: [0, -1, 0] } });

  it('trims members to its length, within one sample', () => {
    const length = 0.13;
    const arcKey = sampleKeyStrand([[0, 0, 0], [0, -0.05, 0.02], [0, -0.1, 0.06], [0, -0.2, 0.09]], POINTS, 1, [0, 0, 1], null);
    const params: MemberParams = { maxOffset: 0.004, lengthVariation: 0.1, distribution: 'linear-offset' };
    const out = members([{ type: 'clump', amount: 0.3, variation: 0, profile: flat }, cut(length)], { key: arcKey, params });
    for (let m = 0; m < 40; m++) {
      const sample = length / (POINTS - 1);
      expect(Math.abs(polylineLength(out, m) - length)).toBeLessThanOrEqual(sample);
    }
  });

  it('measures a curly strand\'s length along its path, as it is combed out, wherever it stands in the stack', () => {
    const curl: ModifierSpec = { type: 'curl', radius: 0.005, turnsPer10cm: 4, phaseSpread: 0.5, fadeIn: 0.01, profile: flat };
    for (const stack of [[cut(0.1), curl], [curl, cut(0.1)]]) {
      const out = members(stack);
      // The helix is wound around a path 10 cm long: its tip is 10 cm down, whatever the curl.
      for (let m = 0; m < 40; m++) expect(at(out, m, POINTS - 1)[1]).toBeCloseTo(-0.1, 4);
    }
  });

  it('leaves shorter members as they are', () => {
    const before = members([]);
    const after = members([{ type: 'cut', mode: 'length', length: 0.5, plane: { origin: [0, 0, 0], normal: [0, -1, 0] } }]);
    expect(after).toEqual(before);
  });

  it('trims straight across at a plane: nothing is left beyond it', () => {
    const out = members([{ type: 'cut', mode: 'plane', length: 0.1, plane: { origin: [0, -0.07, 0], normal: [0, -1, 0] } }], {
      params: { maxOffset: 0.006, lengthVariation: 0.3, distribution: 'linear-offset' },
    });
    let lowest = 0;
    for (let i = 1; i < out.length; i += 3) lowest = Math.min(lowest, out[i]!);
    // The cut moves where the points read the key strand, and the tip is made from that: on the plane within a few µm (a hair is 80).
    expect(lowest).toBeGreaterThan(-0.07 - 1e-5);
    expect(lowest).toBeLessThan(-0.07 + 1e-3);
  });
});

describe('frizz', () => {
  const amplitude = 0.003;
  const frizz: ModifierSpec = { type: 'frizz', amplitude, frequency: 10, fraction: 1, profile: [[0, 0], [1, 1]] };

  it('moves no point further than its amplitude × the profile, and most some of the way', () => {
    const free = members([]);
    const frizzed = members([frizz]);
    let largest = 0;
    for (let m = 0; m < 40; m++) {
      for (let j = 0; j < POINTS; j++) {
        const p = at(free, m, j);
        const q = at(frizzed, m, j);
        const moved = Math.hypot(q[0] - p[0], q[1] - p[1], q[2] - p[2]);
        expect(moved).toBeLessThanOrEqual(amplitude * (j / (POINTS - 1)) + 1e-7);
        largest = Math.max(largest, moved / amplitude);
      }
    }
    expect(largest).toBeGreaterThan(0.5);
  });

  it('touches about the fraction of members it says', () => {
    const roots = Array.from({ length: 400 }, (_, m): P3 => [0.004 * Math.cos(m), 0, 0.004 * Math.sin(m)]);
    const free = members([], { roots, points: 9 });
    const frizzed = members([{ ...frizz, fraction: 0.3 }], { roots, points: 9 });
    let touched = 0;
    for (let m = 0; m < 400; m++) if (at(free, m, 8, 9).some((v, c) => v !== at(frizzed, m, 8, 9)[c])) touched++;
    expect(touched / 400).toBeGreaterThan(0.22);
    expect(touched / 400).toBeLessThan(0.38);
  });
});

describe('wave', () => {
  it('waves within its amplitude, in its direction of the styling frame', () => {
    const amplitude = 0.005;
    const out = members([{ type: 'wave', amplitude, wavelength: 0.05, direction: 90, profile: flat }], { roots: [[0, 0, 0]] });
    let largest = 0;
    for (let j = 0; j < POINTS; j++) {
      const p = at(out, 0, j);
      // direction 90°: along the binormal (tangent −y × normal +z = −x), not the normal (z).
      expect(Math.abs(p[2])).toBeLessThan(1e-7);
      expect(Math.abs(p[0])).toBeLessThanOrEqual(amplitude + 1e-7);
      largest = Math.max(largest, Math.abs(p[0]));
    }
    expect(largest).toBeGreaterThan(amplitude * 0.95);
  });
});

describe('every modifier at its maximum', () => {
  let head: HeadMesh;
  beforeAll(() => {
    head = buildMannequinHead();
  });

  it('puts no point inside the head, and stays deterministic', () => {
    const F = MODIFIER_FIELDS;
    const full = [[0, 1], [1, 1]] as const;
    const stack: Modifier[] = [
      { type: 'clump', amount: F.clump.amount.max, variation: F.clump.variation.max, profile: [[0, 0], [1, 1]] },
      { type: 'curl', radius: F.curl.radius.max, turnsPer10cm: F.curl.turnsPer10cm.max, phaseSpread: F.curl.phaseSpread.max, fadeIn: 0, profile: full },
      { type: 'wave', amplitude: F.wave.amplitude.max, wavelength: F.wave.wavelength.min, direction: 0, profile: full },
      { type: 'frizz', amplitude: F.frizz.amplitude.max, frequency: F.frizz.frequency.max, fraction: 1, profile: full },
      { type: 'cut', mode: 'length', length: F.cut.length.max, plane: { origin: [0, 0, 0], normal: [0, -1, 0] } },
      { type: 'taper', profile: [[0, 1], [1, 0]] },
    ];
    let style = emptyStyle(head, 'max');
    // Wisps over the crown, the sides, behind the ears and the nape, all lying on the head.
    const anchors = [0, 0.2, 0.4, 0.6, 0.8, 0.95].map((f) => head.scalpTriangles[Math.floor(f * (head.scalpTriangles.length - 1))]!);
    for (const t of anchors) style = createWisp(style, { head, triangles: [t, ...head.topology.adjacency.slice(t * 3, t * 3 + 3)].filter((x) => x >= 0 && head.scalpMask[x] === 1) });
    const wisps: Wisp[] = style.wisps.map((w) => ({ ...w, params: { ...w.params, maxOffset: 0.01 }, modifiers: stack }));
    const generator = new HairGenerator(head);
    generator.setRootSettings({ density: { default: 1000, overrides: [] }, densityScale: 1, seed: 3 });
    let worst = Infinity;
    let points = 0;
    for (const wisp of wisps) {
      const a = generator.generateWisp(wisp, { pointsPerStrand: 32, seed: 3 });
      const b = generator.generateWisp(wisp, { pointsPerStrand: 32, seed: 3 });
      expect(b.positions).toEqual(a.positions);
      for (let p = 0; p < a.positions.length / 3; p++) {
        if (p % 32 === 0) continue; // roots lie on the skin
        worst = Math.min(worst, mannequinSdf(a.positions[p * 3]!, a.positions[p * 3 + 1]!, a.positions[p * 3 + 2]!));
        points++;
      }
    }
    expect(points).toBeGreaterThan(1000);
    expect(worst).toBeGreaterThan(0);
  });
});
