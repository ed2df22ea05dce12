// hair_marschner: Marschner et al. (2003) hair scattering in the closed form
// real-time engines use (Karis 2016, "Physically Based Hair Shading in
// Unreal"): three lobes, each a longitudinal Gaussian M times an azimuthal
// term N, a Fresnel term F and, for light that crosses the fibre, absorption
// A taken from the hair colour.
//   R   reflected off the cuticle: white, shifted toward the tip by -2s
//   TT  through the fibre: the glow of back-lit hair, shifted by s
//   TRT in, reflected inside, out: the coloured secondary highlight, 4s
// Plus a wrapped diffuse term standing in for multiple scattering.
// use: marschner(T, L, E, colour, roughness, shift) -> vec3 (unshadowed, no ambient)
//   T unit tangent (root to tip), L unit to light, E unit to eye,
//   colour linear base colour, roughness (longitudinal width is roughness^2),
//   shift per-strand cuticle tilt in radians
#ifndef MARSCHNER
#define MARSCHNER

#define M_ETA 1.55
#ifndef MARSCHNER_ROUGHNESS
#define MARSCHNER_ROUGHNESS 0.3
#endif

float m_gaussian(float width, float x) {
  return exp(-0.5 * x * x / (width * width)) / (2.50662827 * width);
}

float m_fresnel(float cosTheta) {
  const float f0 = ((1.0 - M_ETA) / (1.0 + M_ETA)) * ((1.0 - M_ETA) / (1.0 + M_ETA));
  float m = 1.0 - cosTheta;
  return f0 + (1.0 - f0) * m * m * m * m * m;
}

vec3 marschner(vec3 T, vec3 L, vec3 E, vec3 colour, float roughness, float shift) {
  float sinThetaL = clamp(dot(T, L), -1.0, 1.0);
  float sinThetaE = clamp(dot(T, E), -1.0, 1.0);
  float cosThetaD = cos(0.5 * abs(asin(sinThetaE) - asin(sinThetaL)));
  vec3 lp = L - sinThetaL * T;
  vec3 ep = E - sinThetaE * T;
  float cosPhi = dot(lp, ep) * inversesqrt(dot(lp, lp) * dot(ep, ep) + 1e-4);
  float cosHalfPhi = sqrt(clamp(0.5 + 0.5 * cosPhi, 0.0, 1.0));
  float cosLE = dot(L, E);
  // Bravais' index for the azimuthal path inside the fibre.
  float etaPrime = 1.19 / cosThetaD + 0.36 * cosThetaD;
  float b = roughness * roughness;
  float s = 0.035 + shift;
  float thetaH = sinThetaL + sinThetaE;

  // R
  float aR = -2.0 * s;
  float sa = sin(aR);
  float ca = cos(aR);
  float rShift = 2.0 * sa * (ca * cosHalfPhi * sqrt(max(0.0, 1.0 - sinThetaE * sinThetaE)) + sa * sinThetaE);
  float mR = m_gaussian(b * 1.41421356 * max(cosHalfPhi, 0.05), thetaH - rShift);
  float r = mR * 0.25 * cosHalfPhi * m_fresnel(sqrt(clamp(0.5 + 0.5 * cosLE, 0.0, 1.0)));

  // TT
  float mTT = m_gaussian(0.5 * b, thetaH - s);
  float a = 1.0 / etaPrime;
  float h = cosHalfPhi * (1.0 + a * (0.6 - 0.8 * cosPhi));
  float fTT = m_fresnel(cosThetaD * sqrt(clamp(1.0 - h * h, 0.0, 1.0)));
  vec3 absorbTT = pow(colour, vec3(0.5 * sqrt(max(0.0, 1.0 - h * h * a * a)) / cosThetaD));
  vec3 tt = mTT * exp(-3.65 * cosPhi - 3.98) * (1.0 - fTT) * (1.0 - fTT) * absorbTT;

  // TRT
  float mTRT = m_gaussian(2.0 * b, thetaH - 4.0 * s);
  float fTRT = m_fresnel(cosThetaD * 0.5);
  vec3 absorbTRT = pow(colour, vec3(0.8 / cosThetaD));
  vec3 trt = mTRT * exp(17.0 * cosPhi - 16.78) * (1.0 - fTRT) * (1.0 - fTRT) * fTRT * absorbTRT;

  // Multiple scattering, approximated as diffuse wrapped about the normal
  // facing the eye (Karis), scaled to the Kajiya-Kay diffuse's strength so the
  // two models light a head alike and differ in their highlights.
  vec3 n = normalize(ep + 1e-5 * E);
  float wrapped = clamp((dot(n, L) + 1.0) / 4.0, 0.0, 0.5);
  vec3 diffuse = colour * wrapped * 1.5;

  return vec3(r) + tt + trt + diffuse;
}

#endif
