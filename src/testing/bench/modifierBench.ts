import type { Studio } from '../../app/Studio';
import { defaultModifier } from '../../model/modifiers';
import { addModifier } from '../../model/ops';
import { benchWispStyle } from './editBench';
import { strandsArrived } from './arrivals';
import { gpuFinish, hidePanels } from './gpu';

/**
 * `edit.modifier_drag_ms`: the curl-radius slider of the Wisp panel dragged
 * with mouse events on a selected 1,000-strand wisp, through the real
 * panel, op, edit session, worker and upload: from each mouse-move on the
 * slider to that wisp's new strands on the GPU (and their per-point frames
 * worked out), drawing excluded. Frames are held off while it runs, and the
 * panels are made invisible (they keep their layout, so the slider still
 * takes the events; see hidePanels for why).
 */
export async function benchModifierDrag(studio: Studio, moves: number): Promise<{ times: number[]; strands: number }> {
  const grown = benchWispStyle(studio.head);
  const wispId = grown.wisps[0]!.id;
  studio.session.open(addModifier(grown, { wispIds: [wispId], modifier: defaultModifier('curl') }));
  studio.editorState.selectWisps([wispId]);
  studio.editor.refresh();
  await studio.idle.whenIdle();
  const slider = curlRadiusSlider();
  // Open the folders around it, as a person would, by their titles.
  for (let folder = slider.closest<HTMLElement>('.lil-gui'); folder; folder = folder.parentElement?.closest<HTMLElement>('.lil-gui') ?? null) {
    if (folder.classList.contains('lil-closed')) folder.querySelector<HTMLElement>(':scope > .lil-title')!.click();
  }
  const rect = slider.getBoundingClientRect();
  if (rect.width === 0) throw new Error('the curl radius slider is not shown');
  const y = rect.top + rect.height / 2;
  const renderer = studio.viewport.renderer;
  const fire = (type: string, target: EventTarget, x: number): void => {
    target.dispatchEvent(new MouseEvent(type, { clientX: x, clientY: y, button: 0, buttons: type === 'mouseup' ? 0 : 1, bubbles: true, cancelable: true }));
  };
  const times: number[] = [];
  const showPanels = hidePanels();
  studio.viewport.frames.suspend();
  try {
    // From a third of the slider's width, in steps of a pixel: every move is a new radius.
    const from = rect.left + rect.width / 3;
    fire('mousedown', slider, from);
    await studio.idle.whenIdle();
    gpuFinish(renderer);
    for (let i = 1; i <= moves; i++) {
      const arrived = strandsArrived(studio, [wispId]);
      const start = performance.now();
      fire('mousemove', window, from + i);
      await arrived;
      studio.scene.hair.prepare(renderer);
      gpuFinish(renderer);
      times.push(performance.now() - start);
      await studio.idle.whenIdle();
    }
    fire('mouseup', window, from + moves);
  } finally {
    studio.viewport.frames.resume();
    showPanels();
  }
  await studio.idle.whenIdle();
  if (studio.session.current.wisps[0]!.modifiers[0]!.type !== 'curl') throw new Error('the drag lost the curl');
  return { times, strands: studio.scene.hair.counts().strands };
}

/** The slider of the first curl's radius in the Wisp panel's Modifiers folder. */
function curlRadiusSlider(): HTMLElement {
  for (const folder of document.querySelectorAll<HTMLElement>('#panels .lil-gui')) {
    const title = folder.querySelector(':scope > .lil-title')?.textContent ?? '';
    if (!/curl/.test(title)) continue;
    for (const controller of folder.querySelectorAll<HTMLElement>('.lil-controller')) {
      if (/^radius/.test(controller.querySelector('.lil-name')?.textContent ?? '')) {
        const slider = controller.querySelector<HTMLElement>('.lil-slider');
        if (slider) return slider;
      }
    }
  }
  throw new Error('the Wisp panel shows no curl radius slider');
}
