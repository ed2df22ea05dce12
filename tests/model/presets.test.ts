import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import { distanceAt } from '../../src/geometry/head/DistanceGrid';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import { sampleKeyStrand } from '../../src/geometry/strands/sampleKeyStrand';
import { expectedStrandCount } from '../../src/model/density';
import type { HairStyle, Vec3, Wisp } from '../../src/model/HairStyle';
import { LIMITS } from '../../src/model/limits';
import { FRINGE_Y } from '../../src/model/presets/bobFringe';
import { PRESETS, type PresetId } from '../../src/model/presets/presetStyles';
import { validateStyle } from '../../src/model/validateStyle';

/** The mannequin's chin, eyes and brow ridge (y, metres; see mannequinSdf). */
const CHIN_Y = -0.095;
const EYE_Y = 0.02;
const BROW_TOP_Y = 0.046;

/** The presets added with the gallery: they keep to its budget of key-strand control points. */
const GALLERY: readonly PresetId[] = ['long-straight', 'bob-fringe', 'fuzzy', 'short-crop'];

let head: HeadMesh;
const styles = new Map<PresetId, HairStyle>();
const ids = Object.keys(PRESETS) as PresetId[];

beforeAll(() => {
  head = buildMannequinHead();
  for (const id of ids) styles.set(id, PRESETS[id].build(head));
});

const style = (id: PresetId): HairStyle => styles.get(id)!;
const tip = (w: Wisp): Vec3 => w.keyStrand[w.keyStrand.length - 1]!;
const arcLength = (points: readonly Vec3[]): number =>
  points.slice(1).reduce((sum, p, i) => sum + Math.hypot(p[0] - points[i]![0], p[1] - points[i]![1], p[2] - points[i]![2]), 0);

/** The key strand's spline as the generator samples it (xyz, metres). */
function splinePoints(s: HairStyle, w: Wisp): Float64Array {
  return sampleKeyStrand(w.keyStrand, s.hair.pointsPerStrand, w.params.offsetGrowth, null, null).positions;
}

/** In front of the face between the eyebrows and the chin, where no hair may hang. */
function inFrontOfFace(x: number, y: number, z: number): boolean {
  return z > 0.05 && Math.abs(x) < 0.04 && y > CHIN_Y + 0.005 && y < BROW_TOP_Y - 0.001;
}

describe('built-in styles', () => {
  it('have unique ids, and index.json lists each with its file and thumbnail', () => {
    const index = JSON.parse(readFileSync('public/styles/index.json', 'utf8')) as Array<Record<string, string>>;
    expect(index.map((e) => e.id)).toEqual(ids);
    expect(new Set(index.map((e) => e.id)).size).toBe(index.length);
    expect(ids.length).toBeGreaterThanOrEqual(6);
    for (const entry of index) {
      expect(entry).toEqual({ id: entry.id, name: PRESETS[entry.id as PresetId].name, file: `${entry.id}.json`, thumbnail: `thumbs/${entry.id}.png` });
      // A PNG of about 192×192 (width and height are big-endian at bytes 16 and 20).
      const png = readFileSync(`public/styles/${entry.thumbnail}`);
      expect(png.subarray(1, 4).toString('ascii')).toBe('PNG');
      expect([png.readUInt32BE(16), png.readUInt32BE(20)]).toEqual([192, 192]);
      expect(png.length).toBeLessThan(60_000);
    }
  });

  it.each(ids)('%s: the file in public/styles is what its rule builds (run scripts/build-presets.ts)', (id) => {
    expect(readFileSync(`public/styles/${id}.json`, 'utf8')).toBe(`${JSON.stringify(style(id))}\n`);
  });

  it.each(ids)('%s: validates on the mannequin, with unique wisp ids and strands within the limits', (id) => {
    const s = style(id);
    const checked = validateStyle(JSON.parse(JSON.stringify(s)), head);
    expect(checked.ok ? null : checked.error).toBeNull();
    expect(new Set(s.wisps.map((w) => w.id)).size).toBe(s.wisps.length);
    expect(s.wisps.length).toBeGreaterThanOrEqual(100);
    expect(s.wisps.length).toBeLessThanOrEqual(250);
    const strands = expectedStrandCount(s, head);
    expect(strands).toBeGreaterThan(50_000);
    expect(strands).toBeLessThanOrEqual(LIMITS.totalStrands);
  });

  it.each(GALLERY)('%s: at most 8 control points per key strand', (id) => {
    for (const w of style(id).wisps) expect(w.keyStrand.length).toBeLessThanOrEqual(8);
  });

  it.each(ids)('%s: no key strand passes through the head or hangs in front of the face', (id) => {
    const s = style(id);
    let deepest = Infinity;
    let overFace = 0;
    for (const w of s.wisps) {
      const p = splinePoints(s, w);
      for (let i = 3; i < p.length; i += 3) {
        deepest = Math.min(deepest, distanceAt(head.distance, p[i]!, p[i + 1]!, p[i + 2]!));
        if (inFrontOfFace(p[i]!, p[i + 1]!, p[i + 2]!)) overFace++;
      }
    }
    // Half a millimetre is the mesh-to-field difference at the root; the generator keeps members out beyond it.
    expect(deepest).toBeGreaterThan(-5e-4);
    expect(overFace).toBe(0);
  });
});

describe('each style looks like its name', () => {
  it('long straight: falls well past the chin, straight down, smooth', () => {
    const s = style('long-straight');
    const lowest = Math.min(...s.wisps.flatMap((w) => w.keyStrand.map((p) => p[1])));
    expect(lowest).toBeLessThan(CHIN_Y - 0.2);
    // Most of the hair reaches far below the chin, and there it hangs straight down.
    const long = s.wisps.filter((w) => tip(w)[1] < CHIN_Y - 0.15);
    expect(long.length).toBeGreaterThan(0.7 * s.wisps.length);
    for (const w of long) {
      const below = w.keyStrand.filter((p) => p[1] < CHIN_Y - 0.05);
      const a = below[0]!;
      const b = below[below.length - 1]!;
      expect(Math.hypot(b[0] - a[0], b[2] - a[2])).toBeLessThan(0.1 * (a[1] - b[1]) + 0.005);
    }
    for (const w of s.wisps) expect(w.params.maxOffset).toBeLessThanOrEqual(style('smooth-medium').wisps[0]!.params.maxOffset);
  });

  it('bob with a fringe: a straight fringe over the forehead above the eyes, the rest ending near the chin', () => {
    const s = style('bob-fringe');
    const fringe = s.wisps.filter((w) => {
      const [x, y, z] = tip(w);
      return z > 0.07 && Math.abs(x) < 0.045 && y > BROW_TOP_Y && y < 0.075;
    });
    expect(fringe.length).toBeGreaterThanOrEqual(8);
    // Cut straight: the fringe's tips share one height, above the eyebrows.
    for (const w of fringe) expect(tip(w)[1]).toBeCloseTo(FRINGE_Y, 2);
    expect(FRINGE_Y).toBeGreaterThan(EYE_Y + 0.02);
    // Every other wisp falls to a hem at chin length: below the ears, not past the chin.
    const rest = s.wisps.filter((w) => !fringe.includes(w));
    for (const w of rest) expect(tip(w)[1]).toBeGreaterThan(CHIN_Y - 0.01);
    const atHem = rest.filter((w) => tip(w)[1] < -0.07);
    expect(atHem.length).toBeGreaterThan(0.7 * rest.length);
  });

  it('fuzzy: member strands spread far wider than smooth hair, and grow apart toward the tips', () => {
    const fuzzy = style('fuzzy').wisps[0]!.params;
    const smooth = style('smooth-medium').wisps[0]!.params;
    expect(fuzzy.maxOffset).toBeGreaterThan(3 * smooth.maxOffset);
    expect(fuzzy.offsetGrowth).toBeGreaterThan(smooth.offsetGrowth);
    // Medium length: past the ears, not past the chin.
    const tips = style('fuzzy').wisps.map((w) => tip(w)[1]);
    expect(Math.min(...tips)).toBeGreaterThan(CHIN_Y - 0.01);
    expect(tips.filter((y) => y < -0.03).length).toBeGreaterThan(0.5 * tips.length);
  });

  it('short crop: every key strand a few centimetres long, lying close to the head', () => {
    const s = style('short-crop');
    for (const w of s.wisps) {
      expect(arcLength(w.keyStrand)).toBeLessThan(0.05);
      for (const p of w.keyStrand) expect(distanceAt(head.distance, p[0], p[1], p[2])).toBeLessThan(0.006);
    }
    // Combed back over the top: the tips of the wisps on top lie behind their roots.
    const top = s.wisps.filter((w) => w.keyStrand[0]![1] > 0.09);
    expect(top.length).toBeGreaterThan(10);
    for (const w of top) expect(tip(w)[2]).toBeLessThan(w.keyStrand[0]![2]);
  });
});
