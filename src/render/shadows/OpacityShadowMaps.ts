import {
  Box3,
  Color,
  CustomBlending,
  DepthTexture,
  GLSL3,
  HalfFloatType,
  LinearFilter,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  NearestFilter,
  OneFactor,
  OrthographicCamera,
  RawShaderMaterial,
  Scene,
  Sphere,
  Vector2,
  Vector3,
  WebGLRenderTarget,
  type BufferGeometry,
  type IUniform,
  type Texture,
  type WebGLRenderer,
} from 'three';
import nearestFragment from '../../../shaders/osm_nearest.frag?raw';
import osmFragment from '../../../shaders/osm.frag?raw';
import osmVertex from '../../../shaders/osm.vert?raw';
import { registerShaderChunks } from '../shaderChunks';
import { STRAND_TEXTURE_WIDTH } from '../hair/StrandTexture';
import { OpacityVolume } from './OpacityVolume';

/** How the 16 layers are made: one pass into four targets at once (MRT), or four passes (the paper's baseline). */
export type ShadowMapBuild = 'mrt' | 'four-pass';
/** Where the layers sit: evenly across the hair's depth from the light, or after the nearest hair per texel (deep opacity maps). */
export type LayerPlacement = 'uniform' | 'deep';

export const LAYERS = 16;
/** Total depth the deep layers span after the nearest hair, metres: the thickness of a head of hair. */
const DEEP_THICKNESS = 0.06;
/** Opacity of one strand that covers a whole map texel. */
const STRAND_OPACITY = 0.35;
/** Accumulated opacity → optical depth. */
const KAPPA = 1.4;

/** The uniforms the hair and skin shaders read the maps through (shared by reference). */
export interface ShadowUniforms {
  /** The 16 layers as one 3D texture, a layer a slice (OpacityVolume). */
  readonly uOsmVolume: IUniform<Texture | null>;
  readonly uNearest: IUniform<Texture | null>;
  readonly uHeadDepth: IUniform<Texture | null>;
  readonly uLightViewProjection: IUniform<Matrix4>;
  readonly uLayers: IUniform<Vector2>;
  readonly uKappa: IUniform<number>;
  readonly uShadowMapSize: IUniform<Vector2>;
}

const scratchColour = new Color();
const corner = new Vector3();
const scratchSphere = new Sphere();

/**
 * Opacity shadow maps (Kim & Neumann 2001) as the paper makes them: the hair
 * rendered from the light into 16 opacity layers, with the head's own depth
 * map for the shadow it casts. Built on demand and cached: only new hair or
 * a moved light rebuilds them, never a camera move.
 */
export class OpacityShadowMaps {
  readonly uniforms: ShadowUniforms;
  build: ShadowMapBuild = 'mrt';
  private placementMode: LayerPlacement = 'uniform';
  /** How many times the maps were built (tests check camera moves do not rebuild). */
  rebuilds = 0;
  private readonly camera = new OrthographicCamera();
  private readonly scene = new Scene();
  private readonly mrtTarget: WebGLRenderTarget;
  private passTargets: WebGLRenderTarget[] | null = null;
  private readonly headTarget: WebGLRenderTarget;
  private readonly volume: OpacityVolume;
  private readonly nearestTarget: WebGLRenderTarget;
  private readonly hairProxy: Mesh<BufferGeometry, RawShaderMaterial>;
  private readonly headProxy: Mesh<BufferGeometry, MeshBasicMaterial>;
  private readonly mrtMaterial: RawShaderMaterial;
  private readonly passMaterial: RawShaderMaterial;
  private readonly nearestMaterial: RawShaderMaterial;
  private readonly lightDirection = { value: new Vector3(0, 1, 0) };

  constructor(
    readonly size: number,
    hairGeometry: BufferGeometry,
    ribbonUniforms: Record<string, IUniform>,
    headGeometry: BufferGeometry,
  ) {
    registerShaderChunks();
    const half = { type: HalfFloatType, depthBuffer: false, minFilter: LinearFilter, magFilter: LinearFilter } as const;
    this.mrtTarget = new WebGLRenderTarget(size, size, { ...half, count: 4 });
    this.volume = new OpacityVolume(size, LAYERS);
    this.headTarget = new WebGLRenderTarget(size, size, { depthBuffer: true, depthTexture: new DepthTexture(size, size) });
    this.headTarget.depthTexture!.minFilter = NearestFilter;
    this.headTarget.depthTexture!.magFilter = NearestFilter;
    this.nearestTarget = new WebGLRenderTarget(size, size, { type: HalfFloatType, depthBuffer: true, minFilter: NearestFilter, magFilter: NearestFilter });

    const layerUniforms = {
      uLightViewProjection: { value: new Matrix4() },
      uLightDirection: this.lightDirection,
      uMapSize: { value: new Vector2(size, size) },
      uStrandOpacity: { value: STRAND_OPACITY },
      uLayers: { value: new Vector2(0, 1 / LAYERS) },
      uNearest: { value: this.nearestTarget.texture as Texture | null },
      uGroup: { value: 0 },
    };
    const additive = (material: RawShaderMaterial): RawShaderMaterial => {
      material.blending = CustomBlending;
      material.blendSrc = OneFactor;
      material.blendDst = OneFactor;
      material.blendSrcAlpha = OneFactor;
      material.blendDstAlpha = OneFactor;
      material.depthTest = false;
      material.depthWrite = false;
      return material;
    };
    const shared = { ...ribbonUniforms, ...layerUniforms };
    const defines = { HAIR_TEXTURE_WIDTH: STRAND_TEXTURE_WIDTH, HAIR_FRAMES: 1 };
    this.mrtMaterial = additive(new RawShaderMaterial({ glslVersion: GLSL3, vertexShader: osmVertex, fragmentShader: osmFragment, uniforms: shared, defines: { ...defines, OSM_MRT: 1 } }));
    this.passMaterial = additive(new RawShaderMaterial({ glslVersion: GLSL3, vertexShader: osmVertex, fragmentShader: osmFragment, uniforms: shared, defines }));
    this.nearestMaterial = new RawShaderMaterial({ glslVersion: GLSL3, vertexShader: osmVertex, fragmentShader: nearestFragment, uniforms: shared, defines });
    this.hairProxy = new Mesh(hairGeometry, this.mrtMaterial);
    this.hairProxy.frustumCulled = false;
    this.headProxy = new Mesh(headGeometry, new MeshBasicMaterial({ colorWrite: false }));
    this.headProxy.frustumCulled = false;
    this.scene.add(this.hairProxy, this.headProxy);

    this.uniforms = {
      uOsmVolume: { value: this.volume.texture },
      uNearest: layerUniforms.uNearest,
      uHeadDepth: { value: this.headTarget.depthTexture },
      uLightViewProjection: layerUniforms.uLightViewProjection,
      uLayers: layerUniforms.uLayers,
      uKappa: { value: KAPPA },
      uShadowMapSize: { value: new Vector2(size, size) },
    };
  }

  get placement(): LayerPlacement {
    return this.placementMode;
  }

  set placement(mode: LayerPlacement) {
    this.placementMode = mode;
    for (const material of [this.mrtMaterial, this.passMaterial]) {
      if (mode === 'deep') material.defines.OSM_DEEP = 1;
      else delete material.defines.OSM_DEEP;
      material.needsUpdate = true;
    }
  }

  /** The render target holding layers 4g … 4g + 3 (for read-back in tests). */
  layerTarget(group: number): { target: WebGLRenderTarget; attachment: number } {
    return this.build === 'four-pass' && this.passTargets
      ? { target: this.passTargets[group]!, attachment: 0 }
      : { target: this.mrtTarget, attachment: group };
  }

  /** The 3D target whose slices the shaders read the layers from (for read-back in tests). */
  get volumeTarget(): WebGLRenderTarget {
    return this.volume.renderTarget;
  }

  /**
   * Renders the maps for the light at `lightDirection` (unit, toward the light):
   * the light's box fitted around `scene` (hair and head), the layers fitted
   * to the hair's depth range as the light sees it.
   */
  /** Whether the hair casts shadows: not while it is hidden (its layers are then left empty, the head's depth still drawn). */
  hairCasts = true;

  update(renderer: WebGLRenderer, lightDirection: Vector3, scene: Box3, hair: Box3): void {
    this.fitLight(lightDirection, scene, hair);
    const previousTarget = renderer.getRenderTarget();
    const previousColour = renderer.getClearColor(scratchColour).clone();
    const previousAlpha = renderer.getClearAlpha();
    const previousAutoClear = renderer.autoClear;
    renderer.autoClear = false;

    // The head's depth, for the shadow it casts on hair and skin.
    this.hairProxy.visible = false;
    this.headProxy.visible = true;
    renderer.setRenderTarget(this.headTarget);
    renderer.setClearColor(0x000000, 0);
    renderer.clear(true, true, false);
    renderer.render(this.scene, this.camera);

    this.headProxy.visible = false;
    this.hairProxy.visible = this.hairCasts;
    if (this.placementMode === 'deep') {
      // Nearest hair per texel: depth-tested ribbons write their depth.
      this.hairProxy.material = this.nearestMaterial;
      renderer.setRenderTarget(this.nearestTarget);
      renderer.setClearColor(0xffffff, 1);
      renderer.clear(true, true, false);
      renderer.render(this.scene, this.camera);
    }

    this.volume.fill(renderer, this.renderLayers(renderer));
    this.headProxy.visible = true;

    renderer.setRenderTarget(previousTarget);
    renderer.setClearColor(previousColour, previousAlpha);
    renderer.autoClear = previousAutoClear;
    this.rebuilds++;
  }

  /**
   * Only the 16 opacity layers, for the light as last fitted (the layer
   * benchmarks time this: one MRT pass against four passes), not copied
   * into the volume the shaders read: that is update's. Leaves the
   * head visible and the renderer's target and clear state as they were.
   */
  rebuildLayers(renderer: WebGLRenderer): void {
    const previousTarget = renderer.getRenderTarget();
    const previousColour = renderer.getClearColor(scratchColour).clone();
    const previousAlpha = renderer.getClearAlpha();
    const previousAutoClear = renderer.autoClear;
    renderer.autoClear = false;
    this.headProxy.visible = false;
    this.hairProxy.visible = this.hairCasts;
    this.renderLayers(renderer);
    this.headProxy.visible = true;
    renderer.setRenderTarget(previousTarget);
    renderer.setClearColor(previousColour, previousAlpha);
    renderer.autoClear = previousAutoClear;
  }

  /** Renders the 16 layers; returns the four textures they are in, four a texture. */
  private renderLayers(renderer: WebGLRenderer): readonly Texture[] {
    renderer.setClearColor(0x000000, 0);
    if (this.build === 'mrt') {
      this.hairProxy.material = this.mrtMaterial;
      renderer.setRenderTarget(this.mrtTarget);
      renderer.clear(true, false, false);
      renderer.render(this.scene, this.camera);
      return this.mrtTarget.textures;
    }
    const half = { type: HalfFloatType, depthBuffer: false, minFilter: LinearFilter, magFilter: LinearFilter } as const;
    const targets = (this.passTargets ??= Array.from({ length: 4 }, () => new WebGLRenderTarget(this.size, this.size, half)));
    this.hairProxy.material = this.passMaterial;
    for (let group = 0; group < 4; group++) {
      this.passMaterial.uniforms.uGroup!.value = group;
      renderer.setRenderTarget(targets[group]!);
      renderer.clear(true, false, false);
      renderer.render(this.scene, this.camera);
    }
    return targets.map((t) => t.texture);
  }

  dispose(): void {
    this.mrtTarget.dispose();
    this.headTarget.dispose();
    this.volume.dispose();
    this.nearestTarget.dispose();
    for (const target of this.passTargets ?? []) target.dispose();
    this.mrtMaterial.dispose();
    this.passMaterial.dispose();
    this.nearestMaterial.dispose();
    this.headProxy.material.dispose();
  }

  /** An orthographic light box around the scene; the layers across the hair's depth. */
  private fitLight(direction: Vector3, scene: Box3, hair: Box3): void {
    this.lightDirection.value.copy(direction).normalize();
    const sphere = scene.getBoundingSphere(scratchSphere);
    const radius = Math.max(sphere.radius, 0.05) * 1.02;
    const camera = this.camera;
    camera.left = -radius;
    camera.right = radius;
    camera.top = radius;
    camera.bottom = -radius;
    camera.near = 0;
    camera.far = 2 * radius;
    camera.position.copy(sphere.center).addScaledVector(this.lightDirection.value, radius);
    camera.up.set(Math.abs(direction.y) > 0.99 ? 1 : 0, Math.abs(direction.y) > 0.99 ? 0 : 1, 0);
    camera.lookAt(sphere.center);
    camera.updateProjectionMatrix();
    camera.updateMatrixWorld(true);
    this.uniforms.uLightViewProjection.value.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse);

    // The hair's nearest and farthest depth from the light (normalised 0 … 1).
    let near = 1;
    let far = 0;
    for (let i = 0; i < 8; i++) {
      corner.set(i & 1 ? hair.max.x : hair.min.x, i & 2 ? hair.max.y : hair.min.y, i & 4 ? hair.max.z : hair.min.z);
      const depth = (radius - corner.sub(sphere.center).dot(this.lightDirection.value)) / (2 * radius);
      near = Math.min(near, depth);
      far = Math.max(far, depth);
    }
    if (hair.isEmpty()) {
      near = 0;
      far = 1;
    }
    const spacing = this.placementMode === 'deep' ? DEEP_THICKNESS / (2 * radius) / (LAYERS - 1) : Math.max(far - near, 1e-4) / (LAYERS - 1);
    this.uniforms.uLayers.value.set(near, spacing);
  }
}
