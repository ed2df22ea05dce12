import { checkedAdjust, isUnadjusted, UNADJUSTED } from '../geometry/head/headAdjust';
import { UPRIGHT } from '../geometry/head/headOrientation';
import { buildMannequinHead } from '../geometry/head/mannequin';
import type { Editor } from '../editor/Editor';
import type { HairStyle } from '../model/HairStyle';
import { showProblem } from '../ui/Dialogs';
import { HeadPanel } from '../ui/HeadPanel';
import type { LoadedHead } from './HeadLibrary';
import type { HeadSwitch } from './HeadSwitch';

/**
 * The Head panel of an imported head: what it is, its mirror map, and
 * painting its scalp with the editor's Scalp paint tool; applying the
 * painting (or going back to the mannequin) moves the studio through the
 * head switch.
 */
export function showImportedHead(
  panels: HTMLElement,
  loaded: LoadedHead,
  editor: Pick<Editor, 'scalpMask' | 'setTool' | 'state'>,
  heads: HeadSwitch,
  style: () => HairStyle,
  notify: (message: string) => void,
): void {
  const { record, report, head } = loaded;
  if (!record || !report) return;
  const mask = editor.scalpMask;
  const mirror = report.symmetric ? `on: ${Math.round(report.mirroredFraction * 100)} % of the scalp has a mirror image` : (report.symmetryMessage ?? 'off');
  new HeadPanel(
    panels,
    { file: record.name, triangles: report.triangles, scalpTriangles: head.scalpTriangles.length, mirror, scale: report.scale, orientation: record.orientation ?? UPRIGHT, adjust: record.adjust ?? UNADJUSTED },
    {
      scalpTriangles: () => mask.scalpTriangles(),
      painting: () => editor.state.tool === 'paint-scalp',
      subscribe: (listener) => {
        const a = mask.subscribe(listener);
        const b = editor.state.subscribe(listener);
        return () => {
          a();
          b();
        };
      },
    },
    {
      paint: (on) => editor.setTool(on ? 'paint-scalp' : 'style'),
      brush: (radiusMm, erase) => {
        mask.radius = radiusMm / 1000;
        mask.erase = erase;
      },
      apply: () => void heads.applyScalp(record, mask, style()),
      discard: () => mask.discard(),
      mannequin: () => void heads.moveTo(buildMannequinHead(), null, 'the mannequin'),
      orient: (orientation) =>
        import('./headImport')
          .then(({ reorientedHead }) => {
            const turned = reorientedHead(record, orientation);
            return heads.moveTo(turned.head, turned.record, `${record.name} stood up on ${orientation.up}, turned ${orientation.turn}°`);
          })
          .catch(async (error: unknown) => {
            await showProblem('The head could not be turned', `${error instanceof Error ? error.message : String(error)} Your style is unchanged.`);
            return false;
          }),
      adjust: async (wanted) => {
        const adjust = checkedAdjust(wanted);
        if (!adjust) {
          await showProblem('The head was not changed', 'Its size and shift must be numbers. Your style is unchanged.');
          return false;
        }
        const now = record.adjust ?? UNADJUSTED;
        if (adjust.size === now.size && adjust.raise === now.raise && adjust.forward === now.forward) return false;
        try {
          const { adjustedHead } = await import('./headImport');
          const moved = adjustedHead(record, adjust);
          const how = isUnadjusted(adjust) ? 'as placed from its shape' : `at ${(adjust.size * 100).toFixed(1)} %, raised ${(adjust.raise * 1000).toFixed(1)} mm, forward ${(adjust.forward * 1000).toFixed(1)} mm`;
          return await heads.moveTo(moved.head, moved.record, `${record.name} ${how}`);
        } catch (error) {
          await showProblem('The head could not be sized', `${error instanceof Error ? error.message : String(error)} Your style is unchanged.`);
          return false;
        }
      },
    },
  );
  // Once a page per head: not again each time the studio is built on it anew (a size or a scalp applied).
  if (!report.symmetric && report.symmetryMessage && !toldMirror.has(record.name)) {
    toldMirror.add(record.name);
    notify(report.symmetryMessage);
  }
}

/** Head files whose mirror notice was shown on this page. */
const toldMirror = new Set<string>();
