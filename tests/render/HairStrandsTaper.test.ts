import type { InstancedBufferAttribute, WebGLRenderer } from 'three';
import { describe, expect, it } from 'vitest';
import type { WispId } from '../../src/model/HairStyle';
import type { Profile } from '../../src/model/modifiers';
import { HairStrands } from '../../src/render/hair/HairStrands';
import { DEFAULT_TAPER_ROW } from '../../src/render/hair/TaperTable';

/**
 * Per-wisp tapers through HairStrands in Node: the instance lists name each
 * strand's taper row beside its slot (in the preview and the lines too),
 * and an edit sends only what it changed. prepare() runs against a renderer
 * that draws nothing and counts the texture rows sent.
 */
function fakeRenderer(): WebGLRenderer {
  const noop = (): void => {};
  return {
    autoClear: true,
    initTexture: noop,
    copyTextureToTexture: noop,
    getRenderTarget: () => null,
    setRenderTarget: noop,
    setScissor: noop,
    setScissorTest: noop,
    render: noop,
  } as unknown as WebGLRenderer;
}

const P = 4;
const id = (name: string) => name as WispId;

function strands(count: number) {
  const positions = new Float32Array(count * P * 3);
  for (let i = 0; i < positions.length; i += 3) positions[i + 1] = -i * 1e-4;
  return { positions, strandCount: count, pointsPerStrand: P };
}

const fine: Profile = [
  [0, 1],
  [1, 0.05],
];

function attribute(h: HairStrands, which: 'mesh' | 'previewMesh' | 'lines' | 'previewLines', name: 'aSlot' | 'aTaper'): InstancedBufferAttribute {
  return h[which].geometry.getAttribute(name) as InstancedBufferAttribute;
}

/** Taper row per drawn slot, from the full lists. */
function rowsBySlot(h: HairStrands, which: 'mesh' | 'previewMesh' = 'mesh'): Map<number, number> {
  const slots = attribute(h, which, 'aSlot').array;
  const tapers = attribute(h, which, 'aTaper').array;
  const out = new Map<number, number>();
  for (let i = 0; i < h[which].geometry.instanceCount; i++) out.set(slots[i]!, tapers[i]!);
  return out;
}

function setUp(): { h: HairStrands; renderer: WebGLRenderer } {
  const h = new HairStrands();
  const renderer = fakeRenderer();
  h.setWisp(id('a'), strands(300));
  h.setWisp(id('b'), strands(200));
  h.setWisp(id('c'), strands(100));
  h.prepare(renderer);
  h.takeUploadedBytes();
  return { h, renderer };
}

describe('per-wisp tapers in the hair buffers', () => {
  it('draws every strand with the default taper until a wisp gets one', () => {
    const { h } = setUp();
    expect([...rowsBySlot(h).values()].every((row) => row === DEFAULT_TAPER_ROW)).toBe(true);
    expect(h.mesh.geometry.instanceCount).toBe(600);
  });

  it('names the tapered wisp’s row on each of its strands, in the full lists, the preview and the lines alike', () => {
    const { h, renderer } = setUp();
    h.setWispTaper(id('b'), fine);
    h.prepare(renderer);
    const row = h.taperRow('b');
    expect(row).not.toBe(DEFAULT_TAPER_ROW);
    for (const which of ['mesh', 'previewMesh'] as const) {
      const rows = rowsBySlot(h, which);
      let tapered = 0;
      for (const [slot, r] of rows) {
        // b's run starts after a's (300 strands with room to grow).
        const isB = slot >= 375 && slot < 375 + 200;
        expect(r).toBe(isB ? row : DEFAULT_TAPER_ROW);
        if (isB) tapered++;
      }
      expect(tapered).toBeGreaterThan(0);
    }
    // The lines draw from the very same buffers.
    expect(attribute(h, 'lines', 'aTaper')).toBe(attribute(h, 'mesh', 'aTaper'));
    expect(attribute(h, 'previewLines', 'aTaper')).toBe(attribute(h, 'previewMesh', 'aTaper'));
    expect(h.lines.geometry.instanceCount).toBe(h.mesh.geometry.instanceCount);
  });

  it('sends only the tapered wisp’s run of the taper list, and leaves the slot list alone', () => {
    const { h, renderer } = setUp();
    const slots = attribute(h, 'mesh', 'aSlot');
    const tapers = attribute(h, 'mesh', 'aTaper');
    const slotVersion = slots.version;
    slots.clearUpdateRanges();
    tapers.clearUpdateRanges();
    h.setWispTaper(id('b'), fine);
    h.prepare(renderer);
    expect(slots.version).toBe(slotVersion);
    expect(tapers.updateRanges).toEqual([{ start: 300, count: 200 }]);
    // One row of the taper table: 3 RGBA float texels.
    expect(h.takeUploadedBytes()).toBe(48);
  });

  it('rewrites one table row, and no instance, when a taper’s knots change', () => {
    const { h, renderer } = setUp();
    h.setWispTaper(id('b'), fine);
    h.prepare(renderer);
    h.takeUploadedBytes();
    const tapers = attribute(h, 'mesh', 'aTaper');
    const version = tapers.version;
    const before = h.version;
    h.setWispTaper(id('b'), [
      [0, 1],
      [1, 1],
    ]);
    h.prepare(renderer);
    expect(tapers.version).toBe(version);
    expect(h.takeUploadedBytes()).toBe(48);
    // The shadow maps depend on how wide the ribbons are.
    expect(h.version).toBeGreaterThan(before);
    // The same knots again change nothing at all.
    const after = h.version;
    h.setWispTaper(id('b'), [
      [0, 1],
      [1, 1],
    ]);
    expect(h.version).toBe(after);
  });

  it('keeps a wisp’s taper across a regrowth that moves its strands, and drops it on request', () => {
    const { h, renderer } = setUp();
    h.setWispTaper(id('a'), fine);
    h.prepare(renderer);
    const row = h.taperRow('a');
    // Outgrows its run: moved to the end of the texture.
    h.setWisp(id('a'), strands(800));
    h.prepare(renderer);
    const rows = rowsBySlot(h);
    const aRows = [...rows].filter(([slot]) => slot >= 375 + 250 + 125).map(([, r]) => r);
    expect(aRows).toHaveLength(800);
    expect(aRows.every((r) => r === row)).toBe(true);
    h.setWispTaper(id('a'), null);
    h.prepare(renderer);
    expect([...rowsBySlot(h).values()].every((r) => r === DEFAULT_TAPER_ROW)).toBe(true);
  });

  it('gives a taper set before the strands arrive to the strands when they come', () => {
    const h = new HairStrands();
    const renderer = fakeRenderer();
    h.setWispTaper(id('late'), fine);
    h.prepare(renderer);
    h.setWisp(id('late'), strands(50));
    h.prepare(renderer);
    expect([...rowsBySlot(h).values()]).toEqual(new Array(50).fill(h.taperRow('late')));
  });
});
