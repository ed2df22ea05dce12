import { KEPT_GROOM_FILE_KEY, KEPT_GROOM_VIEW_KEY, readKeptGroomFile, readKeptGroomView, type KeptGroomFile, type KeptGroomView } from '../io/groom/keptGroom';
import type { LocalStore } from '../io/localStore';

/** What the groom import tells the keeper, so that the groom is there again on the next visit. */
export interface GroomKeeping {
  /** A new groom was imported: its file replaces any kept before. */
  keepFile(file: File): void;
  /** How it is shown now (placement, width, beside the style or alone). */
  keepView(view: KeptGroomView): void;
  /** It was removed: nothing is kept. */
  forget(): void;
}

/** The groom kept from the last visit, a reason it cannot come back, or nothing kept. */
export type KeptGroom = { readonly file: KeptGroomFile; readonly view: KeptGroomView | null } | { readonly problem: string } | null;

/**
 * Keeps the imported groom in this browser's storage, in the order it was
 * told (a view is never written before its file, nor after a removal), and
 * says once when the storage refuses: the groom on screen is unaffected.
 */
export class GroomKeeper implements GroomKeeping {
  private writes: Promise<void> = Promise.resolve();
  private warned = false;

  /** `idle`: each write counts as work under way, so the studio is idle only once what it was told is kept. */
  constructor(
    private readonly store: LocalStore,
    private readonly notify: (message: string) => void,
    private readonly idle: { begin(): () => void },
  ) {}

  keepFile(file: File): void {
    this.write(async () => {
      // The old view belongs to the old file: gone first, so a failed write of the new file leaves no mismatch.
      await this.store.delete(KEPT_GROOM_VIEW_KEY);
      await this.store.put(KEPT_GROOM_FILE_KEY, { name: file.name, blob: file });
    });
  }

  keepView(view: KeptGroomView): void {
    this.write(() => this.store.put(KEPT_GROOM_VIEW_KEY, { ...view, placement: { ...view.placement } }));
  }

  forget(): void {
    this.write(async () => {
      await this.store.delete(KEPT_GROOM_FILE_KEY);
      await this.store.delete(KEPT_GROOM_VIEW_KEY);
    });
  }

  /** The groom kept last time. A record that does not read is a problem, never thrown: the studio starts without the groom. */
  static async load(store: LocalStore): Promise<KeptGroom> {
    let fileRecord: unknown;
    let viewRecord: unknown;
    try {
      fileRecord = await store.get(KEPT_GROOM_FILE_KEY);
      if (fileRecord === undefined) return null;
      viewRecord = await store.get(KEPT_GROOM_VIEW_KEY);
    } catch {
      // No storage here (or it is blocked): nothing was kept.
      return null;
    }
    const file = readKeptGroomFile(fileRecord);
    if (!file.ok) return { problem: file.message };
    if (viewRecord === undefined) return { file: file.value, view: null };
    const view = readKeptGroomView(viewRecord);
    // A view that does not read loses only the placement: the groom is fitted again.
    return { file: file.value, view: view.ok ? view.value : null };
  }

  private write(step: () => Promise<void>): void {
    const end = this.idle.begin();
    this.writes = this.writes
      .then(step)
      .catch((error: unknown) => {
        if (this.warned) return;
        this.warned = true;
        this.notify(`The groom is shown, but this browser would not keep it for your next visit: ${error instanceof Error ? error.message : String(error)}.`);
      })
      .finally(end);
  }
}
