// One texel per strand point, in pairs (hair_frame_texel): the point's
// unit tangent and the light reaching it through the hair and past the head,
// packed in 32 bits (hair_frame unpacks them). Run for the rows a wisp upload touched and for every row after
// the shadow maps are rebuilt, so ribbon vertices read one texel instead of
// three points and the shadow maps' samples, and both sides of a ribbon
// share the work.
precision highp float;
precision highp int;

#include <hair_points>
#include <hair_shadow>
#include <hair_frame>

uniform int uPointsPerStrand;

layout(location = 0) out uint frame;

void main() {
  int index = hair_frame_index(ivec2(gl_FragCoord.xy));
  int P = uPointsPerStrand;
  int j = index % P;
  int base = index - j;
  vec3 p = hair_point(index);
  vec3 tangent = hair_point(base + min(j + 1, P - 1)) - hair_point(base + max(j - 1, 0));
  tangent = dot(tangent, tangent) > 1e-20 ? normalize(tangent) : vec3(0.0, -1.0, 0.0);
  frame = hair_pack_frame(tangent, hair_shadow(p));
}
