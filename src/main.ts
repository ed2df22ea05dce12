import { Studio } from './app/Studio';
import type { HeadMesh } from './geometry/head/HeadMesh';
import { Autosaver } from './app/Autosaver';
import { headForKeptWork } from './app/HeadLibrary';
import { LocalStore } from './io/localStore';
import { loadPreset, loadPresetIndex, type PresetEntry } from './io/presets';
import { isShareFragment } from './io/shareFragment';
import { showProblem } from './ui/Dialogs';
import { emptyStyle, type HairStyle } from './model/HairStyle';
import { supportsWebGL2 } from './render/webgl2Support';
import { showMessage } from './ui/messages';

const DEFAULT_PRESET = 'smooth-medium';
/** `?style=empty` opens a bald head: a fresh start. */
const EMPTY = 'empty';

function element(id: string): HTMLElement {
  const found = document.getElementById(id);
  if (!found) throw new Error(`index.html is missing #${id}`);
  return found;
}

let studio: Studio | null = null;
let bootError: string | null = null;
/** Studios started on this page: one at load, one more each time the studio moves to another head. */
let starts = 0;

function describe(error: unknown): string {
  return error instanceof Error ? error.message : String(error);
}

/** `?style=ID` asks for a built-in style; it is cleared once read, so a reload brings back the kept work instead. */
function requestedPreset(): string | null {
  const params = new URLSearchParams(location.search);
  const wanted = params.get('style');
  if (wanted === null) return null;
  params.delete('style');
  const rest = params.toString();
  history.replaceState(null, '', `${location.pathname}${rest ? `?${rest}` : ''}${location.hash}`);
  return wanted;
}

async function presetOrEmpty(head: HeadMesh, presets: readonly PresetEntry[], id: string): Promise<HairStyle> {
  const entry = id === EMPTY ? undefined : (presets.find((p) => p.id === id) ?? presets.find((p) => p.id === DEFAULT_PRESET));
  return entry ? loadPreset(entry, head) : emptyStyle(head, 'Untitled');
}

/** What a studio built again on another head takes over from the one before: the view and the scalp tint. */
interface CarriedOver {
  readonly view: { readonly position: readonly [number, number, number]; readonly target: readonly [number, number, number] };
  readonly tinted: boolean;
  /** The "Changing heads" message's heading while it shows (another message replaces it). */
  readonly notice: Element | null;
}

async function boot(carried?: CarriedOver): Promise<void> {
  const message = element('message');
  if (!supportsWebGL2()) {
    bootError = 'This browser cannot show the studio: it needs WebGL2.';
    showMessage(
      message,
      'WebGL2 is not available',
      'Hair Studio draws hair with WebGL2, which this browser or device does not provide or has switched off. ' +
        'Try a current Chrome, Edge, Firefox or Safari, and check that hardware acceleration is enabled.',
    );
    return;
  }
  const store = new LocalStore();
  // The head the kept work was made on (an imported one, or the mannequin).
  const loaded = await headForKeptWork(store);
  const head = loaded.head;
  const wanted = requestedPreset();
  const link = isShareFragment(location.hash);
  // The work kept from last time comes first; a link or ?style= then asks before replacing it.
  const kept = await Autosaver.restore(store, head);
  const restored = kept?.ok ? kept.session : null;
  let presets: PresetEntry[] = [];
  let initial: HairStyle = emptyStyle(head, 'Untitled');
  try {
    presets = await loadPresetIndex();
    if (restored) initial = restored.history.current;
    else if (!link || wanted !== null) initial = await presetOrEmpty(head, presets, wanted ?? DEFAULT_PRESET);
  } catch (error) {
    showMessage(message, 'The style could not be opened', `${describe(error)}. The studio starts with an empty style.`);
  }
  try {
    studio = new Studio(
      { root: element('studio'), viewport: element('viewport'), toolbar: element('toolbar'), tools: element('tools'), status: element('status'), panels: element('panels') },
      { loaded, initial, presets, localStore: store, restored, restart: () => void restart() },
    );
    starts++;
    if (carried) {
      studio.viewport.setCameraState(carried.view);
      if (carried.tinted) studio.setScalpTint(true);
      // The new studio is there: the "Changing heads" message goes, unless one about this boot has replaced it.
      if (carried.notice !== null && message.firstElementChild === carried.notice) message.hidden = true;
    }
    const { documents } = studio;
    if (loaded.problem) void showProblem('The head of your last session could not be loaded', `${loaded.problem} The studio starts on the mannequin.`);
    if (kept && !kept.ok) void showProblem('Your last session could not be restored', `${kept.error.message} It is kept in this browser, untouched; the studio starts afresh.`);
    if (link) void documents.openFromAddress();
    else if (restored && wanted === EMPTY) void documents.newStyle();
    else if (restored && wanted !== null) void documents.openPreset(wanted);
  } catch (error) {
    bootError = `The studio could not start: ${describe(error)}`;
    showMessage(message, 'The studio could not start', bootError);
    return;
  }
  await studio.idle.whenIdle();
}

/**
 * The studio moved to another head (or scalp), its work kept in the browser:
 * it is taken down and a new one starts on the page from that work, as at
 * load, without loading the page again. After the event that asked for it
 * has finished with the old one.
 */
async function restart(): Promise<void> {
  await Promise.resolve();
  const old = studio;
  // The view and the scalp tint carry over: the person is looking at the same place on the new head.
  const view = old ? { view: old.viewport.cameraState(), tinted: old.scene.headModel.showsScalp } : undefined;
  studio = null;
  old?.dispose();
  const message = element('message');
  showMessage(message, 'Changing heads', 'The studio is starting again on the head, with your work kept.');
  ready = boot(view && { ...view, notice: message.firstElementChild });
  await ready;
}

let ready = boot();
// The browser tests' handle (window.__hair) exists in development and test builds only: a production build drops this branch and the module with it.
if (import.meta.env.DEV || import.meta.env.MODE === 'test') {
  void import('./testing/testHandle').then(({ installTestHandle }) =>
    installTestHandle({ ready: () => ready, starts: () => starts }, () => studio, () => bootError),
  );
}
