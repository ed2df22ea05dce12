import { Studio } from './app/Studio';
import { installTestHandle, testHandleEnabled } from './app/testHandle';
import type { HeadMesh } from './geometry/head/HeadMesh';
import { buildMannequinHead } from './geometry/head/mannequin';
import { loadPreset, loadPresetIndex, type PresetEntry } from './io/presets';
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

function describe(error: unknown): string {
  return error instanceof Error ? error.message : String(error);
}

async function openInitialStyle(head: HeadMesh, presets: readonly PresetEntry[]): Promise<{ style: HairStyle; presetId: string }> {
  const wanted = new URLSearchParams(location.search).get('style') ?? DEFAULT_PRESET;
  if (wanted === EMPTY) return { style: emptyStyle(head, 'Untitled'), presetId: '' };
  const entry = presets.find((p) => p.id === wanted) ?? presets.find((p) => p.id === DEFAULT_PRESET);
  if (!entry) return { style: emptyStyle(head, 'Untitled'), presetId: '' };
  return { style: await loadPreset(entry, head), presetId: entry.id };
}

async function boot(): Promise<void> {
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
  const head = buildMannequinHead();
  let presets: PresetEntry[] = [];
  let initial: { style: HairStyle; presetId: string } = { style: emptyStyle(head, 'Untitled'), presetId: '' };
  try {
    presets = await loadPresetIndex();
    initial = await openInitialStyle(head, presets);
  } catch (error) {
    showMessage(message, 'The style could not be opened', `${describe(error)}. The studio starts with an empty style.`);
  }
  try {
    const openPreset = (id: string): void => {
      const entry = presets.find((p) => p.id === id);
      if (!entry || !studio) return;
      const end = studio.idle.begin();
      loadPreset(entry, head)
        .then((style) => studio?.openStyle(style, entry.id))
        .catch((error: unknown) => showMessage(message, 'The style could not be opened', describe(error)))
        .finally(end);
    };
    studio = new Studio(
      { viewport: element('viewport'), toolbar: element('toolbar'), tools: element('tools'), status: element('status'), panels: element('panels') },
      head,
      initial.style,
      { presets, openPreset },
    );
    studio.openStyle(initial.style, initial.presetId);
  } catch (error) {
    bootError = `The studio could not start: ${describe(error)}`;
    showMessage(message, 'The studio could not start', bootError);
    return;
  }
  await studio.idle.whenIdle();
}

const ready = boot();
if (testHandleEnabled()) installTestHandle(ready, () => studio, () => bootError);
