/** What the person chose in the Open dialog. */
export type OpenChoice = { kind: 'file'; file: File } | { kind: 'text'; text: string };

/**
 * Open a style: choose a `.json` file, or paste a style's text. (Dropping a
 * file anywhere on the studio works too, without this dialog.)
 */
export function openStyleDialog(): Promise<OpenChoice | null> {
  return new Promise((resolve) => {
    const dialog = document.createElement('dialog');
    dialog.className = 'panel dialog';
    dialog.dataset.testid = 'open';
    dialog.setAttribute('aria-label', 'Open a style');
    let done = false;
    const close = (value: OpenChoice | null): void => {
      if (done) return;
      done = true;
      dialog.close();
      dialog.remove();
      resolve(value);
    };
    dialog.addEventListener('cancel', (event) => {
      event.preventDefault();
      close(null);
    });
    const heading = document.createElement('h2');
    heading.textContent = 'Open a style';
    const input = document.createElement('input');
    input.type = 'file';
    input.accept = '.json,application/json';
    input.setAttribute('aria-label', 'Style file');
    input.addEventListener('change', () => {
      const file = input.files?.[0];
      if (file) close({ kind: 'file', file });
    });
    const hint = document.createElement('p');
    hint.className = 'muted';
    hint.textContent = 'Choose a .json file saved by the studio (or drop one on the studio), or paste a style’s text below.';
    const text = document.createElement('textarea');
    text.className = 'link';
    text.rows = 5;
    text.placeholder = '{ "schemaVersion": 1, … }';
    text.setAttribute('aria-label', 'Style text');
    const row = document.createElement('div');
    row.className = 'actions';
    const cancel = document.createElement('button');
    cancel.type = 'button';
    cancel.textContent = 'Cancel';
    cancel.addEventListener('click', () => close(null));
    const openText = document.createElement('button');
    openText.type = 'button';
    openText.textContent = 'Open the text';
    openText.addEventListener('click', () => close({ kind: 'text', text: text.value }));
    row.append(cancel, openText);
    dialog.append(heading, hint, input, text, row);
    document.body.appendChild(dialog);
    dialog.showModal();
  });
}
