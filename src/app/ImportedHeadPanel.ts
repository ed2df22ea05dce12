import { buildMannequinHead } from '../geometry/head/mannequin';
import type { Editor } from '../editor/Editor';
import type { HairStyle } from '../model/HairStyle';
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
    { file: record.name, triangles: report.triangles, scalpTriangles: head.scalpTriangles.length, mirror, scale: report.scale },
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
    },
  );
  if (!report.symmetric && report.symmetryMessage) notify(report.symmetryMessage);
}
