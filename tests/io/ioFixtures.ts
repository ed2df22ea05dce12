import { deflateSync } from 'fflate';
import { crc32 } from 'node:zlib';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { emptyStyle, type HairStyle, type Vec3, type Wisp } from '../../src/model/HairStyle';
import { createWisp } from '../../src/model/ops/createWisp';
import { setDensity } from '../../src/model/ops/setDensity';
import type { Modifier } from '../../src/model/modifiers';
import { centroid, freezeAll } from '../model/styleFixtures';

/** Every message readShareFragment gives starts with this. */
export const LINK_PREFIX = 'This link does not hold a style that can be opened:';

/** A fragment around deflate data of our own making. */
export const linkOfDeflated = (deflated: Uint8Array): string => `s=2.${Buffer.from(deflated).toString('base64url')}`;

/** A fragment around packed bytes of our own making, sealed as shareFragment seals a packed style: its CRC-32 (little-endian) after it, then deflate. */
export function linkOfPacked(packed: Uint8Array): string {
  const sealed = new Uint8Array(packed.length + 4);
  sealed.set(packed);
  new DataView(sealed.buffer).setUint32(packed.length, crc32(packed), true);
  return linkOfDeflated(deflateSync(sealed));
}

/**
 * The mannequin with its scalp cut down to one connected patch of `size`
 * triangles around the top of the head, under its own id. The packed owner
 * map walks every scalp triangle, so on the whole mannequin (22k scalp
 * triangles) one decode costs milliseconds; the patch keeps a 10,000-run fuzz
 * property within seconds while every code path of the decoders still runs.
 */
export function patchHead(head: HeadMesh, size: number): HeadMesh {
  const { adjacency } = head.topology;
  let start = head.scalpTriangles[0]!;
  for (const t of head.scalpTriangles) if (head.topology.centroids[t * 3 + 1]! > head.topology.centroids[start * 3 + 1]!) start = t;
  const picked = new Set<number>([start]);
  const queue = [start];
  for (let i = 0; i < queue.length && picked.size < size; i++) {
    for (let e = 0; e < 3 && picked.size < size; e++) {
      const n = adjacency[queue[i]! * 3 + e]!;
      if (n < 0 || head.scalpMask[n] !== 1 || picked.has(n)) continue;
      picked.add(n);
      queue.push(n);
    }
  }
  const scalpTriangles = Uint32Array.from([...picked].sort((a, b) => a - b));
  const scalpMask = new Uint8Array(head.scalpMask.length);
  for (const t of scalpTriangles) scalpMask[t] = 1;
  return { ...head, id: `${head.id}-patch`, scalpMask, scalpTriangles };
}

/** Scalp triangles of `head` in breadth-first order from its first one: neighbours stay close, as a painted wisp's do. */
export function scalpPatchOrder(head: HeadMesh): number[] {
  const { adjacency } = head.topology;
  const seen = new Set<number>();
  const order: number[] = [];
  for (const s of head.scalpTriangles) {
    if (seen.has(s)) continue;
    seen.add(s);
    order.push(s);
    for (let i = order.length - 1; i < order.length; i++) {
      for (let e = 0; e < 3; e++) {
        const n = adjacency[order[i]! * 3 + e]!;
        if (n >= 0 && head.scalpMask[n] === 1 && !seen.has(n)) {
          seen.add(n);
          order.push(n);
        }
      }
    }
  }
  return order;
}

/**
 * A small style that takes every long form the packer has: wisps from the
 * owner map and one listed out of order, a root off its centroid, off-grid
 * and −0 coordinates, shared and distinct parameters, density overrides.
 */
export function longFormStyle(head: HeadMesh, wisps = 4): HairStyle {
  const order = scalpPatchOrder(head);
  const each = Math.floor(order.length / (wisps + 2));
  let style = emptyStyle(head, 'Fuzz fixture ✂');
  for (let k = 0; k < wisps; k++) style = createWisp(style, { head, triangles: order.slice(each * k, each * k + Math.min(each, 12)).sort((a, b) => a - b) });
  const listed = style.wisps[0]!;
  const anchor = listed.triangles[0]!;
  const shuffled: Wisp = { ...listed, triangles: [anchor, ...listed.triangles.slice(1).reverse()] };
  const offRoot = style.wisps[1]!;
  const root = centroid(head, offRoot.triangles[0]!);
  const given: Vec3 = [root[0] + 0.0004, root[1] - 0.0003, root[2] + 0.0001];
  const offGrid: Wisp = {
    ...offRoot,
    keyStrand: [given, ...offRoot.keyStrand.slice(1, -1), [-0, 0.123456789, 0.1]],
    params: { ...offRoot.params, distribution: 'choe-ko', maxOffset: 0.0012345 },
  };
  // Modifier stacks: every type (−0 among the numbers) on one wisp, a curl on another, one clump shared by the rest; a default stack.
  const everyType: Modifier[] = [
    { type: 'clump', amount: 0.7, variation: 0.2, profile: [[0, 0], [0.25, 0.125], [1, 1]] },
    { type: 'curl', radius: 0.0061, turnsPer10cm: 3.3, phaseSpread: 0.15, fadeIn: 0.02, profile: [[0, 1], [1, 0.5]] },
    { type: 'wave', amplitude: 0.004, wavelength: 0.05, direction: -0, profile: [[0, 1], [0.5, 0.75], [0.75, 0.5], [0.9, 0.25], [1, 0]] },
    { type: 'frizz', amplitude: 0.002, frequency: 8, fraction: 0.4, profile: [[-0, 0], [1, 1]] },
    { type: 'cut', mode: 'plane', length: 0.1, plane: { origin: [-0, 0.05, 0.1], normal: [0, -1, 0.2] } },
    { type: 'taper', profile: [[0, 1], [1, 0.2]] },
  ];
  const shared: Modifier[] = [{ type: 'clump', amount: 0.5, variation: 0, profile: [[0, 0], [1, 1]] }];
  style = freezeAll({
    ...style,
    wisps: [
      { ...shuffled, modifiers: everyType },
      { ...offGrid, modifiers: [{ type: 'curl', radius: 0.004, turnsPer10cm: 5, phaseSpread: 0, fadeIn: 0, profile: [[0, 1], [1, 1]] }] },
      ...style.wisps.slice(2).map((w) => ({ ...w, modifiers: shared })),
    ],
    defaultModifiers: [{ type: 'frizz', amplitude: 0.001, frequency: 4, fraction: 1, profile: [[0, 0], [1, 1]] }],
  });
  style = setDensity(style, { head, triangles: order.slice(-6), density: 40 });
  style = setDensity(style, { head, triangles: order.slice(-9, -6), density: 0 });
  return style;
}
