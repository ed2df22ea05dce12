import type { Editor } from '../editor/Editor';
import { FILL_SIZES } from '../editor/toolPreferences';
import { fillScalp } from '../model/ops';
import type { ToolbarItem } from '../ui/Toolbar';


/**
 * Fill (`F`) and its wisp size: the bald scalp, or the free triangles among
 * those selected, covered with new wisps shaped like their neighbours, in
 * one undo step (the fillScalp op). `freeSelection`: the selected triangles
 * no wisp grows on.
 */
export function fillCommands(editor: Editor, freeSelection: () => number[], report: (message: string) => void): ToolbarItem[] {
  const { state, session, head } = editor;
  const owned = (): number => session.current.wisps.reduce((n, w) => n + w.triangles.length, 0);
  return [
    {
      id: 'fill',
      label: 'Fill',
      key: 'f',
      title: 'Cover the bald scalp (or the selected free triangles) with wisps of the Fill size, each shaped like the wisps nearest it',
      run: () => {
        // With triangles picked (the Scalp tool), only the free ones among them; else the whole bald scalp.
        const triangles = state.triangles.size > 0 ? freeSelection() : undefined;
        if (triangles?.length === 0) return report('Every selected triangle has a wisp already: nothing to fill.');
        const wispsBefore = session.current.wisps.length;
        const ownedBefore = owned();
        if (!triangles && ownedBefore >= head.scalpTriangles.length) return report('Every scalp triangle has a wisp already: nothing to fill.');
        const args = triangles ? { head, wispArea: state.fillArea, triangles } : { head, wispArea: state.fillArea };
        // A refusal (too many wisps, too many strands) is reported by the session.
        if (!session.apply('Fill', (d) => fillScalp(d, args))) return;
        const made = session.current.wisps.length - wispsBefore;
        state.setTriangles([]);
        state.selectWisps([]);
        report(`Filled ${(owned() - ownedBefore).toLocaleString('en')} triangles with ${made.toLocaleString('en')} ${made === 1 ? 'wisp' : 'wisps'}.`);
      },
    },
    {
      kind: 'choice',
      id: 'fill-size',
      label: 'Fill size',
      title: 'How much scalp each wisp that Fill or the Add brush grows covers',
      options: () => FILL_SIZES.map((a) => ({ value: String(a), label: `${a} cm²` })),
      value: () => String(state.fillArea),
      choose: (value) => {
        const area = Number(value);
        if (!FILL_SIZES.includes(area)) return;
        state.fillArea = area;
        state.changed();
      },
    },
  ];
}
