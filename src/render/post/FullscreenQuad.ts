import { BufferAttribute, BufferGeometry, Mesh, OrthographicCamera, Scene, Vector4, type Material, type WebGLRenderer, type WebGLRenderTarget } from 'three';
import type { PixelRect } from './FramePipeline';

const scissor = new Vector4();

function fullscreenTriangle(): BufferGeometry {
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new BufferAttribute(new Float32Array([-1, -1, 0, 3, -1, 0, -1, 3, 0]), 3));
  return geometry;
}

/** One triangle over the whole target, drawn with a post pass's material: nothing cleared first, so what the target holds (colour, depth) stays where the pass writes none. */
export class FullscreenQuad {
  private readonly scene = new Scene();
  private readonly quad = new Mesh(fullscreenTriangle());
  private readonly camera = new OrthographicCamera(-1, 1, 1, -1, 0, 1);

  constructor() {
    this.quad.frustumCulled = false;
    this.scene.add(this.quad);
  }

  /** Draws `material` into `into` (null: the canvas; `layer`: the slice of a 3D target), inside `rect` only where given (drawing-buffer pixels). */
  draw(renderer: WebGLRenderer, material: Material, into: WebGLRenderTarget | null, rect: PixelRect | null = null, layer = 0): void {
    this.quad.material = material;
    renderer.setRenderTarget(into, layer);
    const autoClear = renderer.autoClear;
    renderer.autoClear = false;
    if (rect) {
      // Scissor rectangles are in CSS pixels for the canvas in three.js.
      const ratio = into ? 1 : renderer.getPixelRatio();
      scissor.set(rect.x / ratio, rect.y / ratio, rect.width / ratio, rect.height / ratio);
      renderer.setScissor(scissor);
      renderer.setScissorTest(true);
    }
    renderer.render(this.scene, this.camera);
    if (rect) renderer.setScissorTest(false);
    renderer.autoClear = autoClear;
  }

  dispose(): void {
    this.quad.geometry.dispose();
  }
}
