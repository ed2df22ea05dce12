import type { HeadMesh } from '../geometry/head/HeadMesh';
import type { History } from '../editor/History';
import type { HairStyle } from '../model/HairStyle';
import type { LocalStore } from '../io/localStore';
import { decodeSession, encodeSession, type SavedSession, type SessionResult } from '../io/savedSession';

/** The storage key of the kept work. */
export const SESSION_KEY = 'session';
const KEY = SESSION_KEY;
/** Quiet time after a committed change before it is written (a burst of edits is one write). */
const DEBOUNCE_MS = 400;

/**
 * Keeps the work in the browser: every committed change (never a drag in
 * progress) is written a moment later, and at once when the page is hidden
 * or closed. A session that cannot be read back is moved aside, not
 * overwritten, so nothing is lost to a bad record.
 */
export class Autosaver {
  private timer: ReturnType<typeof setTimeout> | null = null;
  /** Settles when what is scheduled now has been written (tests wait on it; it is not part of idle, which frames and hair are). */
  private saved: Promise<void> = Promise.resolve();
  private settle: (() => void) | null = null;
  private writing: Promise<void> = Promise.resolve();
  private lastWritten: string | null = null;
  private failed = false;

  constructor(
    private readonly store: LocalStore,
    private readonly history: History<HairStyle>,
    private readonly unsaved: () => boolean,
    private readonly report: (message: string) => void,
    signal?: AbortSignal,
  ) {
    history.subscribe(() => {
      if (!history.inGesture) this.schedule();
    });
    // Only what is waiting for its write: encoding the whole session again when nothing changed
    // takes long enough on a large style that a closing tab may cut it short.
    const flushNow = (): void => {
      if (this.timer) void this.flush();
    };
    window.addEventListener('pagehide', flushNow, { signal });
    document.addEventListener(
      'visibilitychange',
      () => {
        if (document.visibilityState === 'hidden') flushNow();
      },
      { signal },
    );
  }

  /** The session kept from last time, or null when there is none. A record that cannot be read is kept aside under another name. */
  static async restore(store: LocalStore, head: HeadMesh): Promise<SessionResult | null> {
    let text: unknown;
    try {
      text = await store.get(KEY);
    } catch {
      return null;
    }
    if (text === undefined || text === null) return null;
    const result = decodeSession(typeof text === 'string' ? text : '', head);
    if (!result.ok) {
      try {
        await store.put(`${KEY}-unreadable-${Date.now()}`, typeof text === 'string' ? text : String(text));
      } catch {
        // Nothing more can be done; the message says the session was not restored.
      }
    }
    return result;
  }

  /** Something to save: written after a short quiet time. */
  schedule(): void {
    if (this.timer) clearTimeout(this.timer);
    if (!this.settle) this.saved = new Promise((resolve) => (this.settle = resolve));
    this.timer = setTimeout(() => void this.flush(), DEBOUNCE_MS);
  }

  /** Resolves once everything scheduled so far is written (or has failed and been reported). */
  whenSaved(): Promise<void> {
    return this.saved;
  }

  /**
   * Writes `session` as the kept work instead of the history and stops
   * keeping anything after it: the studio is about to start again on
   * another head, and the old studio's last moments must not write the old
   * head's work over it.
   */
  async replaceAndStop(session: SavedSession): Promise<void> {
    this.stopped = true;
    if (this.timer) clearTimeout(this.timer);
    this.timer = null;
    await this.writing;
    await this.store.put(KEY, encodeSession(session));
  }

  private stopped = false;

  /** Writes now what is committed (a drag under way is not). */
  async flush(): Promise<void> {
    if (this.timer) clearTimeout(this.timer);
    this.timer = null;
    if (this.stopped) {
      this.settle?.();
      this.settle = null;
      return;
    }
    const end = this.settle;
    this.settle = null;
    const text = encodeSession({ history: this.history.snapshot(), unsaved: this.unsaved(), savedAt: Date.now() });
    const write = this.writing.then(async () => {
      if (text === this.lastWritten) return;
      try {
        await this.store.put(KEY, text);
        this.lastWritten = text;
        this.failed = false;
      } catch (error) {
        if (!this.failed) this.report(`Your work could not be kept in this browser (${error instanceof Error ? error.message : String(error)}): save it to a file.`);
        this.failed = true;
      }
    });
    this.writing = write;
    try {
      await write;
    } finally {
      end?.();
    }
  }
}
