import type { EditorState } from '../editor/EditorState';
import type { EditSession } from '../editor/EditSession';
import type { HairStyle, Wisp } from '../model/HairStyle';
import { defaultModifier, sameStack, type Profile } from '../model/modifiers';
import { addModifier, editModifier, moveModifier, removeModifier, setDefaultModifiers } from '../model/ops';
import type { CutMode, ModifierStackActions, ModifierStackSource } from '../ui/ModifierStackPanel';
import { placeCutPlane, type CutPlaneHost } from './editCommands';

const selectedWisps = (style: HairStyle, state: EditorState): Wisp[] => {
  const ids = new Set(state.wisps);
  const byId = new Map(style.wisps.filter((w) => ids.has(w.id)).map((w) => [w.id, w]));
  return state.wisps.map((id) => byId.get(id)).filter((w): w is Wisp => w !== undefined);
};

/** What the Modifiers folder shows: the first selected wisp's stack, and how many other selected wisps hold another. */
export function modifierPanelSource(session: EditSession, state: EditorState): ModifierStackSource {
  return {
    values: () => {
      const style = session.current;
      const [first, ...others] = selectedWisps(style, state);
      if (!first) return { stack: null, differing: 0, isDefault: false, pointsPerTurn: null };
      return {
        stack: first.modifiers,
        pointsPerTurn: pointsPerTurn(first, style.hair.pointsPerStrand),
        differing: others.filter((w) => !sameStack(w.modifiers, first.modifiers)).length,
        isDefault: sameStack(first.modifiers, style.defaultModifiers),
      };
    },
    subscribe: (listener) => {
      const a = session.subscribe(listener);
      const b = state.subscribe(listener);
      return () => {
        a();
        b();
      };
    },
  };
}

/**
 * What the Modifiers folder's controls do, to every selected wisp (and
 * its twin in symmetry mode): buttons and menus are one undo step each; a
 * slider drag is one step, each move applied afresh to the document as
 * the drag found it, so only the selected wisps change (and grow again).
 * A cut switched to "across a plane" gets the default plane and shows its
 * gizmo, as Cut plane (P) does (`editor`: where the gizmo is shown).
 */
export function modifierPanelActions(session: EditSession, state: EditorState, editor: Pick<CutPlaneHost, 'setTool'>, report: (message: string) => void): ModifierStackActions {
  const ids = () => [...state.wisps];
  const host: CutPlaneHost = { session, state, setTool: (tool) => editor.setTool(tool) };
  return {
    begin: (label) => session.begin(label),
    end: () => session.commit(),
    add: (type) => {
      const wispIds = ids();
      session.apply(`Add ${type}`, (d) => addModifier(d, { wispIds, modifier: defaultModifier(type) }), wispIds);
    },
    remove: (index, type) => {
      const wispIds = ids();
      session.apply(`Remove ${type}`, (d) => removeModifier(d, { wispIds, index, type }), wispIds);
    },
    move: (from, to, type) => {
      const wispIds = ids();
      session.apply(`Move ${type} ${to < from ? 'up' : 'down'}`, (d) => moveModifier(d, { wispIds, from, to, type }), wispIds);
    },
    edit: (index, type, changes) => {
      const wispIds = ids();
      session.update((d) => editModifier(d, { wispIds, index, type, changes }), wispIds);
    },
    cutMode: (index, mode: CutMode) => {
      // A plane at the origin would cut nothing where the hair is: the plane Cut plane (P) places instead, its gizmo shown.
      if (mode === 'plane') return void placeCutPlane(host, report, index);
      const wispIds = ids();
      session.apply('Cut mode', (d) => editModifier(d, { wispIds, index, type: 'cut', changes: { mode } }), wispIds);
    },
    editKnot: (index, type, knot, knots, value) => {
      const wispIds = ids();
      // Each wisp keeps its own knots' places and other values: only this knot's value is set.
      session.update(
        (d) =>
          wispIds.reduce((s, wispId) => {
            const m = s.wisps.find((w) => w.id === wispId)?.modifiers[index];
            if (m?.type !== type || !('profile' in m) || m.profile.length !== knots) return s;
            const profile: Profile = m.profile.map(([at, v], k) => [at, k === knot ? value : v]);
            return editModifier(s, { wispIds: [wispId], index, type, changes: { profile } });
          }, d),
        wispIds,
      );
    },
    useForNewWisps: () => {
      const first = state.wisp ? session.current.wisps.find((w) => w.id === state.wisp) : undefined;
      if (first) session.apply('Modifiers for new wisps', (d) => setDefaultModifiers(d, { modifiers: first.modifiers }));
    },
  };
}

/** Points per turn of the wisp's tightest curl: its key strand's length in turns, over the style's points per strand. */
function pointsPerTurn(wisp: Wisp, pointsPerStrand: number): number | null {
  let turns = 0;
  for (const m of wisp.modifiers) if (m.type === 'curl' && m.radius > 0) turns = Math.max(turns, m.turnsPer10cm);
  if (turns === 0) return null;
  let length = 0;
  for (let i = 1; i < wisp.keyStrand.length; i++) {
    const a = wisp.keyStrand[i - 1]!;
    const b = wisp.keyStrand[i]!;
    length += Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
  }
  return (pointsPerStrand - 1) / ((turns * length) / 0.1);
}
