// The code a custom basis starts with (the editor's first template, src/custom/templates.ts):
// every look carries it, so it is in the main bundle, and the other templates are not.

/** The code a custom basis starts with. */
export const DEFAULT_CODE = `// Value noise: a random value at each lattice point, blended by cosine interpolation.
// integerHashBits is the lecture's integer hash (31 bits); nesting it per axis keeps
// neighbouring corners apart, where x + 57 y would repeat.
float cornerValue(ivec3 c) {
#ifdef NOISE_PERIOD
  // With the object's Period set, the lattice wraps, so the noise tiles.
  c -= NOISE_PERIOD * ivec3(floor(vec3(c) / float(NOISE_PERIOD)));
#endif
  uint h = integerHashBits(uint(c.z));
  h = integerHashBits(uint(c.y) + h);
  return 1.0 - float(integerHashBits(uint(c.x) + h)) / 1073741824.0;
}

// The lecture's cosine interpolation: a weight that leaves each end flat.
float cosineBlend(float a, float b, float t) {
  float w = (1.0 - cos(t * 3.14159265)) * 0.5;
  return a * (1.0 - w) + b * w;
}

float userNoise(vec3 p) {
  ivec3 i = ivec3(floor(p));
  vec3 f = p - floor(p);
  // The cell's eight corners, blended along x, then y, then z.
  float y0z0 = cosineBlend(cornerValue(i), cornerValue(i + ivec3(1, 0, 0)), f.x);
  float y1z0 = cosineBlend(cornerValue(i + ivec3(0, 1, 0)), cornerValue(i + ivec3(1, 1, 0)), f.x);
  float y0z1 = cosineBlend(cornerValue(i + ivec3(0, 0, 1)), cornerValue(i + ivec3(1, 0, 1)), f.x);
  float y1z1 = cosineBlend(cornerValue(i + ivec3(0, 1, 1)), cornerValue(i + ivec3(1, 1, 1)), f.x);
  return cosineBlend(cosineBlend(y0z0, y1z0, f.y), cosineBlend(y0z1, y1z1, f.y), f.z);
}
`;
