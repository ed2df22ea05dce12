/**
 * Regenerates the built-in styles in public/styles/ from src/model/presets:
 * `npx tsx scripts/build-presets.ts`. Each is checked by the same validator
 * that guards files and links before it is written.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { buildMannequinHead } from '../src/geometry/head/mannequin';
import { expectedStrandCount } from '../src/model/density';
import { PRESETS, type PresetId } from '../src/model/presets/presetStyles';
import { validateStyle } from '../src/model/validateStyle';

const head = buildMannequinHead();
mkdirSync('public/styles', { recursive: true });
// Thumbnails (thumbs/<id>.png) are rendered from these files by scripts/build-thumbnails.ts.
const index: Array<{ id: string; name: string; file: string; thumbnail: string }> = [];
for (const [id, preset] of Object.entries(PRESETS) as Array<[PresetId, (typeof PRESETS)[PresetId]]>) {
  const style = preset.build(head);
  const checked = validateStyle(JSON.parse(JSON.stringify(style)), head);
  if (!checked.ok) throw new Error(`preset ${id} is invalid: ${checked.error.message}`);
  const file = `${id}.json`;
  writeFileSync(`public/styles/${file}`, `${JSON.stringify(style)}\n`);
  index.push({ id, name: preset.name, file, thumbnail: `thumbs/${id}.png` });
  const controls = style.wisps.reduce((n, w) => n + w.keyStrand.length, 0);
  const strands = Math.round(expectedStrandCount(style, head));
  console.log(`${file}: ${style.wisps.length} wisps, ${controls} control points, ${strands} strands expected`);
}
writeFileSync('public/styles/index.json', `${JSON.stringify(index, null, 2)}\n`);
