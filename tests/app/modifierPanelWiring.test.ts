import { beforeAll, describe, expect, it } from 'vitest';
import { modifierPanelActions, modifierPanelSource } from '../../src/app/modifierPanelWiring';
import { StyleStore } from '../../src/app/StyleStore';
import { EditorState } from '../../src/editor/EditorState';
import { EditSession } from '../../src/editor/EditSession';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import type { HairStyle } from '../../src/model/HairStyle';
import { defaultModifier, type CurlModifier, type Modifier } from '../../src/model/modifiers';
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

/** w1 [curl], w2 [curl with 3 knots and its own turns], w3 [curl] not selected; w1 and w2 selected. */
function setup(): { store: StyleStore; session: EditSession; state: EditorState; style: HairStyle } {
  const base = styleWithWisps(head, 3);
  const stacks: Modifier[][] = [[curl], [threeKnots], [curl]];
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
    const actions = modifierPanelActions(session, state);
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
    const actions = modifierPanelActions(session, state);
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
    const actions = modifierPanelActions(session, state);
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

describe('modifierPanelSource', () => {
  it("shows the first selected wisp's stack and counts the selected wisps holding another", () => {
    const { session, state } = setup();
    const source = modifierPanelSource(session, state);
    expect(source.values()).toEqual({ stack: [curl], differing: 1, isDefault: false });
    state.selectWisps([id('w3'), id('w1')]);
    expect(source.values()).toEqual({ stack: [curl], differing: 0, isDefault: false });
    state.selectWisps([]);
    expect(source.values()).toEqual({ stack: null, differing: 0, isDefault: false });
  });
});
