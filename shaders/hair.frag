// Strand fragments: Kajiya-Kay shading with two specular lobes, or (with
// HAIR_MARSCHNER) Marschner's R/TT/TRT lobes; per-strand colour and highlight
// variation; the ribbon's pixel coverage is its alpha
// (blended, so a hundred faint sub-pixel strands add up to a soft mass).
precision highp float;
precision highp int;

#include <hair_kajiya_kay>
#include <hair_marschner>

uniform vec3 uLightDirection;   // unit, toward the light
uniform vec3 uLightColour;
uniform vec3 uAmbient;
uniform float uCoverageScale;   // > 1 while a subset of the strands stands in for all

in vec3 vTangent;
in vec3 vToEye;
in vec3 vColour;
in vec2 vCoverageLight;
flat in float vVariation;

layout(location = 0) out vec4 fragColour;

void main() {
  vec3 T = normalize(vTangent);
  vec3 E = normalize(vToEye);
  vec3 colour = vColour;
  float r2 = vVariation;
#ifdef HAIR_MARSCHNER
  // Cuticle tilt varies a little from strand to strand, as the highlight shift does below.
  vec3 lit = marschner(T, uLightDirection, E, colour, MARSCHNER_ROUGHNESS, (r2 - 0.5) * 0.02);
#else
  vec3 lit = kajiya_kay(T, uLightDirection, E, colour, (r2 - 0.5) * 0.12, r2);
#endif
  float shadow = vCoverageLight.y;
  // Ambient light is dimmed a little by the hair around a strand too (deep hair is dark).
  float occlusion = mix(0.55, 1.0, shadow);
  fragColour = vec4(uAmbient * colour * occlusion + uLightColour * lit * shadow, min(1.0, vCoverageLight.x * uCoverageScale));
}
