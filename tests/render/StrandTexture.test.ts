import fc from 'fast-check';
import type { Box2, DataTexture, Vector2, WebGLRenderer } from 'three';
import { describe, expect, it } from 'vitest';
import { STRAND_TEXTURE_WIDTH, StrandTexture } from '../../src/render/hair/StrandTexture';
import { runs } from '../fuzzSettings';

const W = STRAND_TEXTURE_WIDTH;

/** A renderer that keeps, texel by texel, what texSubImage2D (through copyTextureToTexture) was handed. */
function recordingRenderer(): { renderer: WebGLRenderer; sent: Map<number, number>; twice: () => number; calls: () => number } {
  /** Texel → its x, as sent (the test's points have distinct x). */
  const sent = new Map<number, number>();
  let calls = 0;
  let twice = 0;
  const renderer = {
    initTexture: () => undefined,
    copyTextureToTexture(source: DataTexture, _target: unknown, region: Box2, at: Vector2) {
      calls++;
      const { data, width, height } = source.image as { data: Float32Array; width: number; height: number };
      expect(region.min.x).toBe(0);
      expect(region.max.x).toBe(width);
      expect(region.max.y).toBe(height);
      expect(data.length).toBe(width * height * 3);
      expect(at.x + width).toBeLessThanOrEqual(W);
      for (let r = 0; r < height; r++) {
        for (let c = 0; c < width; c++) {
          const texel = (at.y + r) * W + at.x + c;
          if (sent.has(texel)) twice++;
          sent.set(texel, data[(r * width + c) * 3]!);
        }
      }
    },
  } as unknown as WebGLRenderer;
  return { renderer, sent, twice: () => twice, calls: () => calls };
}

describe('StrandTexture', () => {
  it('sends exactly the points written, as a row’s part, whole rows and a row’s part, and says which', () => {
    fc.assert(
      fc.property(fc.array(fc.tuple(fc.integer({ min: 0, max: 6 * W }), fc.integer({ min: 1, max: 3 * W })), { minLength: 1, maxLength: 5 }), (writes) => {
        const texture = new StrandTexture(10 * W);
        const { renderer, sent, twice, calls } = recordingRenderer();
        texture.upload(renderer); // the first upload is the whole texture
        texture.takeUploadedBytes();
        const wanted = new Set<number>();
        let value = 1;
        for (const [first, count] of writes) {
          const positions = new Float32Array(count * 3).map(() => value++);
          texture.write(first, positions);
          for (let i = first; i < first + count; i++) wanted.add(i);
        }
        const ranges = texture.upload(renderer);
        expect(twice()).toBe(0);
        expect([...sent.keys()].sort((a, b) => a - b)).toEqual([...wanted].sort((a, b) => a - b));
        const wrong = [...sent].filter(([texel, x]) => texture.read(texel, 1)[0] !== x);
        expect(wrong).toEqual([]);
        expect(texture.takeUploadedBytes()).toBe(wanted.size * 12);
        const named = new Set<number>();
        for (const { from, to } of ranges) for (let i = from; i < to; i++) named.add(i);
        expect(named).toEqual(wanted);
        // Three calls a range at most: the part of its first row, its whole rows, the part of its last.
        expect(calls()).toBeLessThanOrEqual(3 * ranges.length);
      }),
      { numRuns: runs(60) },
    );
  });
});
