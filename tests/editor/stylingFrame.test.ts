import fc from 'fast-check';
import { PerspectiveCamera, Vector3 } from 'three';
import { beforeAll, describe, expect, it } from 'vitest';
import { distanceAt } from '../../src/geometry/head/DistanceGrid';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import { centripetalCatmullRom, evaluateCurve } from '../../src/geometry/spline/catmullRom';
import { KEY_STRAND_CLEARANCE } from '../../src/model/defaultKeyStrand';
import type { Vec3 } from '../../src/model/HairStyle';
import {
  curveTangentAt,
  dragAlongAxis,
  IDENTITY_ROTATION,
  keepOutsideHead,
  rotateFrameAbout,
  stylingFrame,
  type FrameRotation,
} from '../../src/editor/stylingFrame';
import { runs } from '../fuzzSettings';

const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: Vec3, b: Vec3): Vec3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const norm = (a: Vec3): number => Math.hypot(a[0], a[1], a[2]);
const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const unit = (a: Vec3): Vec3 => [a[0] / norm(a), a[1] / norm(a), a[2] / norm(a)];

function expectClose(a: Vec3, b: Vec3, digits = 9): void {
  for (let k = 0; k < 3; k++) expect(a[k]).toBeCloseTo(b[k]!, digits);
}

function expectOrthonormal(axes: readonly [Vec3, Vec3, Vec3]): void {
  for (let i = 0; i < 3; i++) {
    expect(norm(axes[i]!)).toBeCloseTo(1, 9);
    for (let j = i + 1; j < 3; j++) expect(Math.abs(dot(axes[i]!, axes[j]!))).toBeLessThan(1e-9);
  }
  // Right-handed: axes[2] = axes[0] × axes[1].
  expectClose(cross(axes[0], axes[1]), axes[2]);
}

/** v turned by angle about unit axis k (Rodrigues). */
function turn(v: Vec3, k: Vec3, angle: number): Vec3 {
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  const kv = cross(k, v);
  const kd = dot(k, v) * (1 - c);
  return [v[0] * c + kv[0] * s + k[0] * kd, v[1] * c + kv[1] * s + k[1] * kd, v[2] * c + kv[2] * s + k[2] * kd];
}

const coordinate = fc.double({ min: -1, max: 1, noNaN: true });
const direction = fc.tuple(coordinate, coordinate, coordinate).filter((v) => norm(v) > 1e-3) as fc.Arbitrary<Vec3>;
const rotation = fc
  .tuple(coordinate, coordinate, coordinate, coordinate)
  .filter((q) => Math.hypot(...q) > 1e-3)
  .map((q): FrameRotation => {
    const l = Math.hypot(...q);
    return [q[0] / l, q[1] / l, q[2] / l, q[3] / l];
  });
const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });

describe('curveTangentAt', () => {
  it('is the direction of a straight key strand at every control point', () => {
    const d = unit([0.2, -1, 0.3]);
    const spacing = [0, 0.02, 0.05, 0.085, 0.12];
    const strand = spacing.map((s): Vec3 => [0.01 + d[0] * s, 0.1 + d[1] * s, d[2] * s]);
    for (let i = 0; i < strand.length; i++) expectClose(curveTangentAt(strand, i), d);
  });

  it('follows the spline of a bent strand', () => {
    const strand: Vec3[] = [
      [0, 0, 0],
      [0, 0.02, 0.01],
      [0, 0.03, 0.04],
      [0.01, 0.01, 0.07],
    ];
    const curve = centripetalCatmullRom(strand.flat());
    const a = new Float64Array(3);
    const b = new Float64Array(3);
    for (let i = 0; i < strand.length; i++) {
      // A small chord around the knot, inside the curve's range.
      const t = curve.knots[i + 1]!;
      evaluateCurve(curve, t - (i > 0 ? 1e-6 : 0), a);
      evaluateCurve(curve, t + (i < strand.length - 1 ? 1e-6 : 0), b);
      const chord = unit([b[0]! - a[0]!, b[1]! - a[1]!, b[2]! - a[2]!]);
      expectClose(curveTangentAt(strand, i), chord, 5);
    }
  });

  it('rejects a control point the strand does not have', () => {
    expect(() => curveTangentAt([[0, 0, 0], [0, 1, 0]], 2)).toThrow(RangeError);
  });
});

describe('stylingFrame', () => {
  it('without a rotation is the tangent, the normal made perpendicular, and their cross product', () => {
    const t = unit([0, -1, -1]);
    const { axes } = stylingFrame(t, [0, 1, 0], IDENTITY_ROTATION);
    expectClose(axes[0], t);
    expectClose(axes[1], unit([0, 1, -1]));
    expectClose(axes[2], cross(axes[0], axes[1]));
  });

  it('is orthonormal for any tangent, normal and rotation', () => {
    fc.assert(
      fc.property(direction, direction, rotation, (t, n, q) => {
        const { axes } = stylingFrame(t, n, q);
        expectOrthonormal(axes);
      }),
      { numRuns: runs(300) },
    );
  });

  it('reads the rotation in the base frame, whatever that frame is', () => {
    fc.assert(
      fc.property(direction, direction, rotation, (t, n, q) => {
        const base = stylingFrame(t, n, IDENTITY_ROTATION).axes;
        const { axes } = stylingFrame(t, n, q);
        // R's column k in base coordinates: where base axis k went.
        const [x, y, z, w] = q;
        const r = [
          [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
          [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
          [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ];
        for (let j = 0; j < 3; j++) for (let k = 0; k < 3; k++) expect(dot(axes[k]!, base[j]!)).toBeCloseTo(r[j]![k]!, 9);
      }),
      { numRuns: runs(200) },
    );
  });

  it('stays orthonormal and steady when the normal is (anti)parallel to the tangent', () => {
    const t = unit([0.3, 0.9, 0.1]);
    const a = stylingFrame(t, t, IDENTITY_ROTATION).axes;
    const b = stylingFrame(t, [t[0] + 1e-3, t[1], t[2] - 1e-3], IDENTITY_ROTATION).axes;
    const c = stylingFrame(t, [-t[0], -t[1], -t[2]], IDENTITY_ROTATION).axes;
    const d = stylingFrame(t, [0, 0, 0], IDENTITY_ROTATION).axes;
    for (const axes of [a, b, c, d]) {
      expectOrthonormal(axes);
      expectClose(axes[0], t);
    }
    expectClose(a[1], b[1]);
  });
});

describe('rotateFrameAbout', () => {
  it('about arrow 0 keeps it and turns arrow 1 by the angle about it', () => {
    const t = unit([0.1, -1, 0.4]);
    const n: Vec3 = [0, 1, 0];
    const base = stylingFrame(t, n, IDENTITY_ROTATION).axes;
    const theta = 0.7;
    const { axes } = stylingFrame(t, n, rotateFrameAbout(IDENTITY_ROTATION, 0, theta));
    expectClose(axes[0], base[0]);
    expectClose(axes[1], turn(base[1], base[0], theta));
    expect(dot(axes[1], base[1])).toBeCloseTo(Math.cos(theta), 9);
  });

  it('about any current arrow keeps it and turns the other two about it', () => {
    const axis = fc.constantFrom(0 as const, 1 as const, 2 as const);
    fc.assert(
      fc.property(direction, direction, rotation, axis, angle, (t, n, q, k, theta) => {
        const before = stylingFrame(t, n, q).axes;
        const turned = rotateFrameAbout(q, k, theta);
        expect(Math.hypot(...turned)).toBeCloseTo(1, 12);
        const after = stylingFrame(t, n, turned).axes;
        for (let j = 0; j < 3; j++) expectClose(after[j]!, turn(before[j]!, before[k]!, theta));
      }),
      { numRuns: runs(200) },
    );
  });
});

describe('dragAlongAxis', () => {
  const WIDTH = 800;
  const HEIGHT = 600;
  /** Orthographic: k px per metre, screen y down, the view along −z. */
  const orthographic =
    (k: number) =>
    (p: Vec3): readonly [number, number] => [WIDTH / 2 + p[0] * k, HEIGHT / 2 - p[1] * k];
  function perspective(): (p: Vec3) => readonly [number, number] {
    const camera = new PerspectiveCamera(35, WIDTH / HEIGHT, 0.01, 10);
    camera.position.set(0.25, 0.15, 0.45);
    camera.lookAt(0, 0.05, 0);
    camera.updateMatrixWorld();
    return (p) => {
      const v = new Vector3(p[0], p[1], p[2]).project(camera);
      return [((v.x + 1) / 2) * WIDTH, ((1 - v.y) / 2) * HEIGHT];
    };
  }

  it('under an orthographic view moves a screen-x arrow by delta_x / k', () => {
    const k = 2500;
    const start: Vec3 = [0.01, 0.1, 0.02];
    const moved = dragAlongAxis(start, [1, 0, 0], [37, -12], orthographic(k));
    expectClose(moved, [0.01 + 37 / k, 0.1, 0.02], 12);
    // An arrow pointing down the screen (−y) takes the vertical part only.
    const down = dragAlongAxis(start, [0, -1, 0], [37, 12], orthographic(k));
    expectClose(down, [0.01, 0.1 - 12 / k, 0.02], 12);
  });

  it('moves exactly along the arrow, under either projection', () => {
    const ortho = orthographic(3000);
    const persp = perspective();
    const start: Vec3 = [0.02, 0.12, 0.03];
    const delta = fc.tuple(fc.double({ min: -200, max: 200, noNaN: true }), fc.double({ min: -200, max: 200, noNaN: true }));
    fc.assert(
      fc.property(direction, delta, (axis, d) => {
        for (const project of [ortho, persp]) {
          const moved = sub(dragAlongAxis(start, axis, d, project), start);
          // Off the arrow by no more than rounding of coordinates near 0.1 m.
          expect(norm(cross(moved, unit(axis)))).toBeLessThan(1e-15);
          if (norm(moved) < 1e-9) continue;
          // Along d on screen is forward along the arrow.
          const a = project(start);
          const b = project([start[0] + axis[0] * 0.01, start[1] + axis[1] * 0.01, start[2] + axis[2] * 0.01]);
          expect(Math.sign(dot(moved, axis))).toBe(Math.sign(d[0] * (b[0] - a[0]) + d[1] * (b[1] - a[1])));
        }
      }),
      { numRuns: runs(200) },
    );
  });

  it('does not move along an arrow pointing at the viewer', () => {
    const start: Vec3 = [0.02, 0.12, 0.03];
    expect(dragAlongAxis(start, [0, 0, 1], [40, 25], orthographic(3000))).toEqual(start);
    const camera: Vec3 = [0.25, 0.15, 0.45];
    expect(dragAlongAxis(start, unit(sub(camera, start)), [40, 25], perspective())).toEqual(start);
  });
});

describe('keepOutsideHead', () => {
  let head: HeadMesh;
  beforeAll(() => {
    head = buildMannequinHead();
  });
  const d = (p: Vec3): number => distanceAt(head.distance, p[0], p[1], p[2]);

  it('stops a move into the head at the clearance', () => {
    const from: Vec3 = [0, 0.16, -0.01];
    const to: Vec3 = [0, 0.03, -0.01];
    expect(d(to)).toBeLessThan(0);
    const stop = keepOutsideHead(head.distance, from, to, KEY_STRAND_CLEARANCE);
    expect(d(stop)).toBeGreaterThanOrEqual(KEY_STRAND_CLEARANCE - 1e-4);
    expect(d(stop)).toBeLessThan(KEY_STRAND_CLEARANCE + 1e-4);
    expect(stop[0]).toBeCloseTo(0, 12);
    expect(stop[2]).toBeCloseTo(-0.01, 12);
  });

  it('stops a move that would pass through the head in front of it', () => {
    const from: Vec3 = [0.01, 0.05, 0.2];
    const to: Vec3 = [0.01, 0.05, -0.2];
    expect(d(to)).toBeGreaterThan(KEY_STRAND_CLEARANCE);
    const stop = keepOutsideHead(head.distance, from, to, KEY_STRAND_CLEARANCE);
    expect(d(stop)).toBeGreaterThanOrEqual(KEY_STRAND_CLEARANCE - 1e-4);
    expect(stop[2]).toBeGreaterThan(0.05);
  });

  it('leaves a move that stays outside unchanged', () => {
    const from: Vec3 = [0, 0.16, -0.01];
    const to: Vec3 = [0.02, 0.158, 0.01];
    expect(keepOutsideHead(head.distance, from, to, KEY_STRAND_CLEARANCE)).toEqual(to);
  });

  it('does not move a point that starts inside the clearance', () => {
    const from: Vec3 = [0, 0.03, -0.01];
    expect(keepOutsideHead(head.distance, from, [0, 0.2, -0.01], KEY_STRAND_CLEARANCE)).toEqual(from);
  });
});
