// The frame's last step: a highlight roll-off (identity below 0.8, so dark
// hair and background keep their values) and sRGB encoding of the linear
// scene, through a reconstruction filter:
// OUTPUT_KERNEL 0 one tap; 1 box 3x3 and 2 Gaussian 3x3 (the paper's post
// filters); 3 a 2x2 box and 4 a 4x4 Gaussian over a twice-as-large frame
// (supersampling, plain and with the paper's Gaussian); 5 FXAA in the form of
// Lottes' FXAA 3.11 "console" variant: no edge search, one blend along the
// edge's direction, so its cost is a fixed nine taps a pixel (FXAA reads
// the frame at the canvas's own pixels: it runs on frames of the canvas size).
// OUTPUT_ALPHA (exports with a transparent background, kernels 0 and 3
// only): the scene was cleared to (0,0,0,0) and hair blended over it, so its
// colour is premultiplied by coverage and its alpha is the coverage. Taps
// are tone-mapped as colours (un-premultiplied), averaged premultiplied,
// then un-premultiplied for sRGB encoding, with alpha written out.
precision highp float;

uniform highp sampler2D uScene;
uniform vec2 uSourceTexel;   // 1 / source size

in vec2 vUv;
layout(location = 0) out vec4 fragColour;

vec3 neutral(vec3 c) {
  // Above the knee, values approach 1 smoothly instead of clipping.
  const float knee = 0.8;
  vec3 over = max(c - knee, 0.0);
  return min(c, vec3(knee)) + (1.0 - knee) * (1.0 - exp(-over / (1.0 - knee)));
}

vec3 encode(vec3 linear) {
  vec3 c = clamp(linear, 0.0, 1.0);
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}

vec3 tap(vec2 offset) {
  return neutral(texture(uScene, vUv + offset * uSourceTexel).rgb);
}

#if OUTPUT_KERNEL == 5
// Perceptual luma (sqrt approximates the sRGB curve) of a linear colour.
float luma(vec3 c) {
  return sqrt(dot(min(c, vec3(1.0)), vec3(0.299, 0.587, 0.114)));
}

vec3 raw(vec2 offset) {
  return texture(uScene, vUv + offset * uSourceTexel).rgb;
}

// Works on the linear frame and tone-maps once at the end: the roll-off is
// the identity below its knee, where nearly all hair lies, and one exp a
// pixel instead of nine is most of the filter's cost in software.
vec3 fxaa() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  // Neighbours clamped to the frame, as the filtered taps are by the sampler.
  ivec2 lo2 = max(p - 1, ivec2(0));
  ivec2 hi2 = min(p + 1, textureSize(uScene, 0) - 1);
  vec3 m = texelFetch(uScene, p, 0).rgb;
  float lm = luma(m);
  float nw = luma(texelFetch(uScene, ivec2(lo2.x, hi2.y), 0).rgb);
  float ne = luma(texelFetch(uScene, hi2, 0).rgb);
  float sw = luma(texelFetch(uScene, lo2, 0).rgb);
  float se = luma(texelFetch(uScene, ivec2(hi2.x, lo2.y), 0).rgb);
  float lo = min(lm, min(min(nw, ne), min(sw, se)));
  float hi = max(lm, max(max(nw, ne), max(sw, se)));
  // Flat neighbourhoods (most of the frame, inside and out) keep their pixel.
  if (hi - lo < max(1.0 / 24.0, hi * 0.125)) return neutral(m);
  // The edge runs across the luma gradient.
  vec2 dir = vec2(-((nw + ne) - (sw + se)), (nw + sw) - (ne + se));
  float reduce = max((nw + ne + sw + se) * (0.25 / 8.0), 1.0 / 128.0);
  dir = clamp(dir / (min(abs(dir.x), abs(dir.y)) + reduce), vec2(-8.0), vec2(8.0));
  vec3 a = 0.5 * (raw(dir * (1.0 / 3.0 - 0.5)) + raw(dir * (2.0 / 3.0 - 0.5)));
  vec3 b = 0.5 * a + 0.25 * (raw(dir * -0.5) + raw(dir * 0.5));
  float lb = luma(b);
  // The wider blend crossed another edge: keep the narrow one.
  return neutral(lb < lo || lb > hi ? a : b);
}
#endif

#ifdef OUTPUT_ALPHA
vec4 tapPremultiplied(vec2 offset) {
  vec4 s = texture(uScene, vUv + offset * uSourceTexel);
  return vec4(neutral(s.rgb / max(s.a, 1e-4)) * s.a, s.a);
}

void main() {
#if OUTPUT_KERNEL == 0
  vec4 c = tapPremultiplied(vec2(0.0));
#elif OUTPUT_KERNEL == 3
  vec4 c = (tapPremultiplied(vec2(-0.5, -0.5)) + tapPremultiplied(vec2(0.5, -0.5)) + tapPremultiplied(vec2(-0.5, 0.5)) + tapPremultiplied(vec2(0.5, 0.5))) * 0.25;
#else
#error OUTPUT_ALPHA has the one-tap and 2x2 kernels only
#endif
  float a = clamp(c.a, 0.0, 1.0);
  fragColour = a > 0.0 ? vec4(encode(c.rgb / a), a) : vec4(0.0);
}
#else
// The linear kernels filter the linear frame and tone-map once: the roll-off
// is the identity below its knee, where nearly all hair lies, and with the
// filtering in linear light the sampler's bilinear taps do most of the work
// (a 3x3 binomial is four of them, the 4x4 one four, a 2x2 box one).
vec3 linearTap(vec2 offset) {
  return texture(uScene, vUv + offset * uSourceTexel).rgb;
}

void main() {
#if OUTPUT_KERNEL == 0
  vec3 c = tap(vec2(0.0));
#elif OUTPUT_KERNEL == 1
  vec3 c = vec3(0.0);
  for (int y = -1; y <= 1; y++)
    for (int x = -1; x <= 1; x++) c += linearTap(vec2(x, y));
  c = neutral(c / 9.0);
#elif OUTPUT_KERNEL == 2
  // (1 2 1) x (1 2 1) / 16: each tap halfway between two texels averages them.
  vec3 c = neutral(0.25 * (linearTap(vec2(-0.5, -0.5)) + linearTap(vec2(0.5, -0.5)) + linearTap(vec2(-0.5, 0.5)) + linearTap(vec2(0.5, 0.5))));
#elif OUTPUT_KERNEL == 5
  vec3 c = fxaa();
#elif OUTPUT_KERNEL == 3
  // vUv is the centre of a 2x2 block of the large frame: one bilinear tap is its mean.
  vec3 c = neutral(linearTap(vec2(0.0)));
#else
  // 4x4 binomial (1 3 3 1) around the block (texels at ±0.5 and ±1.5): per
  // axis, 1 3 and 3 1 are each one tap at ±0.75, three quarters of the way to
  // the inner texel.
  vec3 c = neutral(0.25 * (linearTap(vec2(-0.75, -0.75)) + linearTap(vec2(0.75, -0.75)) + linearTap(vec2(-0.75, 0.75)) + linearTap(vec2(0.75, 0.75))));
#endif
  fragColour = vec4(encode(c), 1.0);
}
#endif
