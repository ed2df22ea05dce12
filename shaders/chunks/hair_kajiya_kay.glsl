// hair_kajiya_kay: Kajiya & Kay (1989) hair shading, per fragment, with the two
// shifted specular lobes of Scheuermann (2004) and TressFX.
// use: kajiya_kay(T, L, E, colour, shift, jitter) -> vec3 (diffuse + specular, unshadowed, no ambient)
//   T unit tangent, L unit to light, E unit to eye; the ribbon's normal N is
//   E's part across T (what a camera-facing ribbon faces)
// options: KK_P1, KK_P2 (lobe exponents)
//
// Worked in scalars: with N = (E - (T.E) T) / sin(T, E), a tangent tilted
// along N by s, t = (T + s N) / sqrt(1 + s^2), has
//   t.L = (T.L + s N.L) / sqrt(1 + s^2),  N.L = (L.E - (T.L)(T.E)) / sin(T, E)
//   t.E = (T.E + s sin(T, E)) / sqrt(1 + s^2)
// so both lobes need three dot products and no vector normalised per lobe.
#ifndef KAJIYA_KAY
#define KAJIYA_KAY

#ifndef KK_P1
#define KK_P1 80.0
#endif
#ifndef KK_P2
#define KK_P2 24.0
#endif

// The specular term for a tangent whose cosines with L and E are tl and te.
float kk_specular(float tl, float te, float exponent) {
  float sinTL = sqrt(max(0.0, 1.0 - tl * tl));
  float sinTE = sqrt(max(0.0, 1.0 - te * te));
  return pow(max(0.0, sinTL * sinTE - tl * te), exponent);
}

// The lobe with the tangent tilted by `shift` along the ribbon's normal.
float kk_lobe(float tl, float te, float nl, float ne, float shift, float exponent) {
  float scale = inversesqrt(1.0 + shift * shift);
  return kk_specular((tl + shift * nl) * scale, (te + shift * ne) * scale, exponent);
}

vec3 kajiya_kay(vec3 T, vec3 L, vec3 E, vec3 colour, float shift, float jitter) {
  float tl = dot(T, L);
  float te = dot(T, E);
  // Seen along the strand there is no normal; any will do (the lobes are then dark).
  float ne = max(sqrt(max(0.0, 1.0 - te * te)), 1e-4);
  float nl = (dot(L, E) - tl * te) / ne;
  float diffuse = sqrt(max(0.0, 1.0 - tl * tl));
  // Primary lobe: white, shifted toward the root; secondary: hair-coloured,
  // wider, shifted toward the tip, sparkling with a per-strand jitter.
  float primary = kk_lobe(tl, te, nl, ne, shift - 0.05, KK_P1) * 0.12;
  float secondary = kk_lobe(tl, te, nl, ne, shift + 0.1, KK_P2) * 0.25 * (0.6 + 0.8 * jitter);
  return colour * diffuse * 0.75 + vec3(primary) + colour * secondary;
}

#endif
