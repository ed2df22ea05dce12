// Strand ribbons: two vertices per strand point, expanded toward the camera
// in the vertex shader from points pulled out of the strand texture. Hair
// narrower than a pixel is drawn a pixel wide with its coverage reduced to
// match ("phone-wire" anti-aliasing), so fine hair fades instead of breaking up.
precision highp float;
precision highp int;

#include <hair_points>

uniform mat4 viewMatrix;
uniform mat4 projectionMatrix;
uniform vec3 cameraPosition;
uniform int uPointsPerStrand;
uniform float uRootWidth;   // metres
uniform float uTipWidth;    // fraction of the root width at the tip
uniform vec2 uViewport;     // drawing-buffer pixels
uniform float uMinPixels;   // narrowest ribbon, pixels

in vec2 corner;             // x: point index along the strand, y: side (-1 or +1)
in float aSlot;             // the strand's slot in the strand texture

out vec3 vTangent;
out vec3 vWorld;
out float vCoverage;
out float vAlong;
flat out uint vStrand;

void main() {
  int P = uPointsPerStrand;
  int j = int(corner.x);
  int base = int(aSlot) * P;
  vec3 p = hair_point(base + j);
  vec3 before = hair_point(base + max(j - 1, 0));
  vec3 after = hair_point(base + min(j + 1, P - 1));
  vec3 tangent = after - before;
  tangent = dot(tangent, tangent) > 1e-20 ? normalize(tangent) : vec3(0.0, -1.0, 0.0);

  vec3 toEye = normalize(cameraPosition - p);
  vec3 side = cross(tangent, toEye);
  // Seen end-on the ribbon has no preferred side: any perpendicular will do.
  side = dot(side, side) > 1e-12 ? normalize(side) : normalize(cross(tangent, abs(tangent.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0)));

  float along = float(j) / float(P - 1);
  float width = uRootWidth * mix(1.0, uTipWidth, along);
  vec4 clip = projectionMatrix * viewMatrix * vec4(p, 1.0);
  float pixelsPerMetre = projectionMatrix[1][1] * 0.5 * uViewport.y / max(clip.w, 1e-6);
  float pixels = width * pixelsPerMetre;
  float drawn = max(pixels, uMinPixels);

  vCoverage = pixels / drawn;
  vAlong = along;
  vTangent = tangent;
  vWorld = p;
  vStrand = uint(aSlot);
  vec3 q = p + side * (corner.y * 0.5 * drawn / pixelsPerMetre);
  gl_Position = projectionMatrix * viewMatrix * vec4(q, 1.0);
}
