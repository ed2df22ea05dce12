import { Studio } from './app/Studio';
import { installTestHandle, testHandleEnabled } from './app/testHandle';
import { buildMannequinHead } from './geometry/head/mannequin';
import { supportsWebGL2 } from './render/webgl2Support';
import { showMessage } from './ui/messages';

function element(id: string): HTMLElement {
  const found = document.getElementById(id);
  if (!found) throw new Error(`index.html is missing #${id}`);
  return found;
}

let studio: Studio | null = null;
let bootError: string | null = null;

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
  try {
    studio = new Studio({ viewport: element('viewport'), toolbar: element('toolbar'), status: element('status') }, head);
  } catch (error) {
    bootError = `The studio could not start: ${error instanceof Error ? error.message : String(error)}`;
    showMessage(message, 'The studio could not start', bootError);
    return;
  }
  await studio.idle.whenIdle();
}

const ready = boot();
if (testHandleEnabled()) installTestHandle(ready, () => studio, () => bootError);
