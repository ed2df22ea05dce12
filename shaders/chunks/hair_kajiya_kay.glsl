// hair_kajiya_kay: Kajiya & Kay (1989) hair shading, per fragment, with the two
// shifted specular lobes of Scheuermann (2004) and TressFX.
// use: kajiya_kay(T, N, L, E, colour, shift, jitter) -> vec3 (diffuse + specular, unshadowed, no ambient)
//   T unit tangent, N unit ribbon normal (toward the eye), L unit to light, E unit to eye
// options: KK_P1, KK_P2 (lobe exponents)
#ifndef KAJIYA_KAY
#define KAJIYA_KAY

#ifndef KK_P1
#define KK_P1 80.0
#endif
#ifndef KK_P2
#define KK_P2 24.0
#endif

// The specular term with the tangent tilted along the normal by `shift`.
float kk_specular(vec3 T, vec3 N, vec3 L, vec3 E, float shift, float exponent) {
  vec3 t = normalize(T + shift * N);
  float tl = dot(t, L);
  float te = dot(t, E);
  float sinTL = sqrt(max(0.0, 1.0 - tl * tl));
  float sinTE = sqrt(max(0.0, 1.0 - te * te));
  return pow(max(0.0, sinTL * sinTE - tl * te), exponent);
}

vec3 kajiya_kay(vec3 T, vec3 N, vec3 L, vec3 E, vec3 colour, float shift, float jitter) {
  float tl = dot(T, L);
  float diffuse = sqrt(max(0.0, 1.0 - tl * tl));
  // Primary lobe: white, shifted toward the root; secondary: hair-coloured,
  // wider, shifted toward the tip, sparkling with a per-strand jitter.
  float primary = kk_specular(T, N, L, E, shift - 0.05, KK_P1) * 0.12;
  float secondary = kk_specular(T, N, L, E, shift + 0.1, KK_P2) * 0.25 * (0.6 + 0.8 * jitter);
  return colour * diffuse * 0.75 + vec3(primary) + colour * secondary;
}

#endif
