import { beforeAll, describe, expect, it } from 'vitest';
import { placeCutPlane } from '../../src/app/editCommands';
import { modifierPanelActions, modifierPanelSource } from '../../src/app/modifierPanelWiring';
import { StyleStore } from '../../src/app/StyleStore';
import { cutPlaneGizmo } from '../../src/editor/cutPlaneGizmo';
import { EditorState, type ToolName } from '../../src/editor/EditorState';
import { EditSession } from '../../src/editor/EditSession';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import { defaultCutPlane } from '../../src/model/cutPlane';
import type { HairStyle } from '../../src/model/HairStyle';
import { defaultModifier, type CurlModifier, type CutModifier, type Modifier } from '../../src/model/modifiers';
import { freezeAll, id, styleWithWisps } from '../model/styleFixtures';

/**
 * What the Modifiers folder's controls do to the document, driven as the
 * panel drives them (begin, many updates, end) on a real edit session.
 */
let head: HeadMesh;
beforeAll(() => {
  head = buildMannequinHead();
});

const curl = defaultModifier('curl') as CurlModifier;
const threeKnots: CurlModifier = { ...curl, turnsPer10cm: 5, profile: [[0, 0.2], [0.5, 0.6], [1, 1]] };

/** The editor as the panel's actions see it: switching tools, as Editor.setTool does. */
const editorOf = (state: EditorState) => ({
  setTool: (tool: ToolName) => {
    state.tool = tool;
    state.changed();
  },
});
const noReport = (message: string): void => {
  throw new Error(message);
};

/** w1 [curl], w2 [curl with 3 knots and its own turns], w3 [curl] not selected (or the stacks given); w1 and w2 selected. */
function setup(stacks: Modifier[][] = [[curl], [threeKnots], [curl]]): { store: StyleStore; session: EditSession; state: EditorState; style: HairStyle } {
  const base = styleWithWisps(head, 3);
  const style = freezeAll({ ...base, wisps: base.wisps.map((w, i) => ({ ...w, modifiers: stacks[i]! })) });
  const store = new StyleStore(style);
  const state = new EditorState();
  state.selectWisps([id('w1'), id('w2')]);
  const session = new EditSession(store, head, state, (m) => {
    throw new Error(m);
  });
  return { store, session, state, style };
}

describe('modifierPanelActions', () => {
  it('a drag of many values is one undo step, each move applied to the document as the drag found it', () => {
    const { store, session, state, style } = setup();
    const actions = modifierPanelActions(session, state, editorOf(state), noReport);
    actions.begin('Curl radius');
    for (const radius of [0.007, 0.012, 0.009]) actions.edit(0, 'curl', { radius });
    actions.end();
    const next = store.current;
    expect(next.wisps[0]!.modifiers[0]).toEqual({ ...curl, radius: 0.009 });
    expect(next.wisps[1]!.modifiers[0]).toEqual({ ...threeKnots, radius: 0.009 });
    expect(next.wisps[2]).toBe(style.wisps[2]);
    const { undo } = session.history.snapshot();
    expect(undo).toHaveLength(1);
    expect(undo[0]!.label).toBe('Curl radius');
    session.undo();
    expect(store.current).toBe(style);
  });

  it("a profile knot sets that knot's value alone, in each selected wisp whose profile has as many knots", () => {
    const { store, session, state, style } = setup();
    const actions = modifierPanelActions(session, state, editorOf(state), noReport);
    actions.begin('Curl profile');
    actions.editKnot(0, 'curl', 1, 3, 0.4);
    actions.editKnot(0, 'curl', 1, 3, 0.3);
    actions.end();
    expect(store.current.wisps[1]!.modifiers[0]).toEqual({ ...threeKnots, profile: [[0, 0.2], [0.5, 0.3], [1, 1]] });
    // w1's profile has two knots: it is left as it is.
    expect(store.current.wisps[0]).toBe(style.wisps[0]);
    expect(session.history.snapshot().undo).toHaveLength(1);
  });

  it('add, move, remove and the default stack are one step each, named', () => {
    const { store, session, state, style } = setup();
    const actions = modifierPanelActions(session, state, editorOf(state), noReport);
    actions.add('wave');
    actions.move(1, 0, 'wave');
    actions.useForNewWisps();
    actions.remove(0, 'wave');
    expect(store.current.wisps[0]!.modifiers).toEqual([curl]);
    expect(store.current.defaultModifiers).toEqual([defaultModifier('wave'), curl]);
    expect(session.history.snapshot().undo.map((s) => s.label)).toEqual(['Add wave', 'Move wave up', 'Modifiers for new wisps', 'Remove wave']);
    for (let i = 0; i < 4; i++) session.undo();
    expect(store.current).toBe(style);
  });
});

describe('a cut switched to "across a plane" in its menu', () => {
  const lengthCut = { ...(defaultModifier('cut') as CutModifier), length: 0.06 };

  it("gets the default plane of the selected wisps (not the origin), in one step, and its gizmo shows in the Style tool", () => {
    const { store, session, state, style } = setup([[curl, lengthCut], [curl, lengthCut], [curl, lengthCut]]);
    state.tool = 'comb';
    const actions = modifierPanelActions(session, state, editorOf(state), noReport);
    actions.cutMode(1, 'plane');
    const plane = defaultCutPlane([style.wisps[0]!, style.wisps[1]!]);
    // The plane crosses the hair: below the roots, beside the first key strand, not at the head's centre.
    expect(plane.origin).not.toEqual([0, 0, 0]);
    expect(plane.origin[1]).toBeLessThan(style.wisps[0]!.keyStrand[0]![1]);
    for (const k of [0, 1]) expect(store.current.wisps[k]!.modifiers).toEqual([curl, { ...lengthCut, mode: 'plane', plane }]);
    expect(store.current.wisps[2]).toBe(style.wisps[2]);
    expect(session.history.snapshot().undo.map((s) => s.label)).toEqual(['Cut plane']);
    expect(state.tool).toBe('style');
    expect(state.cutIndex).toBe(1);
    const gizmo = cutPlaneGizmo(store.current, state, undefined, () => 0.01);
    expect(gizmo).toMatchObject({ index: 1, plane });

    // Back to a length: one more step, the plane kept in the document for next time.
    actions.cutMode(1, 'length');
    expect(store.current.wisps[0]!.modifiers[1]).toEqual({ ...lengthCut, mode: 'length', plane });
    expect(session.history.snapshot().undo.map((s) => s.label)).toEqual(['Cut plane', 'Cut mode']);
    expect(cutPlaneGizmo(store.current, state, undefined, () => 0.01)).toBeNull();
    session.undo();
    session.undo();
    expect(store.current).toBe(style);
  });
});

describe('modifierPanelSource', () => {
  it("shows the first selected wisp's stack and counts the selected wisps holding another", () => {
    const { session, state } = setup();
    const source = modifierPanelSource(session, state);
    expect(source.values()).toMatchObject({ stack: [curl], differing: 1, isDefault: false });
    state.selectWisps([id('w3'), id('w1')]);
    expect(source.values()).toMatchObject({ stack: [curl], differing: 0, isDefault: false });
    state.selectWisps([]);
    expect(source.values()).toMatchObject({ stack: null, differing: 0, isDefault: false });
  });
});

describe('the points a turn the panel warns about', () => {
  it("count the style's points per strand over the first wisp's tightest curl, turns over its key strand's length", () => {
    const { session, state, style } = setup();
    const w1 = style.wisps[0]!;
    let length = 0;
    for (let i = 1; i < w1.keyStrand.length; i++) length += Math.hypot(...([0, 1, 2].map((c) => w1.keyStrand[i]![c]! - w1.keyStrand[i - 1]![c]!) as [number, number, number]));
    const expected = (style.hair.pointsPerStrand - 1) / ((curl.turnsPer10cm * length) / 0.1);
    expect(modifierPanelSource(session, state).values().pointsPerTurn).toBeCloseTo(expected, 9);
    // A wisp without a curl has nothing to warn about.
    state.selectWisps([id('w1')]);
    session.apply('Remove curl', (d) => ({ ...d, wisps: d.wisps.map((w) => (w.id === 'w1' ? { ...w, modifiers: [] } : w)) }));
    expect(modifierPanelSource(session, state).values().pointsPerTurn).toBeNull();
  });
});

describe('Cut plane (P) over wisps whose stacks differ', () => {
  it('says which selected wisps its plane leaves out, instead of nothing', () => {
    const cut: CutModifier = { ...(defaultModifier('cut') as CutModifier), mode: 'plane' };
    const { session, state } = setup([[cut], [curl], [curl]]);
    const said: string[] = [];
    expect(placeCutPlane({ session, state, setTool: editorOf(state).setTool }, (m) => said.push(m))).toBe(true);
    expect(said).toEqual([
      'The plane moves the cut of 1 of the 2 selected wisps: 1 has no cut in place 1 of its stack (select it alone and press P to give it one).',
    ]);
    expect(state.cutIndex).toBe(0);
  });
});
