import type { HeadMesh } from '../geometry/head/HeadMesh';
import type { ImportReport } from '../geometry/head/importedHead';
import type { HeadRecord } from '../io/head/headRecord';
import { HEAD_FILE_LIMITS } from '../io/head/headFileLimits';
import type { PngExportRequest } from '../io/pngExport';
import { styleFileName } from '../io/readStyle';
import { showProblem } from '../ui/Dialogs';
import { download } from '../ui/download';
import type { ToolbarItem } from '../ui/Toolbar';
import type { GroomImport, GroomImportHost, ImportedGroomState } from './GroomImport';
import type { KeptGroom } from './GroomKeeper';
import { GROOM_EXTENSIONS, GROOM_FORMATS_TEXT, isGroomFile, plyHoldsStrands } from './groomFiles';
import type { ExtraStrands } from './HairFlow';
import { HEAD_FILE_EXTENSIONS, isHeadFile } from './HeadLibrary';

/** A head read from a file, ready to style on. */
export interface ImportedHead {
  readonly record: HeadRecord;
  readonly head: HeadMesh;
  readonly report: ImportReport;
}

/** What Interchange works with: the style, its drawn strands, the view as a picture, and moving to another head. */
export interface InterchangeHost extends GroomImportHost {
  readonly hair: ExtraStrands & {
    wispPositions(wispId: string): Float32Array | null;
    readonly tipFraction: number;
  };
  /** The view's drawing-buffer size, pixels (where an exported picture's size starts). */
  canvasSize(): { width: number; height: number };
  /** The view drawn as a PNG file. */
  renderPng(request: PngExportRequest): Promise<Blob>;
  /** Moves the studio onto an imported head (asking first when the work is unsaved); resolves whether it did. */
  switchHead(imported: ImportedHead): Promise<boolean>;
}

/**
 * Files in and out of other tools: strand files imported as a groom, head
 * meshes to style on, the style's generated strands exported as `.hair`,
 * pictures of the view. The readers, writers and their dialogs load when
 * first used, not with the studio.
 */
export class Interchange {
  private groomImport: Promise<GroomImport> | null = null;
  private loadedGroom: GroomImport | null = null;

  constructor(private readonly host: InterchangeHost) {}

  toolbarItems(): ToolbarItem[] {
    return [
      { id: 'import', label: 'Import', title: `Import a strand file (${GROOM_FORMATS_TEXT}) or a head mesh (.glb, .gltf, .obj, .ply)`, key: 'mod+i', run: () => void this.importDialog() },
      { id: 'export', label: 'Export', title: 'Export the strands as .hair, Alembic (.abc), USD (.usda) or a picture of the view', key: 'mod+e', run: () => void this.exportDialog() },
    ];
  }

  /** The imported groom now, or null. */
  get groom(): ImportedGroomState | null {
    return this.loadedGroom?.state ?? null;
  }

  /** The groom importer, loaded on first use (tests place and turn the groom through it). */
  grooms(): Promise<GroomImport> {
    this.groomImport ??= import('./GroomImport').then(({ GroomImport }) => (this.loadedGroom = new GroomImport(this.host)));
    return this.groomImport;
  }

  /**
   * Shows again the groom kept from the last visit, if there is one (the
   * groom import loads only then); the studio counts as busy until it is
   * drawn or has said why it is not.
   */
  async restoreKeptGroom(kept: Promise<KeptGroom>): Promise<void> {
    const end = this.host.idle.begin();
    try {
      const found = await kept;
      if (found === null) return;
      if ('problem' in found) {
        this.host.keeping?.forget();
        this.host.notify(`The groom kept from your last visit could not be read (${found.problem}); it is no longer kept. Your style is unchanged.`);
        return;
      }
      await (await this.grooms()).restore(found.file, found.view);
    } finally {
      end();
    }
  }

  /** Whether this file is one Import takes (the rest are styles). */
  takes(file: File): boolean {
    return isGroomFile(file.name) || isHeadFile(file.name);
  }

  async importFile(file: File): Promise<boolean> {
    // A .ply is a head or a groom, as its header says: faces make a surface, strands or edges make hair.
    const ply = file.name.toLowerCase().endsWith('.ply');
    if (ply ? await plyHoldsStrands(file) : isGroomFile(file.name)) return (await this.grooms()).importFile(file);
    if (isHeadFile(file.name)) return this.importHead(file);
    await showProblem('The file could not be imported', `${file.name} is not a strand file (${GROOM_FORMATS_TEXT}) or a head mesh (.glb, .gltf, .obj, .ply). Your style is unchanged.`);
    return false;
  }

  /** Reads a head mesh and, if it can be a head, moves the studio onto it. */
  async importHead(file: File): Promise<boolean> {
    if (file.size > HEAD_FILE_LIMITS.fileBytes) {
      await showProblem('The head could not be imported', `${file.name} is ${file.size.toLocaleString('en')} bytes; the studio reads meshes of at most ${HEAD_FILE_LIMITS.fileBytes.toLocaleString('en')}. Your style is unchanged.`);
      return false;
    }
    const end = this.host.idle.begin();
    let imported: ImportedHead;
    try {
      this.host.notify(`Importing ${file.name}…`);
      const { importHeadFile, HeadFileError } = await import('./headImport');
      try {
        imported = await importHeadFile(file);
      } catch (error) {
        const message = error instanceof HeadFileError ? error.message : `It could not be read (${error instanceof Error ? error.message : String(error)}).`;
        this.host.clearNotice();
        await showProblem('The head could not be imported', `${message} Your style is unchanged.`);
        return false;
      }
    } finally {
      end();
    }
    return this.host.switchHead(imported);
  }

  async importDialog(): Promise<boolean> {
    const { chooseImportFile } = await import('../ui/InterchangeDialogs');
    const file = await chooseImportFile([...new Set([...GROOM_EXTENSIONS, ...HEAD_FILE_EXTENSIONS])].join(','));
    return file ? this.importFile(file) : false;
  }

  async exportDialog(): Promise<void> {
    const { chooseExport } = await import('../ui/InterchangeDialogs');
    const choice = await chooseExport(this.styledStrands(), ['abc', 'usda']);
    if (choice?.format === 'hair') await this.exportHair();
    if (choice?.format === 'abc') await this.exportAlembic(choice.unit);
    if (choice?.format === 'usda') await this.exportUsda(choice.unit, choice.head);
    if (choice?.format === 'png') await this.exportPng();
  }

  /** The style's strands and key strands as an Alembic groom in Unreal's schema. */
  async exportAlembic(unit: 'cm' | 'm'): Promise<void> {
    const wisps = this.drawnWisps();
    if (!wisps) return;
    const name = styleFileName(this.host.store.current).replace(/\.json$/, '.abc');
    const end = this.host.idle.begin();
    try {
      this.host.notify(`Exporting ${name}…`);
      // The notice is painted before the writer takes the thread (a full head takes under a second).
      await new Promise((resolve) => setTimeout(resolve, 0));
      const { styleAlembicFile } = await import('./hairExport');
      const bytes = styleAlembicFile(this.host.store.current, wisps, this.host.hair.tipFraction, unit);
      download(new Blob([bytes as Uint8Array<ArrayBuffer>], { type: 'application/octet-stream' }), name);
      this.host.notify(`Exported ${name}: ${this.styledStrands().toLocaleString('en')} strands and their key strands as guides, in ${unit === 'cm' ? 'centimetres' : 'metres'}, ${megabytes(bytes.length)}.`);
    } catch (error) {
      this.host.clearNotice();
      await showProblem('The strands could not be exported', error instanceof Error ? error.message : String(error));
    } finally {
      end();
    }
  }

  /**
   * The style's strands and key strands as a USD text layer, written a
   * slice at a time with the progress shown, so that the page stays
   * responsive through a full head's hundred megabytes.
   */
  async exportUsda(unit: 'cm' | 'm', withHead: boolean): Promise<void> {
    const wisps = this.drawnWisps();
    if (!wisps) return;
    const name = styleFileName(this.host.store.current).replace(/\.json$/, '.usda');
    const end = this.host.idle.begin();
    try {
      const { styleUsdaSteps } = await import('./hairExport');
      const steps = styleUsdaSteps(this.host.store.current, wisps, this.host.hair.tipFraction, { unit, ...(withHead ? { head: this.host.head } : {}) });
      let shown = -1;
      let written = 0;
      for (;;) {
        const step = steps.next();
        if (step.done) {
          download(new Blob(step.value, { type: 'model/vnd.usda' }), name);
          written = step.value.reduce((n, c) => n + c.length, 0);
          break;
        }
        const percent = Math.floor(step.value * 100);
        if (percent !== shown) {
          shown = percent;
          this.host.notify(`Exporting ${name}: ${percent} %`);
        }
        // Let the page paint and take input between slices.
        await new Promise((resolve) => setTimeout(resolve, 0));
      }
      this.host.notify(`Exported ${name}: ${this.styledStrands().toLocaleString('en')} strands and their key strands as guides, in ${unit === 'cm' ? 'centimetres' : 'metres'}${withHead ? ', with the head' : ''}, ${megabytes(written)}.`);
    } catch (error) {
      this.host.clearNotice();
      await showProblem('The strands could not be exported', error instanceof Error ? error.message : String(error));
    } finally {
      end();
    }
  }

  /** A picture of the view at a size the user picks, supersampled. */
  async exportPng(): Promise<void> {
    const { choosePngExport } = await import('../ui/ExportPngDialog');
    const options = await choosePngExport(this.host.canvasSize());
    if (!options) return;
    const end = this.host.idle.begin();
    try {
      const name = styleFileName(this.host.store.current).replace(/\.json$/, '.png');
      download(await this.host.renderPng(options), name);
      this.host.notify(`Exported ${name}, ${options.width} × ${options.height} pixels.`);
    } catch (error) {
      await showProblem('The picture could not be exported', error instanceof Error ? error.message : String(error));
    } finally {
      end();
    }
  }

  /** The style's generated strands as a `.hair` download. */
  async exportHair(): Promise<void> {
    const bytes = await this.styleHairBytes();
    if (!bytes) return;
    const name = styleFileName(this.host.store.current).replace(/\.json$/, '.hair');
    download(new Blob([bytes as Uint8Array<ArrayBuffer>], { type: 'application/octet-stream' }), name);
    this.host.notify(`Exported ${name}.`);
  }

  /** The `.hair` file of the style's generated strands as drawn now, or null (with a message) when there are none. */
  async styleHairBytes(): Promise<Uint8Array | null> {
    const style = this.host.store.current;
    const wisps = this.drawnWisps();
    if (!wisps) return null;
    const { styleHairFile } = await import('./hairExport');
    try {
      return styleHairFile(style, wisps, this.host.hair.tipFraction);
    } catch (error) {
      void showProblem('The strands could not be exported', error instanceof Error ? error.message : String(error));
      return null;
    }
  }

  /** Each wisp's strands as drawn now, or null (with a message) when there are none. */
  private drawnWisps(): Float32Array[] | null {
    const wisps: Float32Array[] = [];
    for (const wisp of this.host.store.current.wisps) {
      const positions = this.host.hair.wispPositions(wisp.id);
      if (positions && positions.length > 0) wisps.push(positions);
    }
    if (wisps.length === 0) {
      this.host.notify('This style has no hair to export yet.');
      return null;
    }
    return wisps;
  }

  private styledStrands(): number {
    let strands = 0;
    for (const wisp of this.host.store.current.wisps) strands += this.host.hair.strandCount(wisp.id);
    return strands;
  }
}

/** "3.4 MB", "102 MB": a file's size for a notice. */
function megabytes(bytes: number): string {
  const mb = bytes / 2 ** 20;
  return `${mb < 10 ? mb.toFixed(1) : Math.round(mb).toLocaleString('en')} MB`;
}
