import { distanceAt } from '../geometry/head/DistanceGrid';
import type { Vec3 } from '../model/HairStyle';
import { selectionSummary } from '../app/statusText';
import type { Studio } from '../app/Studio';

/** The editor as tests see it: selection, gizmo, and where things are on screen (CSS pixels of the page). */
export interface EditorTestHandle {
  state(): {
    tool: string;
    triangles: number[];
    wisps: string[];
    point: number | null;
    axis: number;
    symmetry: boolean;
    canUndo: boolean;
    canRedo: boolean;
    notice: string | null;
    /** The last notice shown, even if it has gone since (software frames can outlast its few seconds). */
    lastNotice: string | null;
    summary: string;
  };
  /** Page coordinates (for page.mouse) of a head-space point, and whether it faces the camera. */
  toPage(point: Vec3): { x: number; y: number };
  /** The gizmo at the selected control point: its axes and where each arrow's tip is on the page. */
  gizmo(): { at: Vec3; axes: [Vec3, Vec3, Vec3]; tips: Array<{ x: number; y: number }> } | null;
  /**
   * The cut-plane gizmo over the selected wisp, or null: which modifier it
   * edits, the plane, and where its move handle (the centre), the tip of its
   * arrow and its tilt handles (the edges along u and v) are on the page.
   */
  cutPlane(): {
    index: number;
    origin: Vec3;
    normal: Vec3;
    centre: { x: number; y: number };
    arrowTip: { x: number; y: number };
    edges: [{ x: number; y: number }, { x: number; y: number }];
  } | null;
  /** The scalp triangle the picker finds at a page position, or null. */
  scalpAt(x: number, y: number): number | null;
  /** Centroid of a head triangle. */
  centroid(triangle: number): Vec3;
  /** Head-space distance to the skin at a point (negative inside). */
  distanceToSkin(point: Vec3): number;
  mirrorTriangle(triangle: number): number;
}

export function editorTestHandle(need: () => Studio): EditorTestHandle {
  const toPage = (s: Studio, p: Vec3): { x: number; y: number } => {
    const r = s.editor.screen.project(p);
    const rect = s.viewport.renderer.domElement.getBoundingClientRect();
    return { x: rect.left + r.x, y: rect.top + r.y };
  };
  return {
    state() {
      const s = need();
      const e = s.editorState;
      return {
        tool: e.tool,
        triangles: [...e.triangles],
        wisps: [...e.wisps],
        point: e.point,
        axis: e.axis,
        symmetry: e.symmetry,
        canUndo: s.session.history.canUndo,
        canRedo: s.session.history.canRedo,
        notice: s.notice.text,
        lastNotice: s.notice.last,
        summary: selectionSummary(s.editorState),
      };
    },
    toPage: (p) => toPage(need(), p),
    gizmo() {
      const s = need();
      const g = s.editor.gizmo();
      if (!g) return null;
      const tips = g.axes.map((a) => toPage(s, [g.at[0] + a[0] * g.length, g.at[1] + a[1] * g.length, g.at[2] + a[2] * g.length]));
      return { at: g.at, axes: [...g.axes] as [Vec3, Vec3, Vec3], tips };
    },
    cutPlane() {
      const s = need();
      const g = s.editor.cutPlane();
      if (!g) return null;
      const { centre, normal, u, v, halfU, halfV } = g.patch;
      const along = (axis: Vec3, by: number): Vec3 => [centre[0] + axis[0] * by, centre[1] + axis[1] * by, centre[2] + axis[2] * by];
      return {
        index: g.index,
        origin: g.plane.origin,
        normal: g.plane.normal,
        centre: toPage(s, centre),
        arrowTip: toPage(s, along(normal, g.length)),
        edges: [toPage(s, along(u, halfU)), toPage(s, along(v, halfV))],
      };
    },
    scalpAt(x, y) {
      const s = need();
      const rect = s.viewport.renderer.domElement.getBoundingClientRect();
      const ndc = s.editor.screen.ndc(x - rect.left, y - rect.top);
      const hit = s.editor.picker.pickScalp(s.viewport.camera, ndc.x, ndc.y, { width: s.editor.screen.width, height: s.editor.screen.height });
      return hit ? hit.triangle : null;
    },
    centroid(t) {
      const c = need().head.topology.centroids;
      return [c[t * 3]!, c[t * 3 + 1]!, c[t * 3 + 2]!];
    },
    distanceToSkin(p) {
      return distanceAt(need().head.distance, p[0], p[1], p[2]);
    },
    mirrorTriangle: (t) => need().head.mirror[t]!,
  };
}
