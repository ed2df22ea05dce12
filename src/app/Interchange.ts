import { Color } from 'three';
import type { HeadMesh } from '../geometry/head/HeadMesh';
import { generatedHairStrands } from '../io/groom/styleToHair';
import { writeHair } from '../io/groom/writeHair';
import { GroomError } from '../io/groom/Groom';
import { styleFileName } from '../io/readStyle';
import { renderViewToPng } from '../render/exportPng';
import { showProblem } from '../ui/Dialogs';
import { choosePngExport } from '../ui/ExportPngDialog';
import { download } from '../ui/download';
import { chooseExport, chooseImportFile } from '../ui/InterchangeDialogs';
import type { ToolbarItem } from '../ui/Toolbar';
import { GROOM_EXTENSIONS, GroomImport, isGroomFile } from './GroomImport';
import { HEAD_FILE_EXTENSIONS, importHeadFile, isHeadFile } from './HeadLibrary';
import type { ImportReport } from '../geometry/head/importedHead';
import type { HeadRecord } from '../io/head/headRecord';
import { HeadFileError } from '../io/head/HeadFileError';
import { HEAD_FILE_LIMITS } from '../io/head/headFileLimits';
import type { Studio } from './Studio';

/**
 * Files in and out of other tools: strand files imported as a groom, the
 * style's generated strands exported as `.hair`, pictures of the view.
 */
export class Interchange {
  readonly groom: GroomImport;

  constructor(
    private readonly studio: Studio,
    head: HeadMesh,
    panels: HTMLElement,
  ) {
    this.groom = new GroomImport(studio, head, panels);
  }

  static toolbarItems(get: () => Interchange | null): ToolbarItem[] {
    return [
      { id: 'import', label: 'Import', title: 'Import a strand file (.hair, .tfx, .data) or a head mesh (.glb, .gltf, .obj, .ply)', key: 'mod+i', run: () => void get()?.importDialog() },
      { id: 'export', label: 'Export', title: 'Export the strands as .hair, or a picture of the view', key: 'mod+e', run: () => void get()?.exportDialog() },
    ];
  }

  /** Called with an imported head to style on (the studio restarts on it); set by the app. */
  switchHead: ((imported: { record: HeadRecord; head: HeadMesh; report: ImportReport }) => Promise<boolean>) | null = null;

  /** Whether this file is one Import takes (the rest are styles). */
  takes(file: File): boolean {
    return isGroomFile(file.name) || isHeadFile(file.name);
  }

  async importFile(file: File): Promise<boolean> {
    if (isGroomFile(file.name)) return this.groom.importFile(file);
    if (isHeadFile(file.name)) return this.importHead(file);
    await showProblem('The file could not be imported', `${file.name} is not a strand file (.hair, .tfx, .data) or a head mesh (.glb, .gltf, .obj, .ply). Your style is unchanged.`);
    return false;
  }

  /** Reads a head mesh and, if it can be a head, moves the studio onto it. */
  async importHead(file: File): Promise<boolean> {
    if (file.size > HEAD_FILE_LIMITS.fileBytes) {
      await showProblem('The head could not be imported', `${file.name} is ${file.size.toLocaleString('en')} bytes; the studio reads meshes of at most ${HEAD_FILE_LIMITS.fileBytes.toLocaleString('en')}. Your style is unchanged.`);
      return false;
    }
    const end = this.studio.idle.begin();
    let imported: Awaited<ReturnType<typeof importHeadFile>>;
    try {
      this.studio.notice.show(`Importing ${file.name}…`);
      imported = await importHeadFile(file);
    } catch (error) {
      const message = error instanceof HeadFileError ? error.message : `It could not be read (${error instanceof Error ? error.message : String(error)}).`;
      await showProblem('The head could not be imported', `${message} Your style is unchanged.`);
      return false;
    } finally {
      end();
    }
    return this.switchHead ? this.switchHead(imported) : false;
  }

  async importDialog(): Promise<boolean> {
    const file = await chooseImportFile([...GROOM_EXTENSIONS, ...HEAD_FILE_EXTENSIONS].join(','));
    return file ? this.importFile(file) : false;
  }

  async exportDialog(): Promise<void> {
    const choice = await chooseExport(this.styledStrands());
    if (choice === 'hair') await this.exportHair();
    if (choice === 'png') await this.exportPng();
  }

  /** A picture of the view at a size the user picks, supersampled. */
  async exportPng(): Promise<void> {
    const canvas = this.studio.viewport.renderer.domElement;
    const options = await choosePngExport({ width: canvas.width, height: canvas.height });
    if (!options) return;
    const end = this.studio.idle.begin();
    try {
      const name = styleFileName(this.studio.store.current).replace(/\.json$/, '.png');
      download(await renderViewToPng(this.studio.viewport, options), name);
      this.studio.notice.show(`Exported ${name}, ${options.width} × ${options.height} pixels.`);
    } catch (error) {
      await showProblem('The picture could not be exported', error instanceof Error ? error.message : String(error));
    } finally {
      end();
    }
  }

  /** The style's generated strands as a `.hair` download. */
  async exportHair(): Promise<void> {
    const bytes = this.styleHairBytes();
    if (!bytes) return;
    const name = styleFileName(this.studio.store.current).replace(/\.json$/, '.hair');
    download(new Blob([bytes as Uint8Array<ArrayBuffer>], { type: 'application/octet-stream' }), name);
    this.studio.notice.show(`Exported ${name}.`);
  }

  /** The `.hair` file of the style's generated strands as drawn now, or null (with a message) when there are none. */
  styleHairBytes(): Uint8Array | null {
    const style = this.studio.store.current;
    const hair = this.studio.scene.hair;
    const wisps: Float32Array[] = [];
    for (const wisp of style.wisps) {
      const positions = hair.wispPositions(wisp.id);
      if (positions && positions.length > 0) wisps.push(positions);
    }
    if (wisps.length === 0) {
      this.studio.notice.show('This style has no hair to export yet.');
      return null;
    }
    const colour = new Color(style.hair.colour);
    try {
      const strands = generatedHairStrands(wisps, style.hair.pointsPerStrand, {
        strandWidth: style.hair.strandWidth,
        tipFraction: hair.tipFraction,
        colour: [colour.r, colour.g, colour.b],
      });
      return writeHair(strands, { text: `Hair Studio: ${style.name || 'Untitled'} (metres)`, defaultThickness: style.hair.strandWidth, defaultColour: [colour.r, colour.g, colour.b] });
    } catch (error) {
      void showProblem('The strands could not be exported', error instanceof GroomError ? error.message : String(error));
      return null;
    }
  }

  private styledStrands(): number {
    let strands = 0;
    for (const wisp of this.studio.store.current.wisps) strands += this.studio.scene.hair.strandCount(wisp.id);
    return strands;
  }
}
