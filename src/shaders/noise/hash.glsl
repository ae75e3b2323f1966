// The lecture's two hashes. Mirrors src/noise/hash.ts.
//   integerHash: x = (x << 13) ^ x; 1 - ((x (x^2 15731 + 789221) + 1376312589) & 0x7fffffff) / 1073741824.
//     Range (-1, 1]. Needs 32-bit wrap-around, so it runs on uint (the slide's 10737741824.0 is a typo).
//   sineHash: fract(sin(dot(p, vec2(12.9898, 78.233))) * 43758.5453). Range [0, 1). Needs highp:
//     at mediump the product keeps no fractional bits and the hash collapses (see README).
#ifndef NOISE_HASH
#define NOISE_HASH

// The masked 31-bit value, before it is scaled: lattice hashes chain it.
uint integerHashBits(uint x) {
  x = (x << 13u) ^ x;
  return (x * (x * x * 15731u + 789221u) + 1376312589u) & 0x7fffffffu;
}

float integerHash(int x) { return 1.0 - float(integerHashBits(uint(x))) / 1073741824.0; }

float sineHash(vec2 p) { return fract(sin(dot(p, vec2(12.9898, 78.233))) * 43758.5453); }

// With NOISE_PERIOD (lattice cells) set, lattice noise repeats with that period along each axis:
// its lattice points are wrapped before they are hashed. The cloud's baked noise needs it.
#ifdef NOISE_PERIOD
ivec3 nl_wrapCell(ivec3 c) {
  // Floor division: % is undefined for negative operands in GLSL ES.
  return c - NOISE_PERIOD * ivec3(floor(vec3(c) / float(NOISE_PERIOD)));
}
#endif

// A lattice point's 31 hash bits: the integer hash nested per axis (no x + 57 y style
// collisions), the point wrapped first where a period is set.
uint nl_latticeBits(ivec3 c, int seed) {
#ifdef NOISE_PERIOD
  c = nl_wrapCell(c);
#endif
  uint h = integerHashBits(uint(c.z) + uint(seed));
  h = integerHashBits(uint(c.y) + h);
  return integerHashBits(uint(c.x) + h);
}

// Lattice value in (-1, 1].
float nl_latticeValue(ivec3 c, int seed) { return 1.0 - float(nl_latticeBits(c, seed)) / 1073741824.0; }

#endif
