import { BufferAttribute, BufferGeometry, Color, Mesh, type IUniform } from 'three';
import type { HeadMesh } from '../geometry/head/HeadMesh';
import { SkinMaterial } from './SkinMaterial';

const SKIN = new Color('#d9c2ad');
const SCALP_TINT = new Color('#8b5a3a');

/** What a triangle is to the editor: painted over the skin (0 is nothing). */
export const TRIANGLE_MARK = { none: 0, owned: 1, ownedBySelected: 2, selected: 3 } as const;
const MARK_COLOURS = [null, new Color('#7d8f6a'), new Color('#4f9dde'), new Color('#ffb020')];

/**
 * The head as the renderer draws it. Triangles are unshared (three vertices
 * each) so every triangle can carry its own colour: the scalp tint now, and
 * selection and wisp ownership later, without colour bleeding across borders.
 */
export class HeadModel {
  readonly mesh: Mesh<BufferGeometry, SkinMaterial>;
  /** The codes setMarks takes. */
  readonly codes = TRIANGLE_MARK;
  private readonly colors: BufferAttribute;
  private scalpTinted = false;
  private marks: Uint8Array | null = null;
  private paints = 0;

  constructor(
    private readonly head: HeadMesh,
    shared: Record<string, IUniform> = {},
  ) {
    const triangles = head.indices.length / 3;
    const positions = new Float32Array(triangles * 9);
    const normals = new Float32Array(triangles * 9);
    for (let corner = 0; corner < triangles * 3; corner++) {
      const v = head.indices[corner]!;
      positions[corner * 3] = head.positions[v * 3]!;
      positions[corner * 3 + 1] = head.positions[v * 3 + 1]!;
      positions[corner * 3 + 2] = head.positions[v * 3 + 2]!;
      normals[corner * 3] = head.normals[v * 3]!;
      normals[corner * 3 + 1] = head.normals[v * 3 + 1]!;
      normals[corner * 3 + 2] = head.normals[v * 3 + 2]!;
    }
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new BufferAttribute(positions, 3));
    geometry.setAttribute('normal', new BufferAttribute(normals, 3));
    this.colors = new BufferAttribute(new Uint8Array(triangles * 9), 3, true);
    geometry.setAttribute('color', this.colors);
    geometry.computeBoundingSphere();
    geometry.computeBoundingBox();
    this.mesh = new Mesh(geometry, new SkinMaterial(shared));
    this.mesh.name = 'head';
    this.paint();
  }

  /** Bumped whenever the triangles' colours are painted anew (marks, tint, a scalp preview): the frame draws the head's layer again. */
  get version(): number {
    return this.paints;
  }

  get showsScalp(): boolean {
    return this.scalpTinted;
  }

  /** Tints the triangles hair grows on, or paints the whole head as skin. */
  setScalpTint(on: boolean): void {
    if (on === this.scalpTinted) return;
    this.scalpTinted = on;
    this.paint();
  }

  /** A scalp being painted (1 per scalp triangle), tinted instead of the head's own, or null. */
  setScalpPreview(mask: Uint8Array | null): void {
    this.preview = mask;
    this.paint();
  }

  private preview: Uint8Array | null = null;

  /** Per-triangle marks (TRIANGLE_MARK), or null for none: selection and wisp ownership. */
  setMarks(marks: Uint8Array | null): void {
    // The editor hands over marks on every change of its state (an undo, a tool's ring); repainting
    // all the head's triangles for the same marks cost some 5 ms a comb dab. Compared with a copy
    // of what was painted, so a caller refilling one array still repaints.
    if (sameMarks(this.marks, marks)) return;
    this.marks = marks && marks.slice();
    this.paint();
  }

  dispose(): void {
    this.mesh.geometry.dispose();
    this.mesh.material.dispose();
  }

  private paint(): void {
    const rgb = this.colors.array as Uint8Array;
    const scalpMask = this.preview ?? this.head.scalpMask;
    const skin = [SKIN.r, SKIN.g, SKIN.b].map((c) => Math.round(c * 255));
    const tint = [SCALP_TINT.r, SCALP_TINT.g, SCALP_TINT.b].map((c) => Math.round(c * 255));
    const marked = MARK_COLOURS.map((c) => (c ? [c.r, c.g, c.b].map((v) => Math.round(v * 255)) : null));
    const marks = this.marks;
    for (let t = 0; t < scalpMask.length; t++) {
      const mark = marks ? marked[marks[t]!] : null;
      const color = mark ?? ((this.scalpTinted || this.preview) && scalpMask[t] ? tint : skin);
      for (let corner = 0; corner < 3; corner++) rgb.set(color, t * 9 + corner * 3);
    }
    this.colors.needsUpdate = true;
    this.paints++;
  }
}

function sameMarks(a: Uint8Array | null, b: Uint8Array | null): boolean {
  if (a === null || b === null) return a === b;
  if (a.length !== b.length) return false;
  for (let t = 0; t < a.length; t++) if (a[t] !== b[t]) return false;
  return true;
}
