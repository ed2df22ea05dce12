/** The sides a PNG export may have, pixels (what the Export dialog accepts and the renderer draws). */
export const EXPORT_MIN_SIDE = 16;
export const EXPORT_MAX_SIDE = 4096;

export type PngBackground = 'transparent' | 'solid';

/** A PNG export as asked for: the picture's size in pixels (16…4096 a side) and its background. */
export interface PngExportRequest {
  readonly width: number;
  readonly height: number;
  /** 'transparent': alpha is the coverage of head and hair; 'solid': the studio's background, opaque. */
  readonly background: PngBackground;
}
