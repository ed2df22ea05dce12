import { BufferAttribute, BufferGeometry, LineBasicMaterial, LineSegments, Scene, Color } from 'three';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';
import { LineSegments2 } from 'three/addons/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/addons/lines/LineSegmentsGeometry.js';
import type { Studio } from '../../app/Studio';

function median(values: number[]): number {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 ? sorted[mid]! : (sorted[mid - 1]! + sorted[mid]!) / 2;
}

/** Waits until the GPU has finished everything submitted (a one-pixel read forces it). */
function finish(studio: Studio): void {
  const gl = studio.viewport.renderer.getContext();
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
}

function timeFrames(studio: Studio, frames: number, draw: () => void): number {
  draw();
  finish(studio);
  const times: number[] = [];
  for (let i = 0; i < frames; i++) {
    const start = performance.now();
    draw();
    finish(studio);
    times.push(performance.now() - start);
  }
  return median(times);
}

/** All strand points shown, as segment pairs (what LineSegments wants). */
function segmentPairs(studio: Studio): { pairs: Float32Array; points: number } {
  const hair = studio.scene.hair;
  const style = studio.store.current;
  const parts: Float32Array[] = [];
  let segments = 0;
  const P = style.hair.pointsPerStrand;
  for (const wisp of style.wisps) {
    const positions = hair.wispPositions(wisp.id);
    if (!positions) continue;
    parts.push(positions);
    segments += (positions.length / 3 / P) * (P - 1);
  }
  const pairs = new Float32Array(segments * 6);
  let o = 0;
  for (const positions of parts) {
    for (let s = 0; s < positions.length / 3 / P; s++) {
      for (let j = 0; j < P - 1; j++) {
        const a = (s * P + j) * 3;
        pairs.set(positions.subarray(a, a + 6), o);
        o += 6;
      }
    }
  }
  return { pairs, points: segments + parts.reduce((n, p) => n + p.length / 3 / P, 0) };
}

/** One timed configuration: `setup` puts it in place, `run` is what is timed. */
interface Row {
  readonly key: string;
  readonly setup: () => void;
  readonly run: () => void;
}

/**
 * Times rows in interleaved rounds (each round: every row once, after an
 * untimed warm-up frame of its own), so the slow drifts of a shared machine
 * fall on all rows alike and the ratios between rows hold; medians per row.
 */
function timeInterleaved(studio: Studio, rounds: number, rows: readonly Row[]): Record<string, number> {
  const times = new Map<string, number[]>(rows.map((r) => [r.key, []]));
  for (let round = 0; round < rounds; round++) {
    for (const row of rows) {
      row.setup();
      row.run();
      finish(studio);
      const start = performance.now();
      row.run();
      finish(studio);
      times.get(row.key)!.push(performance.now() - start);
    }
  }
  return Object.fromEntries([...times].map(([key, t]) => [key, median(t)]));
}

/**
 * Frame times (ms, medians) of the hair as the studio shows it, against
 * three.js's own ways of drawing the same strands, and the shadow-map
 * builds: the `render.*` rows of `npm run bench`.
 */
export function renderBench(studio: Studio, frames: number, withBaselines: boolean, fullOnly = false): Record<string, number> {
  const results: Record<string, number> = {};
  const viewport = studio.viewport;
  const scene = studio.scene;
  const renderer = viewport.renderer;
  const draw = (): void => viewport.drawNow();
  const settings = scene.settings;
  const full = { shadows: true, antiAliasing: 'fxaa', build: 'mrt', placement: 'uniform' } as const;

  if (fullOnly) {
    scene.apply(full);
    results['render.full_cached_ms'] = timeFrames(studio, frames, draw);
    scene.apply(settings);
    return results;
  }

  const rows: Row[] = [];
  let cleanUp = (): void => {};
  if (withBaselines) {
    // The floor and what a three.js user would pick: the same strands as lines.
    const { pairs } = segmentPairs(studio);
    const lineScene = new Scene();
    lineScene.background = new Color('#2a2c31');
    lineScene.add(scene.headModel.mesh.clone());
    const naive = new BufferGeometry();
    naive.setAttribute('position', new BufferAttribute(pairs, 3));
    const naiveLines = new LineSegments(naive, new LineBasicMaterial({ color: '#4b3221' }));
    lineScene.add(naiveLines);
    rows.push({ key: 'render.naive_lines_ms', setup: () => {}, run: () => renderer.render(lineScene, viewport.camera) });
    cleanUp = () => {
      lineScene.remove(naiveLines);
      naive.dispose();
    };
    // Fat lines take seconds a frame in software: timed on their own, not in every round.
    const fat = new LineSegmentsGeometry();
    fat.setPositions(pairs);
    const fatMaterial = new LineMaterial({ color: 0x4b3221, linewidth: 1, worldUnits: false });
    fatMaterial.resolution.set(renderer.domElement.width, renderer.domElement.height);
    const fatLines = new LineSegments2(fat, fatMaterial);
    lineScene.add(fatLines);
    lineScene.remove(naiveLines);
    results['render.fat_lines_ms'] = timeFrames(studio, Math.min(frames, 3), () => renderer.render(lineScene, viewport.camera));
    lineScene.remove(fatLines);
    lineScene.add(naiveLines);
    fat.dispose();
    fatMaterial.dispose();
  }
  const layersFor = (build: 'mrt' | 'four-pass'): void => {
    scene.apply({ ...full, build });
    scene.buildShadowLayers(renderer);
  };
  const frame = (key: string, changes: Parameters<typeof scene.apply>[0]): Row => ({ key, setup: () => scene.apply(changes), run: draw });
  rows.push(
    frame('render.ribbons_ms', { shadows: false, antiAliasing: 'none' }),
    // The same with every strand drawn as triangles, however thin (the studio draws sub-pixel hair as lines).
    {
      key: 'render.ribbons_triangles_ms',
      setup: () => scene.apply({ shadows: false, antiAliasing: 'none' }),
      run: () => {
        scene.primitiveChoice = 'ribbons';
        draw();
        scene.primitiveChoice = 'auto';
      },
    },
    frame('render.full_cached_ms', full),
    frame('render.aa_none_ms', { ...full, antiAliasing: 'none' }),
    frame('render.aa_box_ms', { ...full, antiAliasing: 'box' }),
    frame('render.aa_gauss_ms', { ...full, antiAliasing: 'gaussian' }),
    frame('render.aa_fxaa_ms', { ...full, antiAliasing: 'fxaa' }),
    // The 16 layers alone: the head's depth pass and the light's fit are the same for both and done in setup.
    { key: 'render.osm_mrt_ms', setup: () => layersFor('mrt'), run: () => scene.shadows.rebuildLayers(renderer) },
    { key: 'render.osm_4pass_ms', setup: () => layersFor('four-pass'), run: () => scene.shadows.rebuildLayers(renderer) },
  );
  Object.assign(results, timeInterleaved(studio, frames, rows));
  cleanUp();
  scene.apply(full);
  results['render.full_recompute_ms'] = timeFrames(studio, frames, () => {
    scene.rebuildShadows(renderer);
    draw();
  });
  for (const [mode, key] of [['ssaa2', 'render.aa_ssaa2_ms'], ['msaa4', 'render.aa_msaa4_ms']] as const) {
    scene.apply({ antiAliasing: mode });
    results[key] = timeFrames(studio, frames, draw);
  }
  results['render.gpu_bytes_per_point'] = scene.hairMemory().perPoint;
  scene.apply(settings);
  return results;
}
