import { headFingerprint } from '../geometry/head/headFingerprint';
import { headKey, type HeadMesh } from '../geometry/head/HeadMesh';
import { HeadModel } from '../render/HeadModel';
import type { CameraViewName } from '../render/cameraViews';
import { createStudioLights } from '../render/studioLights';
import { Viewport } from '../render/Viewport';
import { StatusBar } from '../ui/StatusBar';
import { Toolbar } from '../ui/Toolbar';
import { IdleTracker } from './IdleTracker';

export interface StudioElements {
  readonly viewport: HTMLElement;
  readonly toolbar: HTMLElement;
  readonly status: HTMLElement;
}

/** What the studio shows right now, in plain data (read by the UI and by tests). */
export interface StudioState {
  readonly head: {
    readonly key: string;
    /** headFingerprint(): equal wherever the same head version is built. */
    readonly fingerprint: string;
    readonly vertices: number;
    readonly triangles: number;
    readonly scalpTriangles: number;
  };
  readonly scalpTint: boolean;
  readonly camera: { position: [number, number, number]; target: [number, number, number] };
  readonly frames: number;
}

/** The studio: a head in a viewport, and the commands that act on what is shown. */
export class Studio {
  readonly idle = new IdleTracker();
  readonly viewport: Viewport;
  private readonly headModel: HeadModel;
  private readonly toolbar: Toolbar;
  private readonly status: StatusBar;

  constructor(
    elements: StudioElements,
    readonly head: HeadMesh,
  ) {
    this.viewport = new Viewport(elements.viewport, this.idle);
    this.viewport.scene.add(createStudioLights());
    this.headModel = new HeadModel(head);
    this.viewport.scene.add(this.headModel.mesh);

    this.toolbar = new Toolbar(elements.toolbar, 'Hair Studio', [
      {
        id: 'scalp',
        label: 'Scalp',
        title: 'Tint the scalp: the triangles hair can grow on',
        key: 't',
        run: () => this.setScalpTint(!this.headModel.showsScalp),
        pressed: () => this.headModel.showsScalp,
      },
      'separator',
      { id: 'view-front', label: 'Front', title: 'View the head from the front', key: '1', run: () => this.setView('front') },
      { id: 'view-side', label: 'Side', title: 'View the head from its left side', key: '3', run: () => this.setView('side') },
      { id: 'view-back', label: 'Back', title: 'View the head from behind', key: '9', run: () => this.setView('back') },
      { id: 'view-top', label: 'Top', title: 'View the head from above', key: '7', run: () => this.setView('top') },
    ]);

    this.status = new StatusBar(elements.status);
    const scalpArea = Array.from(head.scalpTriangles).reduce((sum, t) => sum + head.topology.areas[t]!, 0);
    this.status.show(
      `Mannequin · ${(head.indices.length / 3).toLocaleString('en')} triangles · ` +
        `scalp ${head.scalpTriangles.length.toLocaleString('en')} triangles, ${Math.round(scalpArea * 1e4)} cm²`,
    );
    this.viewport.frames.request();
  }

  setScalpTint(on: boolean): void {
    this.headModel.setScalpTint(on);
    this.toolbar.refresh();
    this.viewport.frames.request();
  }

  setView(name: CameraViewName): void {
    this.viewport.setView(name);
  }

  state(): StudioState {
    return {
      head: {
        key: headKey(this.head),
        fingerprint: headFingerprint(this.head),
        vertices: this.head.positions.length / 3,
        triangles: this.head.indices.length / 3,
        scalpTriangles: this.head.scalpTriangles.length,
      },
      scalpTint: this.headModel.showsScalp,
      camera: this.viewport.cameraState(),
      frames: this.viewport.frames.frames,
    };
  }
}
