// Strand ribbons seen by the camera: expanded toward the eye from points
// pulled out of the strand texture (see hair_ribbon); with HAIR_LINES, the
// strand's points themselves, drawn as 1-pixel lines (every strand under a pixel wide).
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
in float aTaper;            // its row in the taper table (0: the default taper)

out vec3 vTangent;
out vec3 vToEye;
out vec3 vColour;         // the strand's own colour here
out vec2 vCoverageLight;  // x: coverage, y: light reaching the point (opacity maps and the head's shadow)
flat out float vVariation; // per strand, 0…1: highlight shift and sparkle

void main() {
  HairRibbon r = hair_ribbon(corner, aSlot, aTaper, vec3(0.0), cameraPosition, projectionMatrix * viewMatrix, projectionMatrix[1][1], uViewport);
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
  float coverage = r.coverage;
#ifdef HAIR_LINES
  // A 1-pixel line lights one pixel per step along its major screen axis, so
  // a diagonal one covers less than a ribbon 1 pixel across (1/sqrt(2) of it
  // at 45 degrees): make up for it, so strands keep their weight at any angle.
  vec4 ahead = projectionMatrix * viewMatrix * vec4(r.point + r.tangent * 1e-3, 1.0);
  vec2 along = ahead.xy / ahead.w - r.clip.xy / r.clip.w;
  along *= uViewport;
  float run = max(abs(along.x), abs(along.y));
  coverage = run > 1e-9 ? min(1.0, coverage * length(along) / run) : coverage;
#endif
  vCoverageLight = vec2(coverage, light);
  gl_Position = r.clip;
}
