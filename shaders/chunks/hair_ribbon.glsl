// hair_ribbon: a strand ribbon's vertex from the strand texture, facing a
// viewer. Hair narrower than uMinPixels is drawn that wide with its
// coverage scaled down ("phone-wire" anti-aliasing).
// use: hair_ribbon(corner, slot, taper, viewDirection, eye, viewProjection, projectionScale, viewport) -> HairRibbon
//   taper: the strand's row in the taper table (uTapers), 0 for the default taper
//   viewDirection: unit vector from the point to the viewer for an orthographic view (light), or zero
//   eye: the viewer's position for a perspective view (used when viewDirection is zero)
//   projectionScale: projectionMatrix[1][1]
// needs: hair_points; uniforms uPointsPerStrand, uRootWidth, uTipWidth, uMinPixels, uTapers
// options: HAIR_FRAMES: tangents read from uFrames (strand_frames.frag) instead of
//   derived from the neighbouring points
#ifndef HAIR_RIBBON
#define HAIR_RIBBON

uniform int uPointsPerStrand;
uniform float uRootWidth;   // metres
uniform float uTipWidth;    // fraction of the root width at the tip
uniform float uMinPixels;   // narrowest ribbon, pixels
// Per-wisp width profiles (TaperTable.ts): a row per profile, five knots
// (at, value) two to a texel; short profiles repeat their last knot.
uniform highp sampler2D uTapers;

// 0…1 across [from, to]; a repeated knot (to = from) adds nothing to the sum below.
float hair_ramp(float from, float to, float x) {
  return clamp((x - from) / max(to - from, 1e-6), 0.0, 1.0);
}

// Width as a share of uRootWidth at `along` (0 root … 1 tip): row 0 is the
// default taper, any other row a profile evaluated as profileAt() does (the
// first knot's value, plus each segment's rise as far as `along` has come).
float hair_taper(float row, float along) {
  if (row < 0.5) return mix(1.0, uTipWidth, along);
  int y = int(row + 0.5);
  vec4 a = texelFetch(uTapers, ivec2(0, y), 0);
  vec4 b = texelFetch(uTapers, ivec2(1, y), 0);
  vec4 c = texelFetch(uTapers, ivec2(2, y), 0);
  return a.y
    + hair_ramp(a.x, a.z, along) * (a.w - a.y)
    + hair_ramp(a.z, b.x, along) * (b.y - a.w)
    + hair_ramp(b.x, b.z, along) * (b.w - b.y)
    + hair_ramp(b.z, c.x, along) * (c.y - b.w);
}
#ifdef HAIR_FRAMES
#include <hair_frame>
uniform highp usampler2D uFrames;

// The point's tangent (xyz) and light (w), as strand_frames.frag worked them out.
vec4 hair_frame(int index) {
  return hair_unpack_frame(texelFetch(uFrames, hair_frame_texel(index), 0).r);
}
#endif

struct HairRibbon {
  vec4 clip;       // clip-space position of the ribbon vertex
  vec3 point;      // the strand point, world space
  vec3 tangent;    // unit, toward the tip
  float coverage;  // true width / drawn width, 0…1
  float along;     // 0 at the root, 1 at the tip
  float light;     // light reaching the point (HAIR_FRAMES), else 1
};

HairRibbon hair_ribbon(vec2 corner, float slot, float taper, vec3 viewDirection, vec3 eye, mat4 viewProjection, float projectionScale, vec2 viewport) {
  int P = uPointsPerStrand;
  int j = int(corner.x);
  int base = int(slot) * P;
  vec3 p = hair_point(base + j);
#ifdef HAIR_FRAMES
  vec4 frame = hair_frame(base + j);
  vec3 tangent = frame.xyz;
  float light = frame.w;
#else
  float light = 1.0;
  vec3 before = hair_point(base + max(j - 1, 0));
  vec3 after = hair_point(base + min(j + 1, P - 1));
  vec3 tangent = after - before;
  tangent = dot(tangent, tangent) > 1e-20 ? normalize(tangent) : vec3(0.0, -1.0, 0.0);
#endif

  vec3 toViewer = dot(viewDirection, viewDirection) > 0.5 ? viewDirection : normalize(eye - p);
  vec3 side = cross(tangent, toViewer);
  // Seen end-on the ribbon has no preferred side: any perpendicular will do.
  side = dot(side, side) > 1e-12 ? normalize(side) : normalize(cross(tangent, abs(tangent.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0)));

  float along = float(j) / float(P - 1);
  float width = uRootWidth * hair_taper(taper, along);
  vec4 clip = viewProjection * vec4(p, 1.0);
  float pixelsPerMetre = projectionScale * 0.5 * viewport.y / max(clip.w, 1e-6);
  float pixels = width * pixelsPerMetre;
  float drawn = max(pixels, uMinPixels);

  HairRibbon r;
  r.point = p;
  r.tangent = tangent;
  r.coverage = pixels / drawn;
  r.along = along;
  r.light = light;
  r.clip = viewProjection * vec4(p + side * (corner.y * 0.5 * drawn / pixelsPerMetre), 1.0);
  return r;
}

#endif
