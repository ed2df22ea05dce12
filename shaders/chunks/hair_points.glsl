// hair_points: strand points pulled from the strand texture by index.
// use: hair_point(index) with uniforms uPoints (RGB32F, HAIR_TEXTURE_WIDTH texels a row).
#ifndef HAIR_POINTS
#define HAIR_POINTS

uniform highp sampler2D uPoints;

vec3 hair_point(int index) {
  return texelFetch(uPoints, ivec2(index % HAIR_TEXTURE_WIDTH, index / HAIR_TEXTURE_WIDTH), 0).xyz;
}

#endif
