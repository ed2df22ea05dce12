import { button, element, modal } from './Dialogs';

/** What the person chose in the Open dialog. */
export type OpenChoice = { kind: 'file'; file: File } | { kind: 'text'; text: string };

/**
 * Open a style: choose a `.json` file, or paste a style's text. (Dropping a
 * file anywhere on the studio works too, without this dialog.)
 */
export function openStyleDialog(): Promise<OpenChoice | null> {
  return modal<OpenChoice | null>(
    'Open a style',
    (close) => {
      const hint = element('p', 'Choose a .json file saved by the studio (or drop one on the studio), or paste a style’s text below.', 'muted');
      const input = element('input');
      input.type = 'file';
      input.accept = '.json,application/json';
      input.setAttribute('aria-label', 'Style file');
      input.addEventListener('change', () => {
        const file = input.files?.[0];
        if (file) close({ kind: 'file', file });
      });
      const text = element('textarea', undefined, 'link');
      text.rows = 5;
      text.placeholder = '{ "schemaVersion": 1, … }';
      text.setAttribute('aria-label', 'Style text');
      const cancel = button('Cancel');
      cancel.addEventListener('click', () => close(null));
      const openText = button('Open the text');
      openText.addEventListener('click', () => close({ kind: 'text', text: text.value }));
      const row = element('div', undefined, 'actions');
      row.append(cancel, openText);
      return [hint, input, text, row];
    },
    null,
    'open',
  );
}
