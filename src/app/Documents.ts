import { sentence } from '../model/sentence';
import type { HeadMesh } from '../geometry/head/HeadMesh';
import { emptyStyle, type HairStyle } from '../model/HairStyle';
import { LocalStore } from '../io/localStore';
import { loadPreset, type PresetEntry } from '../io/presets';
import { readStyleFile, readStyleText, styleFileName, styleToText, type ReadResult } from '../io/readStyle';
import { isShareFragment } from '../io/shareFragment';
import type { SavedSession } from '../io/savedSession';
import { chooseFromGallery, confirmDiscard, showLink, showProblem } from '../ui/Dialogs';
import { openStyleDialog } from '../ui/OpenDialog';
import type { ToolbarItem } from '../ui/Toolbar';
import { download } from '../ui/download';
import type { History } from '../editor/History';
import { Autosaver } from './Autosaver';
import type { IdleTracker } from './IdleTracker';
import type { StyleStore } from './StyleStore';

/** What Documents works with: the style and its undo history, and how to say things. */
export interface DocumentsHost {
  readonly head: HeadMesh;
  readonly store: Pick<StyleStore, 'current' | 'subscribe'>;
  readonly history: History<HairStyle>;
  /** Replaces the whole style: undo starts again from it. */
  openStyle(style: HairStyle): void;
  /** The work kept from last time comes back, undo and redo steps included. */
  restoreHistory(snapshot: SavedSession['history']): void;
  readonly notify: (message: string) => void;
  readonly idle: IdleTracker;
  /** Ends the listeners on the window and the page (the studio moving to another head). */
  readonly signal?: AbortSignal;
}

/** Where a style being opened came from, for the questions and messages about it. */
type Source = 'preset' | 'file' | 'text' | 'link' | 'new';

const PROBLEM_TITLE: Record<Source, string> = {
  preset: 'The style could not be opened',
  file: 'The file could not be opened',
  text: 'The text could not be opened',
  link: 'The link could not be opened',
  new: 'A new style could not be started',
};

/**
 * Styles as documents: opening (gallery, file, drop, paste, link), saving to
 * a file, share links, and keeping the work in the browser. Work that has
 * not been saved to a file is never replaced without asking; input that
 * cannot be opened says why and leaves the current style as it is.
 */
export class Documents {
  /** The document as last opened or saved to a file; the work is unsaved when the current one differs. */
  private baseline: HairStyle | null;
  readonly autosaver: Autosaver;
  private busy = false;

  private readonly head: HeadMesh;

  constructor(
    private readonly host: DocumentsHost,
    private readonly presets: readonly PresetEntry[],
    store: LocalStore,
    restored: SavedSession | null,
  ) {
    this.head = host.head;
    if (restored) host.restoreHistory(restored.history);
    this.baseline = restored?.unsaved ? null : host.store.current;
    this.autosaver = new Autosaver(store, host.history, () => this.unsaved, host.notify, host.signal);
    host.store.subscribe(() => this.showTitle());
    this.showTitle();
    this.listenForPaste();
    window.addEventListener('hashchange', () => void this.openFromAddress(), { signal: host.signal });
  }

  /** The file commands on the top toolbar. */
  toolbarItems(): ToolbarItem[] {
    return [
      { id: 'gallery', label: 'Styles', title: 'Open a built-in style from the gallery', run: () => void this.openGallery() },
      { id: 'new', label: 'New', title: 'Start a new style on a bald head', run: () => void this.newStyle() },
      { id: 'open', label: 'Open', title: 'Open a style file (.json), or paste a style', key: 'mod+o', run: () => void this.openDialog() },
      { id: 'save', label: 'Save', title: 'Save the style as a .json file', key: 'mod+s', run: () => this.save() },
      { id: 'link', label: 'Link', title: 'A link that opens this style, to share', run: () => void this.shareLink() },
    ];
  }

  get unsaved(): boolean {
    return this.host.store.current !== this.baseline;
  }

  /** Replaces the style, asking first when that would discard unsaved work. Resolves whether it was opened. */
  async open(style: HairStyle, source: Source, ask = true): Promise<boolean> {
    if (ask && this.unsaved && this.host.store.current !== style) {
      const what = source === 'new' ? 'Start a new style' : `Open “${style.name || 'Untitled'}”`;
      const go = await confirmDiscard(
        `${what}?`,
        `“${this.host.store.current.name || 'Untitled'}” has changes that are not saved to a file. They will be replaced (save them first to keep them).`,
        source === 'new' ? 'Discard and start anew' : 'Discard and open',
      );
      if (!go) return false;
    }
    // Opening resets the undo history, which schedules the autosave.
    this.host.openStyle(style);
    this.baseline = style;
    this.showTitle();
    return true;
  }

  async newStyle(): Promise<boolean> {
    return this.open(emptyStyle(this.head, 'Untitled'), 'new');
  }

  async openPreset(id: string): Promise<boolean> {
    const entry = this.presets.find((p) => p.id === id);
    if (!entry) {
      await showProblem(PROBLEM_TITLE.preset, `There is no built-in style “${id.slice(0, 60)}”.`);
      return false;
    }
    return this.withIdle(async () => {
      let style: HairStyle;
      try {
        style = await loadPreset(entry, this.head);
      } catch (error) {
        await showProblem(PROBLEM_TITLE.preset, error instanceof Error ? error.message : String(error));
        return false;
      }
      return this.open(style, 'preset');
    });
  }

  async openGallery(): Promise<boolean> {
    const id = await chooseFromGallery(this.presets.map((p) => ({ id: p.id, name: p.name, thumbnail: p.thumbnail })));
    return id ? this.openPreset(id) : false;
  }

  async openDialog(): Promise<boolean> {
    const choice = await openStyleDialog();
    if (!choice) return false;
    return choice.kind === 'file' ? this.openFile(choice.file) : this.openText(choice.text);
  }

  async openFile(file: File): Promise<boolean> {
    return this.openResult(await readStyleFile(file, this.head), 'file');
  }

  async openText(text: string): Promise<boolean> {
    return this.openResult(readStyleText(text, this.head, 'The pasted text'), 'text');
  }

  /** A `#s=…` fragment: the style it carries, or a message; the current style stays either way until the person agrees. */
  async openFragment(fragment: string): Promise<boolean> {
    const { readShareFragment } = await import('../io/shareLink');
    return this.openResult(readShareFragment(fragment, this.head), 'link');
  }

  /** Opens what the address asks for (a share link in the fragment), then clears it so a reload brings back the kept work. */
  async openFromAddress(): Promise<boolean> {
    const fragment = location.hash;
    if (!isShareFragment(fragment)) return false;
    history.replaceState(null, '', location.pathname + location.search);
    return this.openFragment(fragment);
  }

  /** Downloads the style as a `.json` file; the work counts as saved. */
  save(): void {
    const style = this.host.store.current;
    const fileName = styleFileName(style);
    download(new Blob([styleToText(style)], { type: 'application/json' }), fileName);
    this.baseline = style;
    this.autosaver.schedule();
    this.showTitle();
    this.host.notify(`Saved as ${fileName}.`);
  }

  /** The link that opens the current style (the link codec loads the first time one is made or opened). */
  async link(): Promise<string> {
    const { shareFragment } = await import('../io/shareLink');
    return `${location.origin}${location.pathname}#${shareFragment(this.host.store.current, this.head)}`;
  }

  async shareLink(): Promise<void> {
    const url = await this.link();
    let copied = false;
    try {
      await navigator.clipboard.writeText(url);
      copied = true;
    } catch {
      copied = false;
    }
    await showLink(url, copied);
  }

  private async openResult(result: ReadResult, source: Source): Promise<boolean> {
    if (!result.ok) {
      await showProblem(PROBLEM_TITLE[source], `${sentence(result.error.message)} Your current style is unchanged.`);
      return false;
    }
    return this.open(result.style, source);
  }

  private async withIdle<T>(work: () => Promise<T>): Promise<T> {
    const end = this.host.idle.begin();
    try {
      return await work();
    } finally {
      end();
    }
  }

  private showTitle(): void {
    const name = this.host.store.current.name || 'Untitled';
    const title = `${this.unsaved ? '• ' : ''}${name} — Hair Studio`;
    // The store changes on every brush dab; setting the same title again still cost the browser some 4 ms.
    if (document.title !== title) document.title = title;
  }

  /** Style text pasted onto the studio (not into a field) opens it; anything else is left alone. */
  private listenForPaste(): void {
    document.addEventListener('paste', (event) => {
      const target = event.target as HTMLElement | null;
      if (target && (target.isContentEditable || target.tagName === 'INPUT' || target.tagName === 'TEXTAREA')) return;
      if (document.querySelector('dialog[open]')) return;
      const text = event.clipboardData?.getData('text/plain') ?? '';
      const trimmed = text.trim();
      if (isShareFragment(trimmed.replace(/^[^#]*#/, ''))) {
        event.preventDefault();
        void this.openFragment(trimmed.replace(/^[^#]*#/, ''));
      } else if (trimmed.startsWith('{')) {
        event.preventDefault();
        void this.openText(text);
      }
    }, { signal: this.host.signal });
  }
}
