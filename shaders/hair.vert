// Strand ribbons seen by the camera: expanded toward the eye from points
// pulled out of the strand texture (see hair_ribbon).
precision highp float;
precision highp int;

#include <hair_points>
#include <hair_ribbon>

uniform mat4 viewMatrix;
uniform mat4 projectionMatrix;
uniform vec3 cameraPosition;
uniform vec2 uViewport;     // drawing-buffer pixels

in vec2 corner;             // x: point index along the strand, y: side (-1 or +1)
in float aSlot;             // the strand's slot in the strand texture

out vec3 vTangent;
out vec3 vWorld;
out float vCoverage;
out float vAlong;
flat out uint vStrand;
out float vShadow;        // light reaching the strand point (opacity maps and the head's shadow)

void main() {
  HairRibbon r = hair_ribbon(corner, aSlot, vec3(0.0), cameraPosition, projectionMatrix * viewMatrix, projectionMatrix[1][1], uViewport);
  vCoverage = r.coverage;
  vAlong = r.along;
  vTangent = r.tangent;
  vWorld = r.point;
  vStrand = uint(aSlot);
  // Looked up per point (strand_frames.frag), not per fragment: a strand's shadow
  // changes slowly along it, and overlapping hair has many more fragments than points.
#ifdef HAIR_SHADOWS
  vShadow = hair_frame(int(aSlot) * uPointsPerStrand + int(corner.x)).w;
#else
  vShadow = 1.0;
#endif
  gl_Position = r.clip;
}
