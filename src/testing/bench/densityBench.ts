import type { Studio } from '../../app/Studio';
import { setDensity } from '../../model/ops';
import { gpuFinish, hidePanels } from './gpu';
import { scalpPixel } from './scalpPixel';

/**
 * `edit.density_dab_ms` and `edit.full_regen_ms`: one density dab of the
 * brush (8 mm, 100 strands/cm² onto the style's 150) by pointer events on
 * the canvas, through the real tool, op, hair client, worker and upload —
 * from the pointer-down to every regrown wisp's strands on the GPU — against
 * a density change over the whole scalp sent down the same path (store →
 * client → worker → upload), which regrows every wisp; both until the GPU
 * has the strands and their per-point frames. Drawing is left out: frames
 * are held off (a software frame of a full head takes seconds), and so are
 * the panels and bars (see hidePanels). Each edit is undone, untimed,
 * before the next.
 */
export async function benchDensityDab(studio: Studio, dabs: number, regens: number): Promise<{ dab: number[]; full: number[]; strands: number }> {
  const { head, editorState: state, viewport } = studio;
  const canvas = viewport.renderer.domElement;
  const renderer = viewport.renderer;
  const finish = (): void => gpuFinish(renderer);
  studio.editor.setTool('density');
  // 8 mm on the head, whatever the window's size.
  state.brushRadiusUnit = 'scene';
  state.brushRadius = 0.008;
  state.brushDensity = 100;
  state.changed();
  await studio.idle.whenIdle();
  viewport.frames.suspend();
  const showPanels = hidePanels();
  try {
    const at = scalpPixel(studio);
    const rect = canvas.getBoundingClientRect();
    const fire = (type: string): void => {
      canvas.dispatchEvent(new PointerEvent(type, { clientX: rect.left + at.x, clientY: rect.top + at.y, pointerId: 9, button: 0, buttons: type === 'pointerup' ? 0 : 1, bubbles: true, cancelable: true, isPrimary: true }));
    };
    /** Waits for the hair client's jobs (frames are held, so idle means the worker is done) and uploads what came back. */
    const uploaded = async (): Promise<void> => {
      await studio.idle.whenIdle();
      studio.scene.hair.prepare(renderer);
      finish();
    };
    const undo = async (): Promise<void> => {
      studio.session.undo();
      await uploaded();
    };
    const everyTriangle = [...head.scalpTriangles];
    const dab: number[] = [];
    const full: number[] = [];
    const dabOnce = async (): Promise<number> => {
      const before = studio.store.current;
      const start = performance.now();
      fire('pointerdown');
      fire('pointerup');
      await uploaded();
      const ms = performance.now() - start;
      if (studio.store.current === before) throw new Error('the dab changed nothing: the brush missed the scalp');
      await undo();
      return ms;
    };
    // Software WebGL runs behind the page: the frames drawn before this are still being rasterised. Let them finish, and warm up.
    finish();
    await dabOnce();
    for (let i = 0; i < Math.max(dabs, regens); i++) {
      if (i < dabs) dab.push(await dabOnce());
      if (i < regens) {
        const start = performance.now();
        studio.session.apply('Density', (doc) => setDensity(doc, { head, triangles: everyTriangle, density: 100 }));
        await uploaded();
        full.push(performance.now() - start);
        await undo();
      }
    }
    return { dab, full, strands: studio.hair.counts().strands };
  } finally {
    showPanels();
    viewport.frames.resume();
    studio.editor.setTool('style');
    await studio.idle.whenIdle();
  }
}
