import { describe, expect, it } from 'vitest';
import { bandsAround, type PixelRect } from '../../src/render/post/FramePipeline';

const area = (rects: readonly PixelRect[]): number => rects.reduce((sum, r) => sum + r.width * r.height, 0);

function covers(rects: readonly PixelRect[], x: number, y: number): number {
  return rects.filter((r) => x >= r.x && x < r.x + r.width && y >= r.y && y < r.y + r.height).length;
}

describe('bandsAround', () => {
  it('tiles the frame outside the rectangle, each pixel once', () => {
    const frame = { width: 40, height: 30 };
    const rect = { x: 10, y: 5, width: 12, height: 8 };
    const bands = bandsAround(rect, frame);
    expect(area(bands) + rect.width * rect.height).toBe(frame.width * frame.height);
    for (let y = 0; y < frame.height; y++) {
      for (let x = 0; x < frame.width; x++) {
        const inside = x >= rect.x && x < rect.x + rect.width && y >= rect.y && y < rect.y + rect.height;
        expect(covers(bands, x, y)).toBe(inside ? 0 : 1);
      }
    }
  });

  it('leaves out empty bands and clips a rectangle reaching past the frame', () => {
    expect(bandsAround({ x: 0, y: 0, width: 40, height: 30 }, { width: 40, height: 30 })).toEqual([]);
    const bands = bandsAround({ x: -5, y: 20, width: 100, height: 50 }, { width: 40, height: 30 });
    expect(bands).toEqual([{ x: 0, y: 0, width: 40, height: 20 }]);
  });
});
