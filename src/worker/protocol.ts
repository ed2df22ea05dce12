import type { HeadMesh } from '../geometry/head/HeadMesh';
import type { HairParams, Wisp, WispId } from '../model/HairStyle';
import type { DensityEdit, RootSettings, WispPart } from '../model/HairGenerator';

/** Messages to the hair service (the worker, or its main-thread stand-in). */
export type HairRequest =
  | { readonly type: 'head'; readonly head: HeadMesh }
  /** Everything the roots depend on: sent first, after a crash, and when the seed or density scale changes. */
  | { readonly type: 'roots'; readonly settings: RootSettings }
  /** A density-map edit: the triangles whose density changed, with their new values (only their roots change). */
  | { readonly type: 'density'; readonly edit: DensityEdit }
  | {
      readonly type: 'generate';
      readonly requestId: number;
      readonly hair: Pick<HairParams, 'pointsPerStrand' | 'seed'>;
      readonly wisps: readonly Wisp[];
      /** 'preview': grow only the wisps' preview strands (a stroke under way draws no others). */
      readonly part: WispPart;
    };

/** Messages back. Positions are transferred, not copied. */
export type HairReply =
  | {
      readonly type: 'wisp';
      readonly requestId: number;
      readonly wispId: WispId;
      readonly positions: Float32Array;
      readonly strandCount: number;
      readonly pointsPerStrand: number;
      /** The wisp's preview strands lead its strands: this many of them. */
      readonly previewCount: number;
      /** 'preview': the positions are those leading strands only. */
      readonly part: WispPart;
    }
  | { readonly type: 'done'; readonly requestId: number; readonly milliseconds: number }
  | { readonly type: 'error'; readonly requestId: number; readonly message: string };
