/** Named camera placements around the head (metres, relative to the orbit target). */
export type CameraViewName = 'front' | 'side' | 'back' | 'top';

export const CAMERA_VIEWS: Readonly<Record<CameraViewName, readonly [number, number, number]>> = {
  front: [0, 0.05, 0.62],
  side: [0.62, 0.05, 0],
  back: [0, 0.08, -0.62],
  top: [0, 0.62, 0.06],
};

/** Where the orbit camera looks: the middle of the head, a little above the ears. */
export const ORBIT_TARGET: readonly [number, number, number] = [0, 0.0, 0];
