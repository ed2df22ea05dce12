import { AXIS_NAMES, TOOL_NAMES, type EditorState } from '../editor/EditorState';
import type { HeadMesh } from '../geometry/head/HeadMesh';
import type { HairStyle } from '../model/HairStyle';

/** What is selected, in words: the start of the status line. */
export function selectionSummary(s: EditorState): string {
  const parts = [`${TOOL_NAMES[s.tool]} tool`];
  if (s.wisps.length === 1) parts.push(`wisp ${s.wisps[0]}`);
  else if (s.wisps.length > 1) parts.push(`${s.wisps.length} wisps`);
  if (s.point !== null) parts.push(`point ${s.point} · moves along the ${AXIS_NAMES[s.axis]}`);
  if (s.triangles.size > 0) parts.push(`${s.triangles.size} triangles selected`);
  if (s.symmetry) parts.push('symmetry on');
  return parts.join(' · ');
}

/** The status line: the selection, the style, what is drawn and the head. */
export function statusText(state: EditorState, style: HairStyle, counts: { strands: number; points: number }, head: HeadMesh): string {
  const segments = counts.points - counts.strands;
  return (
    `${selectionSummary(state)} — ${style.name || 'Untitled'} · ${style.wisps.length} wisps · ${counts.strands.toLocaleString('en')} strands, ` +
    `${segments.toLocaleString('en')} segments · ${head.id}, ${(head.indices.length / 3).toLocaleString('en')} triangles`
  );
}
