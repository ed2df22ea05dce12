import { describe, expect, it } from 'vitest';
import { gpuMemoryText, selectionSummary } from '../../src/app/statusText';
import { EditorState } from '../../src/editor/EditorState';
import type { WispId } from '../../src/model/HairStyle';

describe('the hair GPU memory shown in the Render panel', () => {
  it('gives bytes per point drawn when the buffers are mostly in use', () => {
    expect(gpuMemoryText({ bytes: 32 * 3_000_000, points: 2_900_000, capacity: 3_000_000 })).toBe('91.6 MB for 2,900,000 points (33 B each)');
  });

  it('says what the buffers have room for when a small style follows a big one, never thousands of bytes a point', () => {
    // 271 strands of 24 points after a full head: the room is kept to grow back into.
    const text = gpuMemoryText({ bytes: 70_000_000, points: 271 * 24, capacity: 2_097_152 });
    expect(text).toBe('66.8 MB: room for 2,097,152 points (33 B each), 6,504 drawn');
    expect(text).not.toMatch(/\d{4,} B/);
  });

  it('nothing held: only the size', () => {
    expect(gpuMemoryText({ bytes: 0, points: 0, capacity: 0 })).toBe('0.0 MB');
  });
});

describe('the status line\'s selection', () => {
  it('says the wisps are selected, so their count is not read as the style\'s', () => {
    const state = new EditorState();
    state.selectWisps(['w1', 'w2', 'w3'] as WispId[]);
    expect(selectionSummary(state)).toBe('Style tool · 3 wisps selected');
    state.selectWisps(['w7'] as WispId[]);
    expect(selectionSummary(state)).toBe('Style tool · wisp w7 selected');
  });
});
