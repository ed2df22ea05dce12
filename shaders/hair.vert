// Strand ribbons seen by the camera: expanded toward the eye from points
// pulled out of the strand texture (see hair_ribbon).
precision highp float;
precision highp int;

#include <hair_hash>
#include <hair_points>
#include <hair_ribbon>

uniform mat4 viewMatrix;
uniform mat4 projectionMatrix;
uniform vec3 cameraPosition;
uniform vec2 uViewport;     // drawing-buffer pixels
uniform vec3 uHairColour;   // linear RGB

in vec2 corner;             // x: point index along the strand, y: side (-1 or +1)
in float aSlot;             // the strand's slot in the strand texture

out vec3 vTangent;
out vec3 vToEye;
out vec3 vColour;         // the strand's own colour here
out vec2 vCoverageLight;  // x: coverage, y: light reaching the point (opacity maps and the head's shadow)
flat out float vVariation; // per strand, 0…1: highlight shift and sparkle

void main() {
  HairRibbon r = hair_ribbon(corner, aSlot, vec3(0.0), cameraPosition, projectionMatrix * viewMatrix, projectionMatrix[1][1], uViewport);
  vTangent = r.tangent;
  vToEye = cameraPosition - r.point;
  // Per strand, worked out per vertex rather than per fragment: slight colour
  // jitter, lighter toward the tips, and the highlight's variation.
  uint strand = uint(aSlot);
  vColour = uHairColour * (0.85 + 0.3 * hair_hash(strand)) * mix(0.9, 1.12, r.along);
  vVariation = hair_hash(strand + 7919u);
  // Looked up per point (strand_frames.frag), not per fragment: a strand's shadow
  // changes slowly along it, and overlapping hair has many more fragments than points.
#ifdef HAIR_SHADOWS
  float light = r.light;
#else
  float light = 1.0;
#endif
  vCoverageLight = vec2(r.coverage, light);
  gl_Position = r.clip;
}
