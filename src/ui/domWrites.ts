import type { Controller, GUI } from 'lil-gui';

/*
 * DOM writes that happen only when the value differs. The panels follow the
 * store, which changes on every brush dab; an unchanged write still marks
 * the page for a style and layout pass and a new composited frame (in
 * software rendering, tens of milliseconds of the GPU thread a dab).
 */

export function setText(element: HTMLElement, text: string): void {
  if (element.textContent !== text) element.textContent = text;
}

export function setAttribute(element: Element, name: string, value: string): void {
  if (element.getAttribute(name) !== value) element.setAttribute(name, value);
}

export function setTitle(element: HTMLElement, title: string): void {
  if (element.title !== title) element.title = title;
}

export function setDisabled(element: HTMLButtonElement | HTMLSelectElement | HTMLInputElement, disabled: boolean): void {
  if (element.disabled !== disabled) element.disabled = disabled;
}

/** A lil-gui folder's title, set only when it differs. */
export function setFolderTitle(folder: GUI, title: string): void {
  if (folder._title !== title) folder.title(title);
}

const shownValues = new WeakMap<Controller, unknown>();

/**
 * Shows a controller's value again only when it differs from the one its
 * display last showed. Every display update is tracked, the controller's
 * own on user input included, so a value put back after an input the
 * studio refused is still shown.
 */
export function showValue(controller: Controller): void {
  if (!shownValues.has(controller)) {
    const update = controller.updateDisplay;
    controller.updateDisplay = function (this: Controller) {
      shownValues.set(this, this.getValue());
      return update.call(this);
    };
  } else if (Object.is(shownValues.get(controller), controller.getValue())) return;
  controller.updateDisplay();
}

/** A lil-gui controller shown or hidden, only when that changes. */
export function showController(controller: Controller, show: boolean): void {
  if (controller._hidden === !show) return;
  controller.show(show);
}
