import type { CameraViewName } from '../render/cameraViews';
import { buildMannequinHead } from '../geometry/head/mannequin';
import type { Studio, StudioState } from './Studio';

/**
 * `window.__hair`, present in development and test builds only: the browser
 * tests drive and read the studio through it instead of sleeping.
 */
export interface StudioTestHandle {
  /** Settles when boot has finished (with or without a studio). */
  readonly ready: Promise<void>;
  /** Resolves once every pending frame, worker job and upload is done. */
  whenIdle(): Promise<void>;
  /** The studio's state, or null where it could not start (see `bootError`). */
  state(): StudioState | null;
  /** The message shown when the studio could not start, else null. */
  bootError(): string | null;
  /** `gl.getError()` of the studio's context (0 is no error). */
  glError(): number;
  setView(name: CameraViewName): void;
  setScalpTint(on: boolean): void;
  /** Benchmarks run inside the page (`npm run bench`): times in ms. */
  readonly bench: {
    /** Builds the mannequin `runs` times; each build's duration. */
    headBuild(runs: number): number[];
    /** performance.now() at the end of the first frame, or null before it. */
    firstFrameAt(): number | null;
  };
}

declare global {
  interface Window {
    __hair?: StudioTestHandle;
  }
}

export function testHandleEnabled(): boolean {
  return import.meta.env.DEV || import.meta.env.MODE === 'test';
}

export function installTestHandle(ready: Promise<void>, studio: () => Studio | null, bootError: () => string | null): void {
  const need = (): Studio => {
    const s = studio();
    if (!s) throw new Error(bootError() ?? 'the studio has not started');
    return s;
  };
  window.__hair = {
    ready,
    whenIdle: () => studio()?.idle.whenIdle() ?? Promise.resolve(),
    state: () => studio()?.state() ?? null,
    bootError,
    glError: () => need().viewport.renderer.getContext().getError(),
    setView: (name) => need().setView(name),
    setScalpTint: (on) => need().setScalpTint(on),
    bench: {
      headBuild: (runs) =>
        Array.from({ length: runs }, () => {
          const start = performance.now();
          buildMannequinHead();
          return performance.now() - start;
        }),
      firstFrameAt: () => studio()?.viewport.frames.firstFrameAt ?? null,
    },
  };
}
