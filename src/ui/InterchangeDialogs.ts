import { button, element, modal } from './Dialogs';

/** Choose a strand file or a head mesh to import; `accept`: the file types, as an input's accept list. */
export function chooseImportFile(accept: string): Promise<File | null> {
  return modal<File | null>(
    'Import',
    (close) => {
      const hint = element(
        'p',
        'A strand file (.hair, .tfx, .data, CT2Hair .bin, or a .ply of strands) is shown on the head as an imported groom, drawn like your styled hair. ' +
          'A head mesh (.glb, .gltf, .obj, or a .ply of faces) becomes the head you style on. You can also drop either on the studio.',
        'muted',
      );
      const input = element('input');
      input.type = 'file';
      input.accept = accept;
      input.setAttribute('aria-label', 'File to import');
      input.addEventListener('change', () => {
        const file = input.files?.[0];
        if (file) close(file);
      });
      const cancel = button('Cancel');
      cancel.addEventListener('click', () => close(null));
      const row = element('div', undefined, 'actions');
      row.append(cancel);
      return [hint, input, row];
    },
    null,
    'import',
  );
}

export type ExportChoice = 'hair' | 'png' | null;

/** What to export: the generated strands as .hair, or a picture of the view. */
export function chooseExport(strands: number): Promise<ExportChoice> {
  return modal<ExportChoice>(
    'Export',
    (close) => {
      const hair = button('Strands (.hair)');
      hair.disabled = strands === 0;
      hair.title = 'The generated strands of this style in Cem Yuksel’s .hair format, in metres, with thickness and colour per point';
      hair.addEventListener('click', () => close('hair'));
      const png = button('Picture (.png)…');
      png.title = 'The view as a PNG picture at a size you choose';
      png.addEventListener('click', () => close('png'));
      const cancel = button('Cancel');
      cancel.addEventListener('click', () => close(null));
      const row = element('div', undefined, 'actions');
      row.append(cancel, hair, png);
      const note = element('p', strands === 0 ? 'This style has no hair yet: only a picture can be exported.' : `${strands.toLocaleString('en')} strands.`, 'muted');
      return [note, row];
    },
    null,
    'export',
  );
}
