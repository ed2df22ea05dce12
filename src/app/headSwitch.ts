import type { HeadMesh } from '../geometry/head/HeadMesh';
import { buildMannequinHead } from '../geometry/head/mannequin';
import type { HeadRecord } from '../io/head/headRecord';
import type { LocalStore } from '../io/localStore';
import { emptyStyle } from '../model/HairStyle';
import { confirmDiscard, showProblem } from '../ui/Dialogs';
import { HeadPanel } from '../ui/HeadPanel';
import type { Documents } from './Documents';
import { saveHeadRecord, type LoadedHead } from './HeadLibrary';
import { ScalpPainting } from './ScalpPainting';
import type { Studio } from './Studio';

/**
 * Moves the studio onto another head: styles index a head's triangles, so a
 * new head starts a new style (after asking, when the work is unsaved). The
 * head is kept in the browser and the page starts again on it, the way it
 * starts on any kept work.
 */
export async function moveToHead(head: HeadMesh, record: HeadRecord | null, name: string, documents: Documents, store: LocalStore): Promise<boolean> {
  if (documents.unsaved) {
    const go = await confirmDiscard(
      'Style on another head?',
      `Styling on ${name} starts a new style, and the current one has changes that are not saved to a file. They will be replaced (save them first to keep them).`,
      'Discard and change heads',
    );
    if (!go) return false;
  }
  try {
    if (record) await saveHeadRecord(store, record);
    await documents.autosaver.replaceAndStop({ history: { current: emptyStyle(head, 'Untitled'), undo: [], redo: [] }, unsaved: false, savedAt: Date.now() });
  } catch (error) {
    await showProblem('The head could not be kept', `This browser would not store it (${error instanceof Error ? error.message : String(error)}). Your style is unchanged.`);
    return false;
  }
  location.reload();
  return true;
}

/** The Head panel of an imported head: what it is, and painting its scalp. */
export function showImportedHead(studio: Studio, loaded: LoadedHead, documents: Documents, store: LocalStore): ScalpPainting | null {
  const { record, report, head } = loaded;
  if (!record || !report) return null;
  const painting = new ScalpPainting(studio, head);
  const mirror = report.symmetric ? `on: ${Math.round(report.mirroredFraction * 100)} % of the scalp has a mirror image` : (report.symmetryMessage ?? 'off');
  const panel = new HeadPanel(
    studio.panelsElement,
    { file: record.name, triangles: report.triangles, scalpTriangles: head.scalpTriangles.length, mirror, scale: report.scale },
    {
      paint: (on) => (painting.on = on),
      brush: (radiusMm, erase) => {
        painting.radius = radiusMm / 1000;
        painting.erase = erase;
      },
      apply: () => void painting.applyHere(),
      discard: () => {
        painting.discard();
        panel.showScalp(painting.scalpTriangles());
      },
      mannequin: () => void moveToHead(buildMannequinHead(), null, 'the mannequin', documents, store),
    },
  );
  painting.changed$ = () => panel.showScalp(painting.scalpTriangles());
  painting.applyHere = () => applyScalp(studio, painting, record, documents, store);
  if (!report.symmetric && report.symmetryMessage) studio.notice.show(report.symmetryMessage);
  return painting;
}

/** Keeps the painted scalp with the head and starts again on it (the style and its undo steps kept). */
export async function applyScalp(studio: Studio, painting: ScalpPainting, record: HeadRecord, documents: Documents, store: LocalStore): Promise<boolean> {
  const problem = painting.problemWith(studio.store.current);
  if (problem) {
    await showProblem('The scalp was not changed', problem);
    return false;
  }
  try {
    await saveHeadRecord(store, { ...record, scalp: painting.painted.slice() });
    await documents.autosaver.replaceAndStop({ history: studio.session.history.snapshot(), unsaved: documents.unsaved, savedAt: Date.now() });
  } catch (error) {
    await showProblem('The scalp could not be kept', `This browser would not store it (${error instanceof Error ? error.message : String(error)}).`);
    return false;
  }
  location.reload();
  return true;
}
