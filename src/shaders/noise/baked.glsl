// Explicit noise (src/cloud/bake.ts): the basis baked over BAKED_NOISE lattice cells, which it
// repeats after, into a 3D texture read back with trilinear filtering.
#ifndef NOISE_BAKED
#define NOISE_BAKED

uniform highp sampler3D uBakedNoise;

float bakedNoise(vec3 p) { return texture(uBakedNoise, p / float(BAKED_NOISE)).r; }

#endif
