import { EXPORT_MAX_SIDE, EXPORT_MIN_SIDE, type PngBackground, type PngExportRequest as PngExportOptions } from '../io/pngExport';
import { button, element, modal } from './Dialogs';

/** The size offered first: twice the canvas, scaled down as a whole (keeping its shape) to fit the limit. */
export function defaultExportSize(canvas: { width: number; height: number }): { width: number; height: number } {
  const width = Math.max(1, canvas.width) * 2;
  const height = Math.max(1, canvas.height) * 2;
  const scale = Math.min(1, EXPORT_MAX_SIDE / Math.max(width, height));
  const side = (v: number): number => Math.min(EXPORT_MAX_SIDE, Math.max(EXPORT_MIN_SIDE, Math.round(v * scale)));
  return { width: side(width), height: side(height) };
}

/** What is wrong with a side as typed, or null for a whole number of pixels within the limits. */
export function sideProblem(name: string, text: string): string | null {
  const value = Number(text.trim());
  if (text.trim() === '' || !Number.isFinite(value)) return `${name}: type a number of pixels.`;
  if (!Number.isInteger(value)) return `${name}: whole pixels only.`;
  if (value < EXPORT_MIN_SIDE || value > EXPORT_MAX_SIDE) return `${name}: ${EXPORT_MIN_SIDE} to ${EXPORT_MAX_SIDE} pixels (not ${value}).`;
  return null;
}

function sideInput(label: string, value: number): HTMLInputElement {
  const input = element('input');
  input.type = 'number';
  input.min = String(EXPORT_MIN_SIDE);
  input.max = String(EXPORT_MAX_SIDE);
  input.step = '1';
  input.value = String(value);
  input.setAttribute('aria-label', label);
  return input;
}

/** A control and its text in one label (boxes and radios before their text, fields after). */
function labelled(text: string, control: HTMLInputElement): HTMLLabelElement {
  const label = element('label');
  if (control.type === 'checkbox' || control.type === 'radio') label.append(control, element('span', text));
  else label.append(element('span', text), control);
  return label;
}

/**
 * Asks for a PNG export of the view: width and height (first twice the
 * canvas, `canvas` in drawing-buffer pixels), optionally kept to the view's
 * shape, and the background. Resolves with the choice, or null on cancel.
 */
export function choosePngExport(canvas: { width: number; height: number }, background: PngBackground = 'solid'): Promise<PngExportOptions | null> {
  const start = defaultExportSize(canvas);
  const aspect = Math.max(1, canvas.width) / Math.max(1, canvas.height);
  return modal<PngExportOptions | null>(
    'Export PNG',
    (close) => {
      const hint = element('p', `The current view, drawn at this size with every strand and supersampled. ${EXPORT_MIN_SIDE} to ${EXPORT_MAX_SIDE} pixels a side.`, 'muted');
      const width = sideInput('Width in pixels', start.width);
      const height = sideInput('Height in pixels', start.height);
      const keep = element('input');
      keep.type = 'checkbox';
      keep.checked = true;
      const size = element('div', undefined, 'export-size');
      size.append(labelled('Width', width), element('span', '×'), labelled('Height', height), element('span', 'px'));

      const choices = element('div', undefined, 'export-background');
      const radios = (['solid', 'transparent'] as const).map((value) => {
        const radio = element('input');
        radio.type = 'radio';
        radio.name = 'export-background';
        radio.value = value;
        radio.checked = value === background;
        choices.append(labelled(value === 'solid' ? 'Studio background' : 'Transparent background', radio));
        return radio;
      });

      const problem = element('p', '', 'export-problem');
      problem.dataset.testid = 'export-problem';
      problem.setAttribute('role', 'alert');
      const cancel = button('Cancel');
      const go = button('Export');
      const choice = (): PngExportOptions | null => {
        const problems = [sideProblem('Width', width.value), sideProblem('Height', height.value)].filter((p): p is string => p !== null);
        problem.textContent = problems.join(' ');
        go.disabled = problems.length > 0;
        if (problems.length > 0) return null;
        return { width: Number(width.value), height: Number(height.value), background: radios.find((r) => r.checked)?.value === 'transparent' ? 'transparent' : 'solid' };
      };
      // With the shape kept, the other side follows the one typed in (shown even when it ends up out of range, so the message says why).
      width.addEventListener('input', () => {
        if (keep.checked && sideProblem('Width', width.value) === null) height.value = String(Math.max(1, Math.round(Number(width.value) / aspect)));
        choice();
      });
      height.addEventListener('input', () => {
        if (keep.checked && sideProblem('Height', height.value) === null) width.value = String(Math.max(1, Math.round(Number(height.value) * aspect)));
        choice();
      });
      keep.addEventListener('change', () => {
        if (keep.checked && sideProblem('Width', width.value) === null) height.value = String(Math.max(1, Math.round(Number(width.value) / aspect)));
        choice();
      });
      const submit = (): void => {
        const chosen = choice();
        if (chosen) close(chosen);
      };
      for (const input of [width, height]) input.addEventListener('keydown', (event) => event.key === 'Enter' && submit());
      cancel.addEventListener('click', () => close(null));
      go.addEventListener('click', submit);
      const row = element('div', undefined, 'actions');
      row.append(cancel, go);
      queueMicrotask(() => width.select());
      return [hint, size, labelled('Keep the view’s shape', keep), choices, problem, row];
    },
    null,
    'export-png',
  );
}
