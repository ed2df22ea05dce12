import { AXIS_NAMES, TOOL_NAMES, type EditorState } from '../editor/EditorState';
import type { HeadMesh } from '../geometry/head/HeadMesh';
import type { HairStyle } from '../model/HairStyle';

/** What is selected, in words: the start of the status line. */
export function selectionSummary(s: EditorState): string {
  const parts = [`${TOOL_NAMES[s.tool]} tool`];
  // "selected", so the count of selected wisps is not read as the style's own count later in the line.
  if (s.wisps.length === 1) parts.push(`wisp ${s.wisps[0]} selected`);
  else if (s.wisps.length > 1) parts.push(`${s.wisps.length} wisps selected`);
  if (s.point !== null) parts.push(`point ${s.point} · moves along the ${AXIS_NAMES[s.axis]}`);
  if (s.triangles.size > 0) parts.push(`${s.triangles.size} triangles selected`);
  if (s.symmetry) parts.push('symmetry on');
  return parts.join(' · ');
}

/** Counts with thousands separators. One formatter for the line: it is made again on every brush dab and wisp arrival, and toLocaleString builds a formatter a call (8 µs against 0.6). */
const counted = new Intl.NumberFormat('en');

/**
 * The status line: the selection, the style, what is drawn and the head
 * (`headName`: the file an imported head came from, not its id).
 */
export function statusText(state: EditorState, style: HairStyle, counts: { strands: number; points: number }, head: HeadMesh, headName: string = head.id): string {
  const segments = counts.points - counts.strands;
  return (
    `${selectionSummary(state)} — ${style.name || 'Untitled'} · ${style.wisps.length} wisps · ${counted.format(counts.strands)} strands drawn, ` +
    `${counted.format(segments)} segments · ${headName}, ${counted.format(head.indices.length / 3)} triangles`
  );
}

/**
 * "12.3 MB for 380,000 points (34 B each)": the buffers keep the room a
 * bigger style needed, so a small style after a big one says what is held
 * for how many points, not a per-point figure of thousands of bytes.
 */
export function gpuMemoryText(memory: { bytes: number; points: number; capacity: number }): string {
  const mb = `${(memory.bytes / 1048576).toFixed(1)} MB`;
  if (memory.capacity <= 0) return mb;
  const each = `${Math.round(memory.bytes / memory.capacity)} B each`;
  const room = `room for ${memory.capacity.toLocaleString('en')} points (${each})`;
  return memory.points >= memory.capacity * 0.5 ? `${mb} for ${memory.points.toLocaleString('en')} points (${Math.round(memory.bytes / Math.max(1, memory.points))} B each)` : `${mb}: ${room}, ${memory.points.toLocaleString('en')} drawn`;
}
