import type { HeadMesh } from '../geometry/head/HeadMesh';
import type { HeadRecord } from '../io/head/headRecord';
import type { LocalStore } from '../io/localStore';
import type { SavedHistory, SavedSession } from '../io/savedSession';
import { emptyStyle, type HairStyle } from '../model/HairStyle';
import { confirmDiscard, showProblem } from '../ui/Dialogs';
import { saveHeadRecord } from './HeadLibrary';

/** What moving to another head needs of the work: whether it is saved, its history, and keeping it for the next start. */
export interface KeptWork {
  /** Whether the style has changes not saved to a file. */
  unsaved(): boolean;
  /** The committed undo history now. */
  history(): SavedHistory;
  /** Writes `session` as the kept work and keeps nothing after it (the page is about to start again). */
  keepAndStop(session: SavedSession): Promise<void>;
}

/**
 * Moving the studio onto another head, or onto a newly painted scalp:
 * styles index a head's triangles, so every part of the studio is built for
 * one head. The head is kept in the browser with the work, and the studio
 * starts again on it, the way it starts on any kept work: the app builds a
 * new studio on the page (`restart`; a plain page load where none is given).
 */
export class HeadSwitch {
  constructor(
    private readonly work: KeptWork,
    private readonly store: LocalStore,
    private readonly restart: () => void = () => location.reload(),
  ) {}

  /** Another head starts a new style (after asking, when the work is unsaved). Resolves whether the studio moves. */
  async moveTo(head: HeadMesh, record: HeadRecord | null, name: string): Promise<boolean> {
    if (this.work.unsaved()) {
      const go = await confirmDiscard(
        'Style on another head?',
        `Styling on ${name} starts a new style, and the current one has changes that are not saved to a file. They will be replaced (save them first to keep them).`,
        'Discard and change heads',
      );
      if (!go) return false;
    }
    try {
      if (record) await saveHeadRecord(this.store, record);
      await this.work.keepAndStop({ history: { current: emptyStyle(head, 'Untitled'), undo: [], redo: [] }, unsaved: false, savedAt: Date.now() });
    } catch (error) {
      await showProblem('The head could not be kept', `This browser would not store it (${describe(error)}). Your style is unchanged.`);
      return false;
    }
    this.restart();
    return true;
  }

  /**
   * Keeps a painted scalp with the head and starts again on it, the style
   * and its undo steps kept. Refused, with the reason, when the style would
   * not fit the painted scalp.
   */
  async applyScalp(record: HeadRecord, scalp: { painted: Uint8Array; problemWith(style: HairStyle): string | null }, style: HairStyle): Promise<boolean> {
    const problem = scalp.problemWith(style);
    if (problem) {
      await showProblem('The scalp was not changed', problem);
      return false;
    }
    try {
      await saveHeadRecord(this.store, { ...record, scalp: scalp.painted.slice() });
      await this.work.keepAndStop({ history: this.work.history(), unsaved: this.work.unsaved(), savedAt: Date.now() });
    } catch (error) {
      await showProblem('The scalp could not be kept', `This browser would not store it (${describe(error)}).`);
      return false;
    }
    this.restart();
    return true;
  }
}

function describe(error: unknown): string {
  return error instanceof Error ? error.message : String(error);
}
