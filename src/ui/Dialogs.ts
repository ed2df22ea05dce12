/**
 * Modal questions and messages over the studio, as native <dialog>s (focus
 * kept inside, Escape cancels). All text goes in as text, never as markup:
 * style names and file names come from outside.
 */

export function element<K extends keyof HTMLElementTagNameMap>(tag: K, text?: string, className?: string): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  if (text !== undefined) e.textContent = text;
  if (className) e.className = className;
  return e;
}

export function button(label: string, className = ''): HTMLButtonElement {
  const b = element('button', label, className);
  b.type = 'button';
  return b;
}

/** Opens a dialog with a heading and content; resolves with what `close` is given (Escape gives `cancelValue`). */
export function modal<T>(title: string, build: (close: (value: T) => void, dialog: HTMLDialogElement) => HTMLElement[], cancelValue: T, testId: string): Promise<T> {
  return new Promise((resolve) => {
    const dialog = element('dialog', undefined, 'panel dialog');
    dialog.dataset.testid = testId;
    dialog.setAttribute('aria-label', title);
    let done = false;
    const close = (value: T): void => {
      if (done) return;
      done = true;
      dialog.close();
      dialog.remove();
      resolve(value);
    };
    dialog.addEventListener('cancel', (event) => {
      // A file picker dismissed inside the dialog fires its own "cancel", which bubbles here: only Escape on the dialog closes it.
      if (event.target !== dialog) return;
      event.preventDefault();
      close(cancelValue);
    });
    dialog.append(element('h2', title), ...build(close, dialog));
    document.body.appendChild(dialog);
    dialog.showModal();
  });
}

/** Asks before work is discarded. Resolves true to go ahead. */
export function confirmDiscard(title: string, message: string, proceed: string): Promise<boolean> {
  return modal(
    title,
    (close) => {
      const keep = button('Keep my style');
      const go = button(proceed, 'danger');
      keep.addEventListener('click', () => close(false));
      go.addEventListener('click', () => close(true));
      const row = element('div', undefined, 'actions');
      row.append(keep, go);
      queueMicrotask(() => keep.focus());
      return [element('p', message), row];
    },
    false,
    'confirm',
  );
}

/** Says why something could not be opened; the current style is untouched. */
export function showProblem(title: string, message: string): Promise<void> {
  return modal(
    title,
    (close) => {
      const ok = button('OK');
      ok.addEventListener('click', () => close(undefined));
      const row = element('div', undefined, 'actions');
      row.append(ok);
      queueMicrotask(() => ok.focus());
      const text = element('p', message);
      text.dataset.testid = 'problem-text';
      return [text, row];
    },
    undefined,
    'problem',
  );
}

/** Shows a share link, selected for copying, with its size and whether it is already on the clipboard. */
export function showLink(url: string, copied: boolean): Promise<void> {
  return modal(
    'Share link',
    (close) => {
      const field = element('textarea', undefined, 'link');
      field.readOnly = true;
      field.value = url;
      field.rows = 3;
      field.setAttribute('aria-label', 'Link to this style');
      const bytes = new TextEncoder().encode(url).length;
      const note = element(
        'p',
        `${copied ? 'Copied to the clipboard. ' : 'Select it and copy it. '}Anyone who opens it sees this style. ${bytes.toLocaleString('en')} bytes` +
          (bytes > 8192 ? ': some chat apps cut links this long, so send the style as a file instead.' : '.'),
        'muted',
      );
      const ok = button('Done');
      ok.addEventListener('click', () => close(undefined));
      const row = element('div', undefined, 'actions');
      row.append(ok);
      queueMicrotask(() => field.select());
      return [field, note, row];
    },
    undefined,
    'share-link',
  );
}

/** A built-in style as the gallery shows it. */
export interface GalleryEntry {
  readonly id: string;
  readonly name: string;
  /** URL of its picture, or '' for none. */
  readonly thumbnail: string;
}

/** The built-in styles as pictures; one click opens one. Resolves with its id, or null when closed. */
export function chooseFromGallery(entries: readonly GalleryEntry[]): Promise<string | null> {
  return modal<string | null>(
    'Styles',
    (close) => {
      const grid = element('div', undefined, 'gallery');
      for (const entry of entries) {
        const tile = button('', 'tile');
        tile.dataset.preset = entry.id;
        tile.title = `Open “${entry.name}”`;
        if (entry.thumbnail) {
          const img = element('img');
          img.src = entry.thumbnail;
          img.alt = '';
          img.width = 128;
          img.height = 128;
          tile.append(img);
        }
        tile.append(element('span', entry.name));
        tile.addEventListener('click', () => close(entry.id));
        grid.append(tile);
      }
      const cancel = button('Close');
      cancel.addEventListener('click', () => close(null));
      const row = element('div', undefined, 'actions');
      row.append(cancel);
      return [grid, row];
    },
    null,
    'gallery',
  );
}
