// hair_frame: a strand point's unit tangent and light in one 32-bit word:
// the tangent octahedrally mapped to two 12-bit numbers (about 0.05°
// apart), the light in the top 8 bits.
// use: hair_pack_frame(tangent, light) -> uint; hair_unpack_frame(word) -> vec4(tangent, light);
//   hair_frame_texel(index) / hair_frame_index(texel): where a point's frame is kept.
// The frames are laid out in pairs of points, one above the other (point
// 2k at row 2b, point 2k + 1 at row 2b + 1 of column k mod width, band b =
// k / width): a run of points covers bands two rows high, so the frames
// pass shades whole 2x2 pixel quads. Laid out in rows, a run a row high
// left half of every quad idle, and the pass took twice as long in software.
// needs: HAIR_TEXTURE_WIDTH
#ifndef HAIR_FRAME
#define HAIR_FRAME

ivec2 hair_frame_texel(int index) {
  int pair = index >> 1;
  return ivec2(pair % HAIR_TEXTURE_WIDTH, 2 * (pair / HAIR_TEXTURE_WIDTH) + (index & 1));
}

int hair_frame_index(ivec2 texel) {
  return 2 * ((texel.y >> 1) * HAIR_TEXTURE_WIDTH + texel.x) + (texel.y & 1);
}

vec2 hair_octahedral(vec3 v) {
  vec2 p = v.xy / (abs(v.x) + abs(v.y) + abs(v.z));
  if (v.z < 0.0) p = (1.0 - abs(p.yx)) * vec2(p.x >= 0.0 ? 1.0 : -1.0, p.y >= 0.0 ? 1.0 : -1.0);
  return p;
}

vec3 hair_from_octahedral(vec2 p) {
  vec3 v = vec3(p, 1.0 - abs(p.x) - abs(p.y));
  float t = max(-v.z, 0.0);
  v.x += v.x >= 0.0 ? -t : t;
  v.y += v.y >= 0.0 ? -t : t;
  return normalize(v);
}

uint hair_pack_frame(vec3 tangent, float light) {
  uvec2 q = uvec2(round((hair_octahedral(tangent) * 0.5 + 0.5) * 4095.0));
  uint l = uint(round(clamp(light, 0.0, 1.0) * 255.0));
  return q.x | (q.y << 12) | (l << 24);
}

vec4 hair_unpack_frame(uint word) {
  vec2 q = vec2(float(word & 4095u), float((word >> 12) & 4095u)) / 4095.0;
  return vec4(hair_from_octahedral(q * 2.0 - 1.0), float(word >> 24) / 255.0);
}

#endif
