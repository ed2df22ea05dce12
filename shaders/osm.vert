// Strand ribbons seen from the light, for the opacity shadow maps: the same
// ribbons as on screen (see hair_ribbon), facing the light, sized in map texels.
precision highp float;
precision highp int;

#include <hair_points>
#include <hair_ribbon>

uniform mat4 uLightViewProjection;
uniform vec3 uLightDirection;   // unit, toward the light
uniform vec2 uMapSize;          // texels

in vec2 corner;
in float aSlot;
in float aTaper;

out float vDepth;               // 0 near the light … 1 far, across the light's box
out float vCoverage;

void main() {
  HairRibbon r = hair_ribbon(corner, aSlot, aTaper, uLightDirection, vec3(0.0), uLightViewProjection, uLightViewProjection[1][1], uMapSize);
  vCoverage = r.coverage;
  vDepth = r.clip.z / r.clip.w * 0.5 + 0.5;
  gl_Position = r.clip;
}
