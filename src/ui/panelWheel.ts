/**
 * The wheel scrolls the panels; it never edits a value. lil-gui turns a
 * wheel over a slider or number field into a change of its value, so a
 * person scrolling a long Wisp panel would silently edit whatever slid
 * under the cursor (every selected wisp's, at that). Stopped here, on the
 * way down to the control, the event still scrolls the panel.
 */
export function keepWheelForScrolling(panels: HTMLElement): void {
  panels.addEventListener(
    'wheel',
    (event) => {
      if (event.target instanceof Element && event.target.closest('.lil-slider, .lil-controller input')) event.stopPropagation();
    },
    { capture: true },
  );
}
