import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../../src/geometry/head/mannequin';
import { checkStyleOnHead } from '../../../src/model/checkStyleOnHead';
import { emptyStyle, type HairStyle, type Vec3, type Wisp } from '../../../src/model/HairStyle';
import {
  createWisp,
  mirrorTwin,
  mirrorWisp,
  moveControlPoint,
  OpError,
  onSymmetryPlane,
  reflectOntoTwin,
  setWispParams,
  setWispTriangles,
} from '../../../src/model/ops';
import { validateStyle } from '../../../src/model/validateStyle';
import { freezeAll, id, isFrozenAll, scalpRun, styleWithWisps } from '../styleFixtures';

let head: HeadMesh;
/** w1…w4, then w5: the mirror image of w2 (which lies wholly at x < 0). */
let twinned: HairStyle;
beforeAll(() => {
  head = buildMannequinHead();
  twinned = freezeAll(mirrorWisp(styleWithWisps(head, 4), { head, wispId: id('w2') }));
});

const [w1, w2, w5] = [id('w1'), id('w2'), id('w5')];
const mirrored = (triangles: readonly number[]): number[] => triangles.map((t) => head.mirror[t]!);
const reflected = (strand: readonly Vec3[]): Vec3[] => strand.map(([x, y, z]): Vec3 => [-x, y, z]);

/** The twin (w5) is the exact reflection of w2, and the rest of `before` is shared. */
function expectReflection(next: HairStyle, before: HairStyle, triangles = mirrored(next.wisps[1]!.triangles)): Wisp {
  const source = next.wisps[1]!;
  const twin = next.wisps[4]!;
  expect(twin.id).toBe('w5');
  expect(twin.triangles).toEqual(triangles);
  expect(twin.keyStrand).toEqual(reflected(source.keyStrand));
  expect(twin.params).toEqual(source.params);
  for (const i of [0, 2, 3]) expect(next.wisps[i]).toBe(before.wisps[i]);
  expect(isFrozenAll(next)).toBe(true);
  expect(checkStyleOnHead(next, head)).toBeNull();
  expect(validateStyle(JSON.parse(JSON.stringify(next)), head)).toEqual({ ok: true, style: next });
  return twin;
}

describe('mirrorTwin', () => {
  it('finds the wisp anchored on the mirror of the anchor, both ways', () => {
    expect(mirrorTwin(twinned, head, w2)).toBe('w5');
    expect(mirrorTwin(twinned, head, w5)).toBe('w2');
    expect(mirrorTwin(twinned, head, w1)).toBeNull();
  });

  it('goes by the anchor alone: a wisp on a mirror triangle other than the anchor is no twin', () => {
    const style = createWisp(styleWithWisps(head, 4), { head, triangles: [head.mirror[twinned.wisps[1]!.triangles[2]!]!] });
    expect(mirrorTwin(style, head, w2)).toBeNull();
  });

  it('refuses an unknown wisp', () => {
    expect(() => mirrorTwin(twinned, head, id('w9'))).toThrow('mirrorTwin: the style has no wisp "w9"');
  });
});

describe('reflectOntoTwin', () => {
  it('returns the same style when the twin already is the reflection', () => {
    expect(reflectOntoTwin(twinned, { head, wispId: w2 })).toBe(twinned);
    expect(reflectOntoTwin(twinned, { head, wispId: w5 })).toBe(twinned);
  });

  it('reflects a moved control point onto the twin, which keeps its id, place, triangles and params', () => {
    const p = twinned.wisps[1]!.keyStrand[3]!;
    const edited = moveControlPoint(twinned, { wispId: w2, index: 3, position: [p[0] - 0.01, p[1] + 0.003, p[2]] });
    const next = reflectOntoTwin(edited, { head, wispId: w2 });
    const twin = expectReflection(next, edited);
    expect(twin.triangles).toBe(twinned.wisps[4]!.triangles);
    expect(twin.params).toBe(twinned.wisps[4]!.params);
    expect(next.wisps[1]).toBe(edited.wisps[1]);
  });

  it('copies changed params', () => {
    const edited = setWispParams(twinned, { wispId: w2, params: { maxOffset: 0.01, distribution: 'choe-ko' } });
    expectReflection(reflectOntoTwin(edited, { head, wispId: w2 }), edited);
  });

  it('mirror-maps new triangles, leaving out those another wisp holds', () => {
    const [a, b, c] = scalpRun(head, 12_000, 3);
    const grown = setWispTriangles(twinned, { head, wispId: w2, triangles: [...twinned.wisps[1]!.triangles, a!, b!, c!] });
    const blocked = createWisp(grown, { head, triangles: [head.mirror[b!]!], id: id('blocker') });
    const next = reflectOntoTwin(blocked, { head, wispId: w2 });
    const expected = mirrored(grown.wisps[1]!.triangles).filter((t) => t !== head.mirror[b!]);
    expectReflection(next, blocked, expected);
    expect(next.wisps[5]).toBe(blocked.wisps[5]);
  });

  it('leaves out mirror triangles the source itself holds when it reaches across x = 0', () => {
    const t = scalpRun(head, 12_000, 1)[0]!;
    const across = setWispTriangles(twinned, { head, wispId: w2, triangles: [...twinned.wisps[1]!.triangles, t, head.mirror[t]!] });
    const next = reflectOntoTwin(across, { head, wispId: w2 });
    expectReflection(next, across, mirrored(twinned.wisps[1]!.triangles));
  });

  it('adds the twin as mirrorWisp does when there is none', () => {
    const style = freezeAll(styleWithWisps(head, 4));
    expect(reflectOntoTwin(style, { head, wispId: w2 })).toEqual(mirrorWisp(style, { head, wispId: w2 }));
  });

  it('refuses to add a twin where the mirror image would overlap another wisp', () => {
    const style = styleWithWisps(head, 4);
    const crowded = createWisp(style, { head, triangles: [head.mirror[style.wisps[1]!.triangles[2]!]!], id: id('other') });
    const call = (): HairStyle => reflectOntoTwin(crowded, { head, wispId: w2 });
    expect(call).toThrow(OpError);
    expect(call).toThrow(/^reflectOntoTwin: the mirror image of wisp "w2" would overlap wisp "other" \(triangle \d+\)$/);
  });

  it('refuses an unknown wisp', () => {
    expect(() => reflectOntoTwin(twinned, { head, wispId: id('w9') })).toThrow('reflectOntoTwin: the style has no wisp "w9"');
  });
});

describe('onSymmetryPlane', () => {
  it('is true for a twinless wisp on the parting, false for a wisp off it or with a twin', () => {
    const head = buildMannequinHead();
    const onPlane = head.scalpTriangles.find((t) => head.mirror[t]! >= 0 && head.mirror[t] !== t && head.topology.centroids[t * 3]! > 0 && head.topology.centroids[t * 3]! < 0.002)!;
    let style = createWisp(emptyStyle(head, 'Parting'), { head, triangles: [onPlane, head.mirror[onPlane]!] });
    expect(onSymmetryPlane(style, head, style.wisps[0]!.id)).toBe(true);
    const side = head.scalpTriangles.find((t) => head.topology.centroids[t * 3]! > 0.05 && head.mirror[t]! >= 0)!;
    style = createWisp(style, { head, triangles: [side] });
    const sideId = style.wisps[1]!.id;
    expect(onSymmetryPlane(style, head, sideId)).toBe(false);
    style = mirrorWisp(style, { head, wispId: sideId });
    expect(onSymmetryPlane(style, head, sideId)).toBe(false);
  });
});
