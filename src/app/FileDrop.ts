import { GROOM_FORMATS_TEXT } from './groomFiles';

/** Something that opens files of some kinds: style files, strand files, head meshes. */
export interface FileTaker {
  takes(file: File): boolean;
  open(file: File): Promise<unknown>;
}

/**
 * A file dropped anywhere on the studio goes to the first part that takes
 * it (strand files and meshes to Import, anything else to Open as a style,
 * whose message says what is wrong with it).
 */
export class FileDrop {
  constructor(studio: HTMLElement, takers: readonly FileTaker[], signal?: AbortSignal) {
    const target = document.createElement('div');
    target.id = 'drop-target';
    target.textContent = `Drop a style (.json), a strand file (${GROOM_FORMATS_TEXT}) or a head mesh (.glb, .obj, .ply)`;
    target.hidden = true;
    studio.appendChild(target);
    const hasFiles = (event: DragEvent): boolean => event.dataTransfer?.types.includes('Files') ?? false;
    window.addEventListener('dragover', (event) => {
      if (!hasFiles(event)) return;
      event.preventDefault();
      if (event.dataTransfer) event.dataTransfer.dropEffect = 'copy';
      target.hidden = false;
    }, { signal });
    window.addEventListener('dragleave', (event) => {
      if (event.relatedTarget === null) target.hidden = true;
    }, { signal });
    window.addEventListener('drop', (event) => {
      if (!hasFiles(event)) return;
      event.preventDefault();
      target.hidden = true;
      const file = event.dataTransfer?.files[0];
      if (!file) return;
      const taker = takers.find((t) => t.takes(file)) ?? takers[takers.length - 1];
      void taker?.open(file);
    }, { signal });
  }
}
