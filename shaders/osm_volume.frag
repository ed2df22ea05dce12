// One opacity layer of the 16, copied out of the four MRT targets (four
// layers a target, one a channel) into its slice of the opacity volume, so
// that a lookup is one trilinear sample (hair_shadow.glsl) instead of four.
precision highp float;

uniform highp sampler2D uGroup;
uniform int uChannel;

out float opacity;

void main() {
  opacity = texelFetch(uGroup, ivec2(gl_FragCoord.xy), 0)[uChannel];
}
