import { Vector3 } from 'three';
import { brushRadiusAt } from '../brushRadius';
import type { HairStyle, Vec3, WispId } from '../../model/HairStyle';
import {
  bareScalp,
  combStrands,
  cutStrands,
  eraseScalp,
  deleteWisp,
  fillScalp,
  growStrands,
  mirrorTwin,
  onSymmetryPlane,
  pinchStrands,
  puffStrands,
  sampleAhead,
  slideRoots,
  smoothStrands,
  snakeHookStrands,
  strandsUnderBrush,
} from '../../model/ops';
import { DAB_SPACING, type StrokeDab } from '../../model/ops/brushes/BrushDab';
import { replacedWisps } from '../EditSession';
import type { BrushName } from '../EditorState';
import { samplePickingAhead } from '../hairUnderPointer';
import { BrushTool, withMirrorTwins, type BrushHit } from './BrushTool';
import type { ToolContext } from './Tool';

/** m the brush travels between dabs: finer steps only repeat the dab (and cost a regrow each); Puff and Grow count a pass by it. */
const STEP = DAB_SPACING;
/** m a moving brush (Comb, Snake hook, Slide) must travel before its direction counts: a shorter step is mostly noise. */
const MOVE_STEP = 0.003;

/** One dab in the head's space: where the brush is and was, its size, strength (times the pen's pressure) and root falloff. */
export function dabAt(c: ToolContext, hit: BrushHit, previous: BrushHit | null): StrokeDab {
  return {
    head: c.head,
    center: hit.at,
    axis: hit.axis,
    radius: hit.radius,
    strength: c.state.brushStrength * hit.pressure,
    falloff: c.state.brushFalloff,
    previous: previous?.at ?? hit.at,
  };
}

/** |cos| of the angle between the view and the surface's normal below which a step is not carried further along the surface. */
const GRAZING = 0.25;

/**
 * The dab with its step (previous → centre) made the way the pointer moved
 * across the view, carried onto the surface under the brush: the step less
 * its part along the view axis, then moved along that axis until it lies in
 * the plane of `normal` (the skin's at a skin hit; facing the camera on
 * hair). The raw step between two hits can point into the view: a big ring
 * lands on the nearest hair within it, a centimetre or more in front of the
 * skin, then on the skin again, and a comb laid along the skin that way
 * turned "down the side" into "up and over". On skin seen square the result
 * is the step as it was; on a slope (the top of the head from above) it keeps
 * the slope's fall, as the step between two skin hits does.
 */
export function stepOnSurface(dab: StrokeDab, normal: Vec3): StrokeDab {
  const { center, previous, axis } = dab;
  const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const l2 = dot(axis, axis) || 1;
  const raw: Vec3 = [center[0] - previous[0], center[1] - previous[1], center[2] - previous[2]];
  const along = dot(raw, axis) / l2;
  const across: Vec3 = [raw[0] - along * axis[0], raw[1] - along * axis[1], raw[2] - along * axis[2]];
  const facing = dot(axis, normal) / Math.sqrt(l2);
  const t = -dot(across, normal) / (facing < 0 ? Math.min(facing, -GRAZING) : Math.max(facing, GRAZING)) / Math.sqrt(l2);
  const step: Vec3 = [across[0] + t * axis[0], across[1] + t * axis[1], across[2] + t * axis[2]];
  return { ...dab, previous: [center[0] - step[0], center[1] - step[1], center[2] - step[2]] };
}

/** An op a key-strand brush runs at each dab; `shift`: Shift was held as the stroke began; `hit`: where the brush is. */
type StrandOp = (style: HairStyle, dab: StrokeDab, shift: boolean, hit: BrushHit) => HairStyle;

/** A point or direction reflected in the symmetry plane (x = 0). */
const reflect = (v: Vec3): Vec3 => [-v[0], v[1], v[2]];

/** The dab's mirror image: the same stroke on the other side of the head. */
export function mirroredDab(dab: StrokeDab): StrokeDab {
  return { ...dab, center: reflect(dab.center), previous: reflect(dab.previous), axis: reflect(dab.axis) };
}

function mirroredHit(c: ToolContext, hit: BrushHit): BrushHit {
  const mirror = c.head.mirror;
  return {
    ...hit,
    at: reflect(hit.at),
    normal: reflect(hit.normal),
    axis: reflect(hit.axis),
    triangle: hit.triangle >= 0 ? mirror[hit.triangle]! : -1,
    // −1 where the head has no mirror image of a triangle.
    triangles: hit.triangles.map((t) => mirror[t]!).filter((t) => t >= 0),
  };
}

/**
 * A brush on key strands: each dab runs its op on the document as the
 * stroke has left it so far, on the strands under the ring (the hair the
 * user sees, in front of the skin or off the head's outline). In symmetry
 * mode the dab runs again mirrored, on the hair under the mirrored ring, as
 * a groomer's symmetric brush does: each side keeps its own shape (a side
 * cut shorter stays shorter as both grow), rather than one side's result
 * copied over the other. The stroke is one undo step.
 */
function strandBrush(c: ToolContext, label: string, op: StrandOp, moves = false, target: 'hair' | 'scalp' = 'hair'): BrushTool<{ shift: boolean }> {
  return new BrushTool<{ shift: boolean }>(c, {
    label,
    target,
    spacing: moves ? MOVE_STEP : STEP,
    start: (_hit, p) => ({ shift: p.shift }),
    dab(stroke, hit, previous) {
      // A brush that moves hair along the stroke has no direction before its second dab.
      if (moves && !previous) return;
      const here = dabAt(c, hit, previous);
      const before = c.session.current;
      if (!c.state.symmetry) {
        c.session.accumulate((doc) => op(doc, here, stroke.shift, hit), 'changed');
      } else {
        const there = mirroredHit(c, hit);
        // Shaped wisps [] : the mirrored dab is the symmetry, so the session copies nothing across.
        c.session.accumulate((doc) => op(op(doc, here, stroke.shift, hit), mirroredDab(here), stroke.shift, there), []);
      }
      sampleReshapedWhenIdle(c, before);
    },
  });
}

/** Runs `task` once the page is idle (soon after, where the browser cannot say when it is). */
const whenIdle: (task: () => void) => void =
  typeof requestIdleCallback === 'function' ? (task) => void requestIdleCallback(() => task()) : (task) => void setTimeout(task, 0);

/**
 * The key strands a dab reshaped, sampled while the page waits for their
 * hair, for the brush's reach and for picking the hair under the pointer
 * (see sampleAhead): the stroke's next dab tests them first of all, and the
 * ones still in the document by then are ready for it.
 */
function sampleReshapedWhenIdle(c: ToolContext, before: HairStyle): void {
  const reshaped = replacedWisps(before, c.session.current);
  if (reshaped.length === 0) return;
  whenIdle(() => {
    const current = new Set(c.session.current.wisps);
    const strands = reshaped.filter((w) => current.has(w)).map((w) => w.keyStrand);
    sampleAhead(strands);
    samplePickingAhead(strands);
  });
}

/** Add: paints bald scalp, which grows wisps of the Fill size shaped from their neighbours as the stroke goes (one undo step). */
function addBrush(c: ToolContext): BrushTool<Set<number>> {
  return new BrushTool<Set<number>>(c, {
    label: 'Add wisps',
    target: 'scalp',
    spacing: STEP,
    start: () => new Set<number>(),
    dab(painted, hit) {
      const before = painted.size;
      for (const t of withMirrorTwins(c, hit.triangles)) painted.add(t);
      if (painted.size === before) return;
      const triangles = [...painted];
      // The whole painted region from the document as the stroke found it: one partition, wisps of the Fill size, not slivers per dab.
      c.session.update((doc) => fillScalp(doc, { head: c.head, triangles, wispArea: c.state.fillArea }));
    },
  });
}

/** The wisps under the brush (the hair seen there), with their mirror twins in symmetry mode. */
function wispsUnder(c: ToolContext, doc: HairStyle, hit: BrushHit): WispId[] {
  const ids = new Set(strandsUnderBrush(doc, dabAt(c, hit, null)).map((t) => doc.wisps[t.index]!.id));
  if (c.state.symmetry) {
    for (const id of [...ids]) {
      if (onSymmetryPlane(doc, c.head, id)) continue;
      const twin = mirrorTwin(doc, c.head, id);
      if (twin) ids.add(twin);
    }
  }
  return [...ids];
}

/**
 * Delete, one undo step a stroke. On the scalp, the hair growing under the
 * ring goes: its triangles leave their wisps (a wisp left with none goes
 * too), so a stroke bares about the ring's width, as a person expects,
 * however large the wisps. On hair off the skin (a fringe in front of the
 * face, strands beyond the outline), the wisps whose hair is there go.
 */
function eraseBrush(c: ToolContext): BrushTool<object> {
  return new BrushTool<object>(c, {
    label: 'Delete hair',
    target: 'hair',
    spacing: STEP,
    start: () => ({}),
    dab(_stroke, hit) {
      const before = c.session.current;
      const scalp = scalpUnder(c, hit);
      if (scalp) {
        const dab = dabAt(c, scalp, null);
        c.session.accumulate((d) => {
          const once = eraseScalp(d, dab);
          return c.state.symmetry ? eraseScalp(once, mirroredDab(dab)) : once;
        });
      } else {
        const ids = wispsUnder(c, before, hit);
        if (ids.length === 0) return;
        c.session.accumulate((d) => ids.reduce((s, wispId) => deleteWisp(s, { wispId }), d));
      }
      const left = new Set(c.session.current.wisps.map((w) => w.id));
      if (c.state.wisps.some((w) => !left.has(w))) c.state.selectWisps(c.state.wisps.filter((w) => left.has(w)));
    },
  });
}

/**
 * The brush moved down onto the scalp along its own line of sight, where
 * the skin there is scalp (the hair seen lies over the scalp it grows
 * from); null where the line meets the face or no skin at all.
 */
const sight = new Vector3();

function scalpUnder(c: ToolContext, hit: BrushHit): BrushHit | null {
  const origin = c.screen.camera.position;
  const skin = c.picker.pick(origin, sight.set(hit.axis[0], hit.axis[1], hit.axis[2]));
  if (!skin || !c.head.scalpMask[skin.triangle]) return null;
  // The ring's size there: the same millimetres, or the same screen pixels at the skin's depth.
  return { ...hit, at: [skin.point.x, skin.point.y, skin.point.z], triangle: skin.triangle, radius: brushRadiusAt(c.state, c.screen, skin.distance) };
}

/** Select: paints the wisps under the brush into the selection (Shift or a plain stroke adds; Alt takes them out). Not an edit: no undo step. */
function selectBrush(c: ToolContext): BrushTool<{ remove: boolean; selected: Set<WispId> }> {
  return new BrushTool<{ remove: boolean; selected: Set<WispId> }>(c, {
    label: null,
    target: 'hair',
    spacing: STEP,
    start: (_hit, p) => ({ remove: p.alt, selected: new Set(c.state.wisps) }),
    dab(stroke, hit) {
      for (const id of wispsUnder(c, c.session.current, hit)) {
        if (stroke.remove) stroke.selected.delete(id);
        else stroke.selected.add(id);
      }
      c.state.selectWisps([...stroke.selected]);
    },
  });
}

/**
 * Slide: re-anchors the wisps under the ring along the stroke. A wisp moves
 * only onto scalp no other wisp holds, so on a covered head a long slide
 * leaves bare scalp behind the wisps it moved; the stroke says so, and how
 * to cover it, rather than leave a bald strip to be found later.
 */
function slideBrush(c: ToolContext): BrushTool<{ bare: number; before: HairStyle }> {
  return new BrushTool<{ bare: number; before: HairStyle }>(c, {
    label: 'Slide roots',
    target: 'scalp',
    spacing: MOVE_STEP,
    start: () => ({ bare: bareScalp(c.session.current, c.head).length, before: c.session.current }),
    dab(_stroke, hit, previous) {
      if (!previous) return;
      c.session.accumulate((doc) => slideRoots(doc, dabAt(c, hit, previous)), 'changed');
    },
    finish(stroke) {
      // A stroke that moved nothing (off the scalp, into other wisps' ground, a click) would otherwise look like a broken brush.
      if (c.session.current.wisps === stroke.before.wisps) {
        c.report('Slide moved no roots: a wisp slides only over the scalp, onto scalp no other wisp holds. Drag along the scalp, toward bare scalp or with the wisps ahead under the ring too.');
        return;
      }
      const bared = bareScalp(c.session.current, c.head).length - stroke.bare;
      if (bared > 0) c.report(`Slide left ${bared} scalp triangle${bared === 1 ? '' : 's'} bare behind the wisps it moved: the Add brush (A) or Fill (F) covers them.`);
    },
  });
}

/** Every groom brush but Density (its own file), by name. */
export function groomBrushes(c: ToolContext): Record<Exclude<BrushName, 'density'>, BrushTool<unknown>> {
  return {
    comb: strandBrush(c, 'Comb', (doc, dab, _shift, hit) => combStrands(doc, stepOnSurface(dab, hit.normal)), true),
    smooth: strandBrush(c, 'Smooth', (doc, dab) => smoothStrands(doc, dab)),
    puff: strandBrush(c, 'Puff', (doc, dab) => puffStrands(doc, dab)),
    pinch: strandBrush(c, 'Pinch', (doc, dab) => pinchStrands(doc, dab)),
    'snake-hook': strandBrush(c, 'Snake hook', (doc, dab) => snakeHookStrands(doc, dab), true),
    slide: slideBrush(c),
    grow: strandBrush(c, 'Grow / shrink', (doc, dab, shift) => growStrands(doc, { ...dab, shrink: shift })),
    cut: strandBrush(c, 'Cut', (doc, dab) => cutStrands(doc, dab)),
    add: addBrush(c),
    erase: eraseBrush(c),
    select: selectBrush(c),
  } as Record<Exclude<BrushName, 'density'>, BrushTool<unknown>>;
}
