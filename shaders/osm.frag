// Opacity shadow maps (Kim & Neumann 2001): a fragment adds its opacity to
// every layer at or behind its depth, additively blended. Sixteen layers:
// four RGBA targets at once with multiple render targets (OSM_MRT), or one
// group of four per pass (the paper's other algorithm, for comparison).
// OSM_DEEP places the layers after the nearest hair per texel (Yuksel &
// Keyser's deep opacity maps) instead of across the whole hair volume.
precision highp float;
precision highp int;

uniform float uStrandOpacity;   // opacity of one fully covering strand
uniform vec2 uLayers;           // first layer depth, layer spacing (normalised light depth)
#ifdef OSM_DEEP
uniform highp sampler2D uNearest;  // nearest hair depth per texel
#endif
#ifndef OSM_MRT
uniform float uGroup;           // which four layers this pass writes
#endif

in float vDepth;
in float vCoverage;

#ifdef OSM_MRT
layout(location = 0) out vec4 layers0;
layout(location = 1) out vec4 layers1;
layout(location = 2) out vec4 layers2;
layout(location = 3) out vec4 layers3;
#else
layout(location = 0) out vec4 layers;
#endif

void main() {
  float first = uLayers.x;
#ifdef OSM_DEEP
  first = texelFetch(uNearest, ivec2(gl_FragCoord.xy), 0).r;
#endif
  // This fragment's position in layer units; layer i holds what lies in front of it.
  float s = (vDepth - first) / uLayers.y;
  float a = uStrandOpacity * vCoverage;
  vec4 index = vec4(0.0, 1.0, 2.0, 3.0);
#ifdef OSM_MRT
  layers0 = a * step(s, index);
  layers1 = a * step(s, index + 4.0);
  layers2 = a * step(s, index + 8.0);
  layers3 = a * step(s, index + 12.0);
#else
  layers = a * step(s, index + 4.0 * uGroup);
#endif
}
