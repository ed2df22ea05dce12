import { PerspectiveCamera } from 'three';
import { describe, expect, it } from 'vitest';
import { FrameChanges, type FrameRevisions } from '../../src/render/FrameChanges';

/** Counters as the scene keeps them: bumped by hand here. */
function counters() {
  const c = { scene: 0, head: 0 };
  const revisions: FrameRevisions = { scene: () => c.scene, head: () => c.head };
  return { c, revisions };
}

function camera(): PerspectiveCamera {
  const camera = new PerspectiveCamera(30, 1, 0.01, 10);
  camera.position.set(0, 0.1, 0.8);
  camera.updateMatrixWorld();
  return camera;
}

describe('what a frame draws again', () => {
  it('draws everything first, then only the handles while nothing under them changes', () => {
    const changes = new FrameChanges();
    const { revisions } = counters();
    const view = camera();
    expect(changes.settle(false, view, 400, 300, revisions)).toBe('all');
    expect(changes.settle(false, view, 400, 300, revisions)).toBe('overlay');
    expect(changes.settle(false, view, 400, 300, revisions)).toBe('overlay');
  });

  it('draws the head alone again when only its colours changed (a selection), everything when the hair or the light did', () => {
    const changes = new FrameChanges();
    const { c, revisions } = counters();
    const view = camera();
    changes.settle(false, view, 400, 300, revisions);
    c.head++;
    expect(changes.settle(false, view, 400, 300, revisions)).toBe('head');
    expect(changes.settle(false, view, 400, 300, revisions)).toBe('overlay');
    c.scene++;
    expect(changes.settle(false, view, 400, 300, revisions)).toBe('all');
    c.scene++;
    c.head++;
    expect(changes.settle(false, view, 400, 300, revisions), 'both: everything').toBe('all');
  });

  it('draws everything after a camera move, a zoom, a resize, when asked, and after the kept layers were lost', () => {
    const changes = new FrameChanges();
    const { revisions } = counters();
    const view = camera();
    changes.settle(false, view, 400, 300, revisions);
    view.position.x += 1e-4;
    view.updateMatrixWorld();
    expect(changes.settle(false, view, 400, 300, revisions), 'orbit').toBe('all');
    view.fov = 31;
    view.updateProjectionMatrix();
    expect(changes.settle(false, view, 400, 300, revisions), 'zoom').toBe('all');
    expect(changes.settle(false, view, 401, 300, revisions), 'resize').toBe('all');
    expect(changes.settle(true, view, 401, 300, revisions), 'asked').toBe('all');
    expect(changes.settle(false, view, 401, 300, revisions)).toBe('overlay');
    changes.forget();
    expect(changes.settle(false, view, 401, 300, revisions), 'context restored').toBe('all');
  });
});
