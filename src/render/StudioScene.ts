import { Box3, Vector2, type WebGLRenderer } from 'three';
import type { HeadMesh } from '../geometry/head/HeadMesh';
import { HairStrands } from './hair/HairStrands';
import { MIN_RIBBON_PIXELS } from './hair/HairMaterial';
import type { StrandPrimitive } from './hair/StrandGeometry';
import { HeadModel } from './HeadModel';
import { DEFAULT_KEY_LIGHT, StudioLighting, type KeyLightAngles } from './lighting/StudioLighting';
import { ANTI_ALIASING, type AntiAliasing } from './post/FramePipeline';
import { drawsIntoHalfFloat } from './colourTargets';
import { screenRect } from './post/screenRect';
import { OpacityShadowMaps, type LayerPlacement, type ShadowMapBuild } from './shadows/OpacityShadowMaps';
import type { OffscreenFrame, Viewport } from './Viewport';

/** How the studio draws the hair: the choices of the render panel. */
export interface RenderSettings {
  readonly shading: HairShading;
  readonly shadows: boolean;
  readonly placement: LayerPlacement;
  readonly build: ShadowMapBuild;
  readonly antiAliasing: AntiAliasing;
  readonly keyLight: KeyLightAngles;
}

/** Kajiya-Kay's artist-friendly lobes, or Marschner's physically based R/TT/TRT. */
export type HairShading = 'kajiya-kay' | 'marschner';
export const HAIR_SHADINGS: readonly HairShading[] = ['kajiya-kay', 'marschner'];

export const DEFAULT_RENDER_SETTINGS: RenderSettings = {
  shading: 'kajiya-kay',
  shadows: true,
  placement: 'uniform',
  build: 'mrt',
  antiAliasing: 'gaussian',
  keyLight: DEFAULT_KEY_LIGHT,
};

export { ANTI_ALIASING };

/** Shadow map resolution, texels: about a millimetre over a head of hair. */
const SHADOW_MAP_SIZE = 512;

/**
 * What the viewport draws: the head in skin, the hair as shaded ribbons,
 * both lit by the studio lights and shadowed through the hair's opacity
 * maps. The maps are rebuilt only when the hair or the light changes.
 */
export class StudioScene {
  readonly lighting = new StudioLighting();
  readonly headModel: HeadModel;
  readonly hair: HairStrands;
  readonly shadows: OpacityShadowMaps;
  /** Whether the GPU can draw the opacity maps (half-float targets): without, the hair is drawn unshadowed whatever the settings say. */
  readonly shadowsAvailable: boolean;
  private current: RenderSettings = DEFAULT_RENDER_SETTINGS;
  private builtFor = '';
  /** The points' light was worked out without the maps (shadows were off): look it up again. */
  private relightPending = false;
  /** Bumped by every change of settings or quality: with the hair's and the light's counters, what the frame's hair and head are drawn from. */
  private revision = 0;
  private readonly headBounds: Box3;
  private readonly sceneBounds = new Box3();
  private readonly size = new Vector2();

  constructor(
    private readonly viewport: Viewport,
    head: HeadMesh,
  ) {
    this.shadowsAvailable = drawsIntoHalfFloat(viewport.renderer);
    this.hair = new HairStrands(this.lighting.uniforms);
    this.headModel = new HeadModel(head, this.lighting.uniforms);
    this.shadows = new OpacityShadowMaps(SHADOW_MAP_SIZE, this.hair.mesh.geometry, this.hair.ribbonUniforms, this.headModel.mesh.geometry);
    Object.assign(this.hair.mesh.material.uniforms, this.shadows.uniforms);
    Object.assign(this.headModel.mesh.material.uniforms, this.shadows.uniforms);
    Object.assign(this.hair.frames.material.uniforms, this.shadows.uniforms);
    this.headBounds = this.headModel.mesh.geometry.boundingBox!.clone();
    viewport.scene.add(this.headModel.mesh);
    viewport.hair.add(...this.hair.objects);
    // Counters that only grow: their sum changes whenever one of them does.
    viewport.revisions = {
      scene: () => this.revision + this.hair.version + this.hair.looks + this.lighting.version,
      head: () => this.headModel.version,
    };
    // While the camera moves, a quarter of the strands stand in for all; a
    // full-quality frame follows when it stops.
    viewport.controls.addEventListener('start', () => this.setInteracting(true));
    viewport.controls.addEventListener('end', () => this.setInteracting(false));
    viewport.beforeDraw.push((renderer, offscreen) => this.beforeDraw(renderer, offscreen));
    viewport.contextRestored.push(() => this.restore());
    viewport.hairRect = () => {
      if (!this.hair.visible) return null;
      this.viewport.renderer.getDrawingBufferSize(this.size);
      return screenRect(this.hair.bounds, this.viewport.camera, this.size.x, this.size.y);
    };
    this.apply(DEFAULT_RENDER_SETTINGS);
  }

  get settings(): RenderSettings {
    return this.current;
  }

  /** Changes how the hair is drawn; redraws. */
  apply(changes: Partial<RenderSettings>): void {
    const next = { ...this.current, ...changes };
    this.revision++;
    const shadowsChanged = next.shadows !== this.current.shadows || next.placement !== this.current.placement || this.builtFor === '';
    const shadingChanged = next.shading !== this.current.shading || this.builtFor === '';
    this.current = next;
    if (changes.keyLight) this.lighting.setKeyLight(changes.keyLight);
    this.shadows.build = next.build;
    if (this.shadows.placement !== next.placement) this.shadows.placement = next.placement;
    this.viewport.pipeline.mode = next.antiAliasing;
    if (shadingChanged) {
      for (const material of this.hair.materials) {
        if (next.shading === 'marschner') material.defines.HAIR_MARSCHNER = 1;
        else delete material.defines.HAIR_MARSCHNER;
        material.needsUpdate = true;
      }
    }
    if (shadowsChanged) {
      this.relightPending = true;
      for (const material of [...this.hair.materials, this.headModel.mesh.material, this.hair.frames.material]) {
        if (this.shadowed(next)) material.defines.HAIR_SHADOWS = 1;
        else delete material.defines.HAIR_SHADOWS;
        if (next.placement === 'deep') material.defines.OSM_DEEP = 1;
        else delete material.defines.OSM_DEEP;
        material.needsUpdate = true;
      }
    }
    this.viewport.frames.request();
  }

  /** Whether the hair is drawn shadowed: asked for, and possible here. */
  private shadowed(settings: RenderSettings): boolean {
    return settings.shadows && this.shadowsAvailable;
  }

  /** Preview quality while something moves (camera, edit); full quality when it stops (and nothing holds the preview). */
  setInteracting(on: boolean): void {
    this.interacting = on;
    this.showPreview();
  }

  /** Keeps the preview drawn after the movement stops (on), until every strand has its new shape (off). */
  holdPreview(on: boolean): void {
    this.previewHeld = on;
    this.showPreview();
  }

  private interacting = false;
  private previewHeld = false;

  private showPreview(): void {
    const on = this.interacting || this.previewHeld;
    if (this.hair.previewing === on) return;
    this.hair.setPreview(on);
    this.revision++;
    this.viewport.frames.request();
  }

  /** GPU bytes held for the hair, per point drawn, and the points its buffers have room for. */
  hairMemory(): { bytes: number; perPoint: number; points: number; capacity: number } {
    const points = this.hair.counts().points;
    const bytes = this.hair.gpuBytes;
    return { bytes, perPoint: points > 0 ? bytes / points : 0, points, capacity: this.hair.pointCapacity };
  }

  /** Builds the shadow maps now, whatever the cache says (tests compare builds), and lights the strand points from them. */
  rebuildShadows(renderer: WebGLRenderer): void {
    this.buildShadowLayers(renderer);
    this.hair.relight(renderer);
  }

  /** Only the opacity layers and the head's depth map, not the strand points' light (the layer benchmarks time this). */
  buildShadowLayers(renderer: WebGLRenderer): void {
    this.hair.prepare(renderer);
    this.sceneBounds.copy(this.headBounds).union(this.hair.bounds);
    this.shadows.update(renderer, this.lighting.direction, this.sceneBounds, this.hair.bounds);
  }

  /**
   * The context was lost and is back, every render target empty: send the
   * strands again in full (their per-point frames follow from the upload)
   * and build the shadow maps anew on the next frame.
   */
  private restore(): void {
    this.hair.restore();
    this.builtFor = '';
    this.revision++;
  }

  /**
   * Ribbons, or 1-pixel lines when even the widest strand (its root, at the
   * hair nearest the camera) is under a pixel wide: such ribbons are drawn a
   * pixel wide anyway, and lines draw the same picture far cheaper.
   * `height`: the height the scene is rasterised at, pixels.
   */
  private primitiveFor(height: number): StrandPrimitive {
    const camera = this.viewport.camera;
    const distance = this.hair.bounds.isEmpty() ? 0 : this.hair.bounds.distanceToPoint(camera.position);
    if (distance <= 0) return 'ribbons';
    const pixelsPerMetre = (camera.projectionMatrix.elements[5]! * 0.5 * height) / distance;
    const widest = (this.hair.mesh.material.uniforms.uRootWidth!.value as number) * pixelsPerMetre;
    return widest < MIN_RIBBON_PIXELS ? 'lines' : 'ribbons';
  }

  /** 'auto' picks per frame (primitiveFor); tests and the benchmark can insist on one. */
  primitiveChoice: 'auto' | StrandPrimitive = 'auto';

  private beforeDraw(renderer: WebGLRenderer, offscreen?: OffscreenFrame): void {
    let rasterHeight: number;
    if (offscreen) {
      // An export: every strand (nothing moves while it is made), ribbons
      // sized in its own pixels, lines only where strands are under one.
      if (this.hair.previewing) {
        this.interacting = false;
        this.previewHeld = false;
        this.showPreview();
      }
      this.size.set(offscreen.width, offscreen.height);
      rasterHeight = offscreen.height;
    } else {
      renderer.getDrawingBufferSize(this.size);
      const mode = this.current.antiAliasing;
      // Supersampled on screen, ribbons are sized in canvas pixels (two of the
      // frame's), where a line would be one frame pixel and carry half the
      // weight: always ribbons.
      rasterHeight = mode === 'ssaa2' || mode === 'ssaa2-gaussian' ? Infinity : this.size.y;
    }
    this.hair.mesh.material.setViewport(this.size.x, this.size.y);
    this.hair.primitive = this.primitiveChoice === 'auto' ? this.primitiveFor(rasterHeight) : this.primitiveChoice;
    this.hair.prepare(renderer);
    // While something moves the maps wait; they depend on the hair, the light
    // and how they are made, not on the camera.
    if (!this.shadowed(this.current) || this.hair.previewing) return;
    // Hidden hair casts no shadow on the skin.
    this.shadows.hairCasts = this.hair.visible;
    const key = `${this.hair.version}|${this.lighting.version}|${this.current.build}|${this.current.placement}|${this.hair.visible}`;
    if (key === this.builtFor) {
      if (this.relightPending) this.hair.relight(renderer);
      this.relightPending = false;
      return;
    }
    this.relightPending = false;
    this.sceneBounds.copy(this.headBounds).union(this.hair.bounds);
    this.viewport.timer.time('shadow maps', () => {
      this.shadows.update(renderer, this.lighting.direction, this.sceneBounds, this.hair.bounds);
      this.hair.relight(renderer);
    });
    this.builtFor = key;
  }
}
