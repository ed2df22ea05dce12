/**
 * `npm run bench`: every speed and memory figure the issues name, measured
 * in one run (compare rows of the same run, never across machines), printed
 * as a table and written to bench-results.json.
 *
 * It runs as a Vite SSR bundle (see package.json), not through tsx: tsx's
 * loader makes this numeric code run about 2.5 times slower than the same
 * code bundled, which is what the browser and the worker run.
 *
 * `--node-only` leaves the browser out; `--browser-only` the Node rows;
 * `--only=edit,render` runs just those browser groups (see BROWSER_GROUPS;
 * implies --browser-only). A partial run updates its own keys in
 * bench-results.json and keeps the others.
 */
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { benchInBrowser, browserGroups } from './browser/studioBench';
import { buildMannequinHead } from '../src/geometry/head/mannequin';
import { benchHairGeneration } from './model/hairGeneration';
import { benchHeadBuild } from './model/headBuild';
import { benchHeadImport } from './model/headImport';
import { benchShareLinks } from './share/shareLinks';
import { benchGroomExports } from './io/groomExports';
import { benchBundle } from './build/bundleSize';
import { printTable, type BenchResults } from './table';

const notes: Record<string, string> = {
  'head.build_cold_ms': 'mannequin build, first in a fresh Node process',
  'head.build_ms': 'mannequin build, median of 8 warm builds (Node); goal < 300',
  'head.import_scan_ms': 'the scanned LeePerrySmith.glb read and built into a head to style on (Node), median of 3',
  'head.build_browser_ms': 'mannequin build in Chromium, median of 7',
  'boot.first_frame_ms': 'page load to first frame at 1024x768, median of 3 loads',
  'model.paper_roots_ms': 'root field for the paper-scale head (sampled once per density map and seed)',
  'model.paper_strands': 'strands at the paper scale (count)',
  'model.paper_ms': 'all wisps, 16,215 strands x 23 points, median of 5',
  'model.roots100k_ms': 'root field for 100k strands (sampled once per density map and seed)',
  'model.full100k_ms': 'all wisps of the smooth medium preset (each carries a clump), 100k strands x 32 points, collision included, median of 7 rounds (see the ratio to the floor below)',
  'model.full100k_plain_ms': 'the same 100k strands with no modifier at all (the paper\'s model alone), median of 7 rounds interleaved with full100k',
  'model.full100k_modifiers_ms': 'the same 100k strands with clump, curl, frizz and cut on every wisp, collision included, median of 7 rounds interleaved with full100k; goal <= 1.5 x full100k',
  'model.full100k_strands': 'strands in the full head (count)',
  'model.floor100k_ms': 'the floor: the same output written point by point into a Float32Array made beforehand, best of 9',
  'model.bytes_per_point': 'JS memory held per generated point (bytes); goal <= 16',
  'model.wisp1k_strands': 'strands in the edited wisp (count)',
  'model.wisp1k_ms': 'one wisp regenerated after a control-point move, median of 40; goal <= 2',
  'worker.wisp1k_strands': 'strands in the wisp sent through the worker (count)',
  'worker.wisp1k_roundtrip_ms': 'the same through the real worker in Chromium, transfer included, median of 40; goal <= 5',
  'edit.wisp_strands': 'strands in the wisp whose control point is dragged (count)',
  'edit.modifier_drag_strands': 'strands of the wisp whose curl radius is dragged (count)',
  'edit.modifier_drag_ms': 'mouse-move on the Wisp panel\'s curl-radius slider to the wisp\'s new strands uploaded, drawing excluded, median of 20; goal <= 16',
  'edit.update_ms': 'pointer-move on its control point to its new strands uploaded (the preview quarter a drag draws; the rest grow as it ends), drawing excluded, median of 20; goal <= 16',
  'edit.density_strands': 'strands of the smooth medium style at full density, where the density dabs land (count)',
  'edit.density_dab_ms': 'one 8 mm density-brush dab by pointer events to the regrown wisps uploaded, median of 20; goal <= 0.1 x full_regen',
  'edit.full_regen_ms': 'the same style regrown whole (a density change over the whole scalp) through the same path, median of 7',
  'edit.select_triangles': 'scalp triangles a Scalp-tool click selects (count)',
  'edit.select_hair_draws': 'times the hair was drawn in all the timed clicks\' frames (0: they drew the head and the handles alone)',
  'edit.select_frame_ms': 'a Scalp-tool click by pointer events on the smooth medium style at full density, pointer-down to its frame done on the GPU, median of 7; goal <= 0.2 x full_frame',
  'edit.full_frame_ms': 'a full redraw of the same view (hair, head, handles; shadow maps cached), request to frame done on the GPU, median of 5',
  'edit.brush_dab_wisps': 'wisps one Comb dab changes (count)',
  'edit.brush_dab_radius_mm': 'the brush radius that touches them (the smallest of a few reaching ten wisps), mm',
  'edit.brush_dab_ms': 'one Comb dab by pointer events on the same style, inside a stroke under way: the pointer-move to every wisp it changed uploaded (their preview quarter, what a stroke draws), drawing excluded, median of 20 in 4 rounds; goal <= 3 x update',
  'edit.brush_dab_update_ms': 'edit.update_ms\'s benchmark again, in 4 rounds of 5 moves taking turns with the dabs\' (the baseline of their goal, timed alike as the machine\'s speed drifts)',
  'edit.brush_release_ms': 'that stroke let go: pointer-up to all the strands of the wisps it changed grown in full and uploaded, drawing excluded, median of 20',
  'build.bundle_bytes': 'all JavaScript of a production build (app chunks and workers), bytes',
  'build.bundle_gzip_bytes': 'the same, gzipped at level 9, bytes',
  'build.first_paint_bytes': 'the JavaScript the page loads before its first frame (the entry chunk and the hair worker), bytes',
  'render.paper_strands': 'strands drawn at the paper scale, 23 points each (count)',
  'render.naive_lines_ms': 'three.js LineSegments + LineBasicMaterial, same strands: the floor',
  'render.fat_lines_ms': 'three.js LineSegments2 / LineMaterial at 1 px',
  'render.ribbons_ms': 'ours: ribbons, Kajiya-Kay, no shadows, no AA (sub-pixel strands as 1-px lines)',
  'render.ribbons_triangles_ms': 'the same, every strand drawn as a triangle ribbon however thin',
  'render.full_cached_ms': 'ours: Kajiya-Kay + 16-layer opacity maps (cached) + FXAA',
  'render.full_recompute_ms': 'the same with the maps rebuilt every frame',
  'render.osm_mrt_ms': '16 layers in one MRT pass (the head depth pass and light fit left out)',
  'render.osm_4pass_ms': '16 layers in four passes',
  'render.aa_none_ms': 'full frame, no AA',
  'render.aa_box_ms': 'full frame, box filter',
  'render.aa_gauss_ms': 'full frame, Gaussian filter',
  'render.aa_fxaa_ms': 'full frame, FXAA',
  'render.aa_ssaa2_ms': 'full frame, 2x supersampling',
  'render.aa_msaa4_ms': 'full frame, MSAA 4x',
  'render.gpu_bytes_per_point': 'hair GPU buffer bytes per strand point; goal <= 32',
  'render.full100k_strands': 'strands in the full-head frame, 32 points each (count)',
  'render.full100k_ms': 'full frame (shadows cached, FXAA) at 100,000 strands x 32 points',
};

const only = process.argv.find((arg) => arg.startsWith('--only='));
const groups = only ? browserGroups(only.slice('--only='.length).split(',')) : undefined;
const withNode = !only && !process.argv.includes('--browser-only');
const withBrowser = !process.argv.includes('--node-only');
const results: BenchResults = {};
if (withNode) {
  const head = buildMannequinHead();
  const bundle = await benchBundle();
  const share = benchShareLinks(head);
  const exports = benchGroomExports();
  Object.assign(notes, share.notes, exports.notes);
  Object.assign(results, benchHeadBuild(), await benchHeadImport(), benchHairGeneration(head), share.results, exports.results, bundle);
}
if (withBrowser) Object.assign(results, await benchInBrowser(groups));
printTable(results, notes);
const ratio = (a: string, b: string): string => (results[a] && results[b] ? (results[a]! / results[b]!).toFixed(2) : 'n/a');
console.log('\nratios (targets in brackets):');
if (results['render.ribbons_ms'] !== undefined) {
  console.log(`  ribbons / fat_lines        ${ratio('render.ribbons_ms', 'render.fat_lines_ms')}  [<= 0.7]`);
  console.log(`  full_cached / naive_lines  ${ratio('render.full_cached_ms', 'render.naive_lines_ms')}  [<= 2.5]`);
  console.log(`  osm_4pass / osm_mrt        ${ratio('render.osm_4pass_ms', 'render.osm_mrt_ms')}  [>= 2]`);
  console.log(`  fxaa / none                ${ratio('render.aa_fxaa_ms', 'render.aa_none_ms')}  [<= 1.10]`);
  console.log(`  gauss / none               ${ratio('render.aa_gauss_ms', 'render.aa_none_ms')}  [<= 1.15]`);
}
if (results['model.full100k_ms'] !== undefined) {
  console.log(`  full100k / floor100k       ${ratio('model.full100k_ms', 'model.floor100k_ms')}`);
  console.log(`  modifiers / full100k       ${ratio('model.full100k_modifiers_ms', 'model.full100k_ms')}  [<= 1.5]`);
  console.log(`  modifiers / plain          ${ratio('model.full100k_modifiers_ms', 'model.full100k_plain_ms')}  (no modifier at all)`);
}
if (results['io.usda_export_100k_ms'] !== undefined) {
  console.log(`  usda_export / hair_export  ${ratio('io.usda_export_100k_ms', 'io.hair_export_100k_ms')}  [<= 3]`);
  console.log(`  usda held / output         ${ratio('io.usda_export_held_bytes', 'io.usda_export_100k_bytes')}  [<= 2]`);
  console.log(`  abc_export / hair_export   ${ratio('io.abc_export_100k_ms', 'io.hair_export_100k_ms')}  [<= 3]`);
}
if (results['edit.density_dab_ms'] !== undefined) console.log(`  density_dab / full_regen   ${ratio('edit.density_dab_ms', 'edit.full_regen_ms')}  [<= 0.1]`);
if (results['edit.select_frame_ms'] !== undefined) console.log(`  select_frame / full_frame  ${ratio('edit.select_frame_ms', 'edit.full_frame_ms')}  [<= 0.2]`);
if (results['edit.brush_dab_ms'] !== undefined) console.log(`  brush_dab / update         ${ratio('edit.brush_dab_ms', 'edit.brush_dab_update_ms')}  [<= 3]  (the update timed in turns with the dabs)`);
if (results['edit.brush_dab_ms'] !== undefined && results['edit.update_ms'] !== undefined) console.log(`  brush_dab / update (drag)  ${ratio('edit.brush_dab_ms', 'edit.update_ms')}  (edit.update_ms, timed minutes apart)`);
// A partial run keeps the other keys of the last whole one.
const kept: BenchResults = withNode && withBrowser && !groups ? {} : existsSync('bench-results.json') ? (JSON.parse(readFileSync('bench-results.json', 'utf8')) as BenchResults) : {};
writeFileSync('bench-results.json', `${JSON.stringify({ ...kept, ...results }, null, 2)}\n`);
console.log(`\nwritten to bench-results.json (${new Date().toISOString().slice(0, 10)}, ${cpus()[0]?.model ?? 'unknown CPU'} x${cpus().length})`);
