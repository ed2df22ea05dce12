import type { Shortcut } from './Toolbar';

/**
 * The help overlay (`?`): three first steps for someone who has never
 * groomed here (grow, shape, fill), then every command with its keys, and
 * the pointer gestures.
 */
export class HelpOverlay {
  private readonly element: HTMLElement;

  constructor(
    parent: HTMLElement,
    private readonly shortcuts: () => Shortcut[],
    signal?: AbortSignal,
  ) {
    this.element = document.createElement('div');
    this.element.id = 'help';
    this.element.className = 'message help';
    this.element.setAttribute('role', 'dialog');
    this.element.setAttribute('aria-label', 'Shortcuts');
    this.element.hidden = true;
    this.element.addEventListener('click', (e) => {
      if (e.target === this.element || (e.target as HTMLElement).dataset.close !== undefined) this.hide();
    });
    window.addEventListener(
      'keydown',
      (e) => {
        if (e.key === 'Escape' && !this.element.hidden) this.hide();
      },
      { signal },
    );
    parent.appendChild(this.element);
  }

  toggle(): void {
    if (this.element.hidden) this.show();
    else this.hide();
  }

  show(): void {
    const start = document.createElement('h1');
    start.textContent = 'First steps';
    const steps = document.createElement('ol');
    steps.className = 'first-steps';
    for (const step of FIRST_STEPS) {
      const li = document.createElement('li');
      li.textContent = step;
      steps.appendChild(li);
    }
    const heading = document.createElement('h1');
    heading.textContent = 'Shortcuts';
    const table = document.createElement('table');
    let group: string | undefined;
    const rows: Array<[string, string]> = [];
    for (const { keys, label, title, group: g } of this.shortcuts()) {
      // A group's heading row once, before its first command (select, shape, length, add and remove).
      if (g && g !== group) rows.push(['', g]);
      group = g;
      rows.push([keys.join(' or '), g ? `${label}: ${title}` : title]);
    }
    rows.push(
      ['Drag on the background', 'Orbit the camera (right drag pans, wheel zooms)'],
      ['R + drag', 'Turn the styling arrows about the active (red) arrow'],
      ['Shift + click', 'Add a wisp to the selection, or triangles to the scalp selection'],
      ['Alt + drag', 'Remove triangles from the scalp selection, or wisps with the Select brush'],
      ['Shift + drag', 'Shrink with the Grow / Shrink brush'],
      ['Pen', 'Pressing harder makes a brush stronger'],
      ['One finger', 'Styles with the tool on, as the mouse does (a touch screen)'],
      ['Two fingers', 'Orbit the camera, pinch to zoom (a touch screen)'],
      ['Esc', 'Cancel a drag, or clear the selection'],
    );
    for (const [keys, what] of rows) {
      const tr = document.createElement('tr');
      if (keys === '') tr.className = 'group';
      const k = document.createElement('th');
      k.textContent = keys;
      const d = document.createElement('td');
      d.textContent = what;
      tr.append(k, d);
      table.appendChild(tr);
    }
    const close = document.createElement('button');
    close.type = 'button';
    close.textContent = 'Close';
    close.dataset.close = '';
    this.element.replaceChildren(start, steps, heading, table, close);
    this.element.hidden = false;
  }

  hide(): void {
    this.element.hidden = true;
  }
}

/** A style in three steps: the studio's way of working, not a list of keys. */
const FIRST_STEPS = [
  'Grow: press S, click a spot of scalp (or paint a small patch), then G. A wisp grows there, shaped like the wisps around it; the Scalp tool stays on for the next one.',
  'Shape: press V, click the wisp, and drag the dots of its key strand along the arrows, or press C and comb over the hair. The Wisp panel adds curl, clump and frizz.',
  'Fill: press F. The rest of the scalp is covered with wisps that lie like yours. Ctrl+Z undoes any step.',
];
