// hair_shadow: light reaching a point through the hair and past the head.
// The hair's opacity from the 16 opacity-shadow-map layers by the paper's
// branch-free formula (1):  Ω(z) = Σ Ω_i · max(0, 1 − |z − z_i| / dz),
// transmittance exp(−κ Ω); the head's own shadow from its depth map. The
// layers are the slices of one 3D texture (OpacityVolume), so the sum is
// its trilinear filtering: the hat weights are linear interpolation between
// the two slices either side of z, and one sample does what took four.
// use: hair_shadow(world) -> 0 (dark) … 1 (lit)
// options: HAIR_SHADOWS (else 1), OSM_DEEP, HEAD_SHADOW_SHARP (one bilinear
//   comparison for the head's shadow instead of four: for strand points, which
//   are many and thin, where the skin wants a soft edge)
#ifndef HAIR_SHADOW
#define HAIR_SHADOW

#ifdef HAIR_SHADOWS
uniform highp sampler3D uOsmVolume;
uniform highp sampler2D uHeadDepth;  // the head seen from the light
uniform mat4 uLightViewProjection;
uniform vec2 uLayers;                 // first layer depth, spacing (normalised light depth)
uniform float uKappa;                 // opacity → optical depth
uniform vec2 uShadowMapSize;
#ifdef OSM_DEEP
uniform highp sampler2D uNearest;
#endif

float hair_opacity(vec2 uv, float depth) {
  float first = uLayers.x;
#ifdef OSM_DEEP
  first = texture(uNearest, uv).r;
#endif
  float s = clamp((depth - first) / uLayers.y, 0.0, 15.0);
  // Slice i's centre is at (i + 0.5) / 16.
  return texture(uOsmVolume, vec3(uv, (s + 0.5) / 16.0)).r;
}

// Bilinear 2x2 comparisons against the head's depth.
float head_lit_at(vec2 uv, float depth) {
  vec2 texel = 1.0 / uShadowMapSize;
  vec2 f = fract(uv * uShadowMapSize - 0.5);
  vec2 base = (floor(uv * uShadowMapSize - 0.5) + 0.5) * texel;
  float bias = 0.004;
  float a = step(depth - bias, texture(uHeadDepth, base).r);
  float b = step(depth - bias, texture(uHeadDepth, base + vec2(texel.x, 0.0)).r);
  float c = step(depth - bias, texture(uHeadDepth, base + vec2(0.0, texel.y)).r);
  float d = step(depth - bias, texture(uHeadDepth, base + texel).r);
  return mix(mix(a, b, f.x), mix(c, d, f.x), f.y);
}

// Four of those a texel and a half apart: a soft-edged head shadow.
float head_lit(vec2 uv, float depth) {
#ifdef HEAD_SHADOW_SHARP
  return head_lit_at(uv, depth);
#endif
  vec2 o = 1.5 / uShadowMapSize;
  return 0.25 * (head_lit_at(uv + vec2(-o.x, -o.y), depth) + head_lit_at(uv + vec2(o.x, -o.y), depth)
               + head_lit_at(uv + vec2(-o.x, o.y), depth) + head_lit_at(uv + vec2(o.x, o.y), depth));
}

float hair_shadow(vec3 world) {
  vec4 clip = uLightViewProjection * vec4(world, 1.0);
  vec3 ndc = clip.xyz / clip.w;
  vec2 uv = ndc.xy * 0.5 + 0.5;
  if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) return 1.0;
  float depth = ndc.z * 0.5 + 0.5;
  return exp(-uKappa * hair_opacity(uv, depth)) * head_lit(uv, depth);
}
#else
float hair_shadow(vec3 world) {
  return 1.0;
}
#endif

#endif
