import type { HeadMesh } from '../../geometry/head/HeadMesh';
import { emptyStyle, type HairStyle } from '../../model/HairStyle';
import { createWisp } from '../../model/ops';
import type { Studio } from '../../app/Studio';
import { strandsArrived } from './arrivals';
import { gpuFinish, hidePanels, settle } from './gpu';

/**
 * `edit.update_ms`: a control point of a 1,000-strand wisp dragged with
 * pointer events on the canvas, through the real tool, op, worker and
 * upload: from each pointer-move to that wisp's new strands on the GPU
 * (and their per-point frames worked out): the preview quarter a drag
 * draws, its other strands growing when it ends. Drawing excluded: frames are
 * held off while it runs (in software WebGL the page composites each new
 * frame on the GPU thread after it is drawn, which a later wait for the GPU
 * would count), and so are the panels (see hidePanels).
 */
export async function benchEditUpdate(studio: Studio, moves: number): Promise<{ times: number[]; strands: number }> {
  const style = benchWispStyle(studio.head);
  const wispId = style.wisps[0]!.id;
  studio.session.open(style);
  await studio.idle.whenIdle();
  const canvas = studio.viewport.renderer.domElement;
  const rect = canvas.getBoundingClientRect();
  const point = 3;
  studio.editorState.selectWisps([wispId]);
  studio.editorState.selectPoint(point);
  studio.editorState.axis = 1;
  studio.editor.refresh();
  const at = studio.editor.screen.project(studio.store.current.wisps[0]!.keyStrand[point]!);
  const fire = (type: string, x: number, y: number): void => {
    canvas.dispatchEvent(new PointerEvent(type, { clientX: rect.left + x, clientY: rect.top + y, pointerId: 7, button: 0, buttons: type === 'pointerup' ? 0 : 1, bubbles: true, cancelable: true, isPrimary: true }));
  };
  const renderer = studio.viewport.renderer;
  const times: number[] = [];
  const showPanels = hidePanels();
  studio.viewport.frames.suspend();
  fire('pointerdown', at.x, at.y);
  // Past the tool's 2-pixel dead zone, so every timed move is a real edit.
  fire('pointermove', at.x + 3, at.y - 3);
  await studio.idle.whenIdle();
  // Software WebGL runs behind the page: let the frames drawn so far finish first.
  gpuFinish(renderer);
  for (let i = 1; i <= moves; i++) {
    const arrived = strandsArrived(studio, [wispId]);
    // As for a brush dab: no repaint of the page left over from before (the first move enabled Undo).
    await settle(renderer);
    const start = performance.now();
    fire('pointermove', at.x + 3 + i, at.y - 3 - 2 * i);
    await arrived;
    studio.scene.hair.prepare(renderer);
    gpuFinish(renderer);
    times.push(performance.now() - start);
    await studio.idle.whenIdle();
  }
  fire('pointerup', at.x + 3 + moves, at.y - 3 - 2 * moves);
  studio.viewport.frames.resume();
  await studio.idle.whenIdle();
  showPanels();
  return { times, strands: studio.scene.hair.counts().strands };
}

/** A bald style with one wisp of about 1,000 strands of 32 points (triangles from the 5,000th scalp triangle on): what the edit benchmarks drag. */
export function benchWispStyle(head: HeadMesh): HairStyle {
  const triangles: number[] = [];
  const base = emptyStyle(head, 'bench');
  for (let i = 5000, expected = 0; expected < 1000; i++) {
    const t = head.scalpTriangles[i]!;
    triangles.push(t);
    expected += base.density.default * 1e4 * head.topology.areas[t]!;
  }
  return createWisp({ ...base, hair: { ...base.hair, pointsPerStrand: 32 } }, { head, triangles });
}
