// hair_hash: stable pseudo-random numbers from integers (no clock, no state),
// for per-strand variation and for dithered coverage.
// use: hair_hash(uint) -> [0, 1), hair_hash2(uint, uint) -> [0, 1)
#ifndef HAIR_HASH
#define HAIR_HASH

uint hair_mix(uint x) {
  x ^= x >> 16u;
  x *= 0x7feb352du;
  x ^= x >> 15u;
  x *= 0x846ca68bu;
  x ^= x >> 16u;
  return x;
}

float hair_hash(uint x) {
  return float(hair_mix(x) >> 8u) / 16777216.0;
}

float hair_hash2(uint a, uint b) {
  return hair_hash(a ^ hair_mix(b + 0x9e3779b9u));
}

#endif
