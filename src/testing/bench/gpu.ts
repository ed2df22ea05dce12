import { WebGLRenderTarget, type WebGLRenderer } from 'three';

const probes = new WeakMap<WebGLRenderer, WebGLRenderTarget>();

/**
 * Waits until the GPU has done everything it was given: a one-pixel read
 * of a target of its own (Chrome's gl.finish() returns without waiting).
 */
export function gpuFinish(renderer: WebGLRenderer): void {
  let probe = probes.get(renderer);
  if (!probe) probes.set(renderer, (probe = new WebGLRenderTarget(1, 1)));
  const previous = renderer.getRenderTarget();
  const gl = renderer.getContext();
  renderer.setRenderTarget(probe);
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
  renderer.setRenderTarget(previous);
}

/**
 * Lets the page's own repaint of what changed before (a toolbar button
 * enabled by an edit, a title) run to the end, then waits for the GPU: in
 * software WebGL the browser composites the page on the same GPU thread
 * as our WebGL, so a repaint still queued when a timing starts lands in it
 * (5 to 15 ms a time, now and then). Two animation frames: the one that
 * paints, and the next, by which that paint was handed on and drawn.
 */
export async function settle(renderer: WebGLRenderer): Promise<void> {
  await new Promise<void>((resolve) => requestAnimationFrame(() => requestAnimationFrame(() => resolve())));
  gpuFinish(renderer);
}

/**
 * Hides the studio's bars and panels while an edit is timed; returns what
 * shows them again. In software WebGL the page's own repaint after each
 * change (the status line, the panel's values) shares the GPU thread,
 * about 40 ms a change: drawing, which the edit benchmarks leave out.
 */
export function hidePanels(): () => void {
  const panels = [...document.querySelectorAll<HTMLElement>('#toolbar, #tools, #panels, #status')];
  for (const panel of panels) panel.style.visibility = 'hidden';
  return () => {
    for (const panel of panels) panel.style.visibility = '';
  };
}
