import { PNG } from 'pngjs';

/**
 * Comparing Firefox's picture of the view with Chromium's. The two browsers
 * rasterise on different software renderers (llvmpipe, SwiftShader), so
 * single pixels along strand edges may differ; what must agree is the
 * picture a person sees: where the hair is, its colour, its shading, the
 * head and the background. So pictures are compared in 8×8 blocks (each
 * block's mean colour), plus a luminance histogram over every pixel.
 */

export const BLOCK = 8;

/** Block means: a (width/BLOCK × height/BLOCK) picture of RGB floats, 0–255. */
export interface Blocks {
  readonly width: number;
  readonly height: number;
  readonly rgb: Float64Array;
}

export function decode(bytes: Uint8Array): PNG {
  return PNG.sync.read(Buffer.from(bytes));
}

export function blocks(png: PNG): Blocks {
  const width = Math.floor(png.width / BLOCK);
  const height = Math.floor(png.height / BLOCK);
  const rgb = new Float64Array(width * height * 3);
  for (let by = 0; by < height; by++) {
    for (let bx = 0; bx < width; bx++) {
      const o = (by * width + bx) * 3;
      for (let y = by * BLOCK; y < (by + 1) * BLOCK; y++) {
        for (let x = bx * BLOCK; x < (bx + 1) * BLOCK; x++) {
          const p = (y * png.width + x) * 4;
          for (let k = 0; k < 3; k++) rgb[o + k]! += png.data[p + k]!;
        }
      }
      for (let k = 0; k < 3; k++) rgb[o + k]! /= BLOCK * BLOCK;
    }
  }
  return { width, height, rgb };
}

/** The largest channel difference of block i between two block pictures. */
function blockDelta(a: Blocks, b: Blocks, i: number): number {
  return Math.max(Math.abs(a.rgb[i * 3]! - b.rgb[i * 3]!), Math.abs(a.rgb[i * 3 + 1]! - b.rgb[i * 3 + 1]!), Math.abs(a.rgb[i * 3 + 2]! - b.rgb[i * 3 + 2]!));
}

/** Blocks where the hair is: where the picture with hair differs from the bald head's by more than `threshold`. */
export function hairMask(withHair: Blocks, bald: Blocks, threshold = 12): boolean[] {
  return Array.from({ length: withHair.width * withHair.height }, (_, i) => blockDelta(withHair, bald, i) > threshold);
}

/** Mean colour over the masked blocks. */
export function meanOver(b: Blocks, mask: readonly boolean[]): [number, number, number] {
  const sum = [0, 0, 0];
  let n = 0;
  mask.forEach((on, i) => {
    if (!on) return;
    for (let k = 0; k < 3; k++) sum[k]! += b.rgb[i * 3 + k]!;
    n++;
  });
  return [sum[0]! / n, sum[1]! / n, sum[2]! / n];
}

const luma = (r: number, g: number, b: number): number => 0.2126 * r + 0.7152 * g + 0.0722 * b;

/** Standard deviation of block luminance over the masked blocks: the hair's shading (light, shadow, highlights). */
export function shadingOver(b: Blocks, mask: readonly boolean[]): number {
  const values: number[] = [];
  mask.forEach((on, i) => {
    if (on) values.push(luma(b.rgb[i * 3]!, b.rgb[i * 3 + 1]!, b.rgb[i * 3 + 2]!));
  });
  const mean = values.reduce((s, v) => s + v, 0) / values.length;
  return Math.sqrt(values.reduce((s, v) => s + (v - mean) ** 2, 0) / values.length);
}

/** Luminance histogram of every pixel, 32 bins, normalised to sum 1. */
export function histogram(png: PNG, bins = 32): number[] {
  const h = new Array<number>(bins).fill(0);
  for (let i = 0; i < png.data.length; i += 4) {
    const l = luma(png.data[i]!, png.data[i + 1]!, png.data[i + 2]!);
    h[Math.min(bins - 1, Math.floor((l / 256) * bins))]!++;
  }
  const n = png.width * png.height;
  return h.map((v) => v / n);
}

/** Total variation distance of two normalised histograms: 0 the same, 1 nothing in common. */
export function histogramDistance(a: readonly number[], b: readonly number[]): number {
  return a.reduce((s, v, i) => s + Math.abs(v - b[i]!), 0) / 2;
}

export interface Comparison {
  /** Share of the view's blocks that hold hair (in the reference). */
  hairCoverage: number;
  /** Mean colour over the hair, reference and candidate. */
  hairMean: { reference: [number, number, number]; candidate: [number, number, number] };
  /** Largest channel difference of the two hair means, 0–255. */
  hairMeanDelta: number;
  /** Candidate's hair shading over the reference's (1: the same contrast). */
  shadingRatio: number;
  /** Mean over all blocks of the largest channel difference, 0–255. */
  meanBlockDelta: number;
  /** Share of blocks whose largest channel difference exceeds BLOCK_OUTLIER. */
  outlierBlocks: number;
  /** Total variation distance of the two luminance histograms, 0–1. */
  histogram: number;
}

/** A block this far off (0–255, in its worst channel) is a visibly different patch of the picture. */
export const BLOCK_OUTLIER = 24;

/** Whole-view differences of two pictures of the same size: block means and luminance histograms. */
export function differences(reference: PNG, candidate: PNG): Pick<Comparison, 'meanBlockDelta' | 'outlierBlocks' | 'histogram'> {
  if (reference.width !== candidate.width || reference.height !== candidate.height) {
    throw new Error(`pictures of different sizes: ${reference.width}x${reference.height} and ${candidate.width}x${candidate.height}`);
  }
  const ref = blocks(reference);
  const cand = blocks(candidate);
  const n = ref.width * ref.height;
  let sum = 0;
  let outliers = 0;
  for (let i = 0; i < n; i++) {
    const d = blockDelta(ref, cand, i);
    sum += d;
    if (d > BLOCK_OUTLIER) outliers++;
  }
  return { meanBlockDelta: sum / n, outlierBlocks: outliers / n, histogram: histogramDistance(histogram(reference), histogram(candidate)) };
}

/** How far `candidate` is from `reference`, over the hair (found against the reference's bald head) and over the whole view. */
export function compare(reference: PNG, referenceBald: PNG, candidate: PNG): Comparison {
  const ref = blocks(reference);
  const cand = blocks(candidate);
  const mask = hairMask(ref, blocks(referenceBald));
  const refMean = meanOver(ref, mask);
  const candMean = meanOver(cand, mask);
  return {
    hairCoverage: mask.filter(Boolean).length / mask.length,
    hairMean: { reference: refMean, candidate: candMean },
    hairMeanDelta: Math.max(...refMean.map((v, k) => Math.abs(v - candMean[k]!))),
    shadingRatio: shadingOver(cand, mask) / shadingOver(ref, mask),
    ...differences(reference, candidate),
  };
}

/**
 * The bound Firefox's picture must keep to Chromium's. Measured here
 * (Firefox ESR 153 on llvmpipe against Chromium 156 on SwiftShader, the
 * default style at a quarter of its density, 400×400): hair means 0.17 of
 * 255 apart, shading ratio 0.997, mean block difference 0.06, no outlier
 * block, histogram distance 0.0013; the bald heads alone 0.02 and 0.0004.
 * The two software rasterisers agree almost to the pixel, so each limit
 * below is 40 or more times what was measured: room for other Mesa and
 * SwiftShader releases, and for strand edges falling on other pixels.
 * Broken pictures (brokenVariants, checked in every run) land far outside:
 *  - black, or the background alone: every check fails;
 *  - no hair (the bald head): hair mean off by 37, shading ratio 1.4,
 *    mean block difference 7.5, 12% outlier blocks, histogram 0.13;
 *  - flat hair (one colour, no shading): the mean stays, but the shading
 *    ratio is 0, mean block difference 6.7, 11% outliers, histogram 0.16;
 *  - dim hair (half as bright, a lost key light): mean off by 40, shading
 *    ratio 0.5, mean block difference 6.6, 12% outliers, histogram 0.075.
 * (For scale: the same style at half that density, visibly thinner hair,
 * moves the hair mean by 11 and makes 2.6% of blocks outliers.)
 */
export const BOUND = {
  hairMeanDelta: 10,
  shadingRatio: [0.8, 1.25] as const,
  meanBlockDelta: 4,
  outlierBlocks: 0.02,
  histogram: 0.05,
  /** The reference itself must show hair over at least this share of the view, or the comparison means little. */
  minHairCoverage: 0.05,
};

/** Why a comparison falls outside BOUND; empty when it matches. */
export function mismatches(c: Comparison): string[] {
  const out: string[] = [];
  const f = (v: number): string => v.toFixed(3);
  if (c.hairCoverage < BOUND.minHairCoverage) out.push(`the reference shows hair over only ${f(c.hairCoverage)} of the view`);
  if (!(c.hairMeanDelta <= BOUND.hairMeanDelta)) out.push(`hair mean colour off by ${f(c.hairMeanDelta)} > ${BOUND.hairMeanDelta}`);
  if (!(c.shadingRatio >= BOUND.shadingRatio[0] && c.shadingRatio <= BOUND.shadingRatio[1])) out.push(`hair shading ratio ${f(c.shadingRatio)} outside ${BOUND.shadingRatio.join('–')}`);
  return [...out, ...viewMismatches(c)];
}

/** Why whole-view differences fall outside BOUND; empty when they match. */
export function viewMismatches(c: Pick<Comparison, 'meanBlockDelta' | 'outlierBlocks' | 'histogram'>): string[] {
  const out: string[] = [];
  const f = (v: number): string => v.toFixed(3);
  if (!(c.meanBlockDelta <= BOUND.meanBlockDelta)) out.push(`mean block difference ${f(c.meanBlockDelta)} > ${BOUND.meanBlockDelta}`);
  if (!(c.outlierBlocks <= BOUND.outlierBlocks)) out.push(`${f(c.outlierBlocks)} of blocks off by more than ${BLOCK_OUTLIER} > ${BOUND.outlierBlocks}`);
  if (!(c.histogram <= BOUND.histogram)) out.push(`histogram distance ${f(c.histogram)} > ${BOUND.histogram}`);
  return out;
}

/** Broken renders made from a good one, to show that the bound rejects them. */
export function brokenVariants(good: PNG, bald: PNG, reference: PNG, referenceBald: PNG): Record<string, PNG> {
  const copy = (): PNG => {
    const p = new PNG({ width: good.width, height: good.height });
    good.data.copy(p.data);
    return p;
  };
  const black = copy();
  for (let i = 0; i < black.data.length; i += 4) black.data.fill(0, i, i + 3);
  const blank = copy();
  for (let i = 0; i < blank.data.length; i += 4) for (let k = 0; k < 3; k++) blank.data[i + k] = good.data[k]!; // the corner's (background) colour
  // Flat hair: every hair block filled with the hair's mean colour.
  const ref = blocks(reference);
  const mask = hairMask(ref, blocks(referenceBald));
  const mean = meanOver(blocks(good), mask);
  /** Calls `paint` with the offset of every pixel in a hair block. */
  const eachHairPixel = (paint: (o: number) => void): void =>
    mask.forEach((on, i) => {
      if (!on) return;
      const bx = i % ref.width;
      const by = Math.floor(i / ref.width);
      for (let y = by * BLOCK; y < (by + 1) * BLOCK; y++) for (let x = bx * BLOCK; x < (bx + 1) * BLOCK; x++) paint((y * good.width + x) * 4);
    });
  const flat = copy();
  eachHairPixel((o) => {
    for (let k = 0; k < 3; k++) flat.data[o + k] = Math.round(mean[k]!);
  });
  // Dim hair: the hair's pixels at half their brightness (the key light lost, say).
  const dim = copy();
  eachHairPixel((o) => {
    for (let k = 0; k < 3; k++) dim.data[o + k] = Math.round(good.data[o + k]! / 2);
  });
  return { black, blank, 'no hair (bald head)': bald, 'flat hair (no shading)': flat, 'dim hair (half as bright)': dim };
}
