import { HalfFloatType, UnsignedByteType, type TextureDataType, type WebGLRenderer } from 'three';

/**
 * Whether this WebGL2 can draw into half-float colour targets. WebGL2 only
 * samples them by itself; drawing into them takes EXT_color_buffer_float or
 * EXT_color_buffer_half_float (asking for one turns it on), and some
 * devices have neither. Without them a half-float target is incomplete and
 * everything drawn into it is lost.
 */
export function drawsIntoHalfFloat(renderer: WebGLRenderer): boolean {
  return renderer.extensions.has('EXT_color_buffer_float') || renderer.extensions.has('EXT_color_buffer_half_float');
}

/**
 * The texel type of the frame's colour targets: half float, for linear
 * light with headroom, where the GPU can draw into it; else 8 bits a
 * channel (the same picture, a little coarser in the darks).
 */
export function frameTargetType(renderer: WebGLRenderer): TextureDataType {
  return drawsIntoHalfFloat(renderer) ? HalfFloatType : UnsignedByteType;
}

/** Why the hair casts no shadow where the GPU cannot draw into half-float targets (the opacity layers add up past 1). */
export const NO_FLOAT_TARGETS = 'Self-shadowing is off: this browser’s WebGL cannot draw into floating-point targets, which the opacity maps add up in.';
