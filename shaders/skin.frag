// Skin: wrapped diffuse from the key light (through the hair's shadow), a
// cool fill, a sky/ground ambient and a soft sheen. Linear output.
precision highp float;
precision highp int;

#include <hair_shadow>

uniform vec3 cameraPosition;
uniform vec3 uLightDirection;   // key light, unit, toward the light
uniform vec3 uLightColour;
uniform vec3 uFillDirection;
uniform vec3 uFillColour;
uniform vec3 uSky;
uniform vec3 uGround;

in vec3 vWorld;
in vec3 vNormal;
in vec3 vAlbedo;

layout(location = 0) out vec4 fragColour;

void main() {
  vec3 N = normalize(vNormal);
  vec3 E = normalize(cameraPosition - vWorld);
  // Slightly wrapped Lambert: light bleeds a little past the terminator, as in skin.
  float key = max(0.0, (dot(N, uLightDirection) + 0.1) / 1.1);
  float fill = max(0.0, dot(N, uFillDirection));
  vec3 ambient = mix(uGround, uSky, N.y * 0.5 + 0.5);
  vec3 H = normalize(uLightDirection + E);
  float sheen = pow(max(0.0, dot(N, H)), 24.0) * 0.06;
  // Look the shadow up a little off the skin, more where the light grazes it, so
  // the head's own depth map does not shadow the surface it was made from.
  float grazing = 1.0 - max(dot(N, uLightDirection), 0.0);
  // Skin turned away from the key light gets none of it: no shadow to look up.
  float shadow = key > 0.0 ? hair_shadow(vWorld + N * (0.0015 + 0.005 * grazing)) : 1.0;
  // Skin reflects less than its albedo colour suggests under a strong key.
  vec3 albedo = vAlbedo * 0.8;
  vec3 colour = albedo * (ambient + uFillColour * fill + uLightColour * key * shadow) + uLightColour * sheen * shadow;
  fragColour = vec4(colour, 1.0);
}
