import type { WebGLRenderer } from 'three';
import { describe, expect, it } from 'vitest';
import { profileAt, type Profile } from '../../src/model/modifiers';
import { DEFAULT_TAPER_ROW, TAPER_KNOTS, TaperTable } from '../../src/render/hair/TaperTable';

/** Counts what the table sends; nothing is drawn. */
function fakeRenderer(): WebGLRenderer & { full: number; partial: Array<{ rows: number; at: number }> } {
  const r = {
    full: 0,
    partial: [] as Array<{ rows: number; at: number }>,
    initTexture: () => r.full++,
    copyTextureToTexture: (source: { image: { height: number } }, _target: unknown, _region: unknown, at: { y: number }) => r.partial.push({ rows: source.image.height, at: at.y }),
  };
  return r as unknown as WebGLRenderer & typeof r;
}

/** The shader's evaluation of a row (hair_taper in hair_ribbon.glsl), in float64: the first value plus each segment's rise so far. */
function shaderTaper(knots: Array<[number, number]>, along: number): number {
  let w = knots[0]![1];
  for (let k = 1; k < TAPER_KNOTS; k++) {
    const [a0, v0] = knots[k - 1]!;
    const [a1, v1] = knots[k]!;
    w += Math.min(1, Math.max(0, (along - a0) / Math.max(a1 - a0, 1e-6))) * (v1 - v0);
  }
  return w;
}

const fine: Profile = [
  [0, 1],
  [1, 0.05],
];

describe('the taper table', () => {
  it('gives a wisp with a taper its own row and every other wisp the default row', () => {
    const table = new TaperTable<string>(0.35);
    expect(table.rowOf('a')).toBe(DEFAULT_TAPER_ROW);
    expect(table.set('a', fine)).toBe('row');
    expect(table.set('b', fine)).toBe('row');
    expect(table.rowOf('a')).not.toBe(DEFAULT_TAPER_ROW);
    expect(table.rowOf('b')).not.toBe(table.rowOf('a'));
    expect(table.rowOf('c')).toBe(DEFAULT_TAPER_ROW);
    // The default row holds the renderer's own taper, 1 → 0.35.
    expect(table.knots(DEFAULT_TAPER_ROW)[0]).toEqual([0, 1]);
    expect(table.knots(DEFAULT_TAPER_ROW)[4]![1]).toBeCloseTo(0.35, 6);
  });

  it('holds the knots so that the shader draws exactly profileAt, short profiles padded with their last knot', () => {
    const table = new TaperTable<string>(0.35);
    const profiles: Profile[] = [
      fine,
      [
        [0.2, 0.8],
        [0.9, 0.1],
      ],
      [
        [0, 0.3],
        [0.25, 1],
        [0.5, 0.6],
        [0.75, 0.9],
        [1, 0],
      ],
      [
        [0, 1],
        [0.5, 1],
        [0.51, 0.2],
      ],
    ];
    profiles.forEach((profile, i) => {
      table.set(`w${i}`, profile);
      const knots = table.knots(table.rowOf(`w${i}`));
      expect(knots[4]).toEqual(knots[profile.length - 1]);
      for (let j = 0; j <= 40; j++) {
        const along = j / 40;
        expect(shaderTaper(knots, along)).toBeCloseTo(profileAt(profile, along), 5);
      }
    });
  });

  it('rewrites a row in place when a profile changes, and says nothing changed when it is the same', () => {
    const table = new TaperTable<string>(0.35);
    table.set('a', fine);
    const row = table.rowOf('a');
    expect(
      table.set('a', [
        [0, 1],
        [1, 0.05],
      ]),
    ).toBe('none');
    expect(
      table.set('a', [
        [0, 1],
        [1, 1],
      ]),
    ).toBe('knots');
    expect(table.rowOf('a')).toBe(row);
  });

  it('reuses the rows of wisps that lost their taper, and grows when full', () => {
    const table = new TaperTable<string>(0.35, 4);
    for (const key of ['a', 'b', 'c']) table.set(key, fine);
    expect(table.rowCount).toBe(4);
    const rowB = table.rowOf('b');
    expect(table.set('b', null)).toBe('row');
    expect(table.set('b', null)).toBe('none');
    expect(table.rowOf('b')).toBe(DEFAULT_TAPER_ROW);
    table.set('d', fine);
    expect(table.rowOf('d')).toBe(rowB);
    table.set('e', fine);
    expect(table.rowCount).toBeGreaterThan(4);
    // Growing keeps every row's knots.
    expect(table.knots(table.rowOf('a'))[4]![1]).toBeCloseTo(0.05, 6);
    expect(table.knots(DEFAULT_TAPER_ROW)[4]![1]).toBeCloseTo(0.35, 6);
    expect(new Set(['a', 'c', 'd', 'e'].map((k) => table.rowOf(k))).size).toBe(4);
  });

  it('uploads the whole table once, then only the rows written', () => {
    const table = new TaperTable<string>(0.35);
    const renderer = fakeRenderer();
    table.upload(renderer);
    expect(renderer.full).toBe(1);
    expect(table.takeUploadedBytes()).toBe(table.bytes);
    table.set('a', fine);
    table.set('b', fine);
    table.upload(renderer);
    expect(renderer.full).toBe(1);
    expect(table.takeUploadedBytes()).toBe(2 * 48);
    table.set('a', [
      [0, 1],
      [1, 0.5],
    ]);
    table.upload(renderer);
    expect(renderer.partial.at(-1)).toEqual({ rows: 1, at: table.rowOf('a') });
    expect(table.takeUploadedBytes()).toBe(48);
    // Nothing written, nothing sent.
    table.upload(renderer);
    expect(table.takeUploadedBytes()).toBe(0);
    // After a lost context the whole table goes again.
    table.restore();
    table.upload(renderer);
    expect(renderer.full).toBe(2);
  });
});
