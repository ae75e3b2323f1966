// Worley (cellular) noise: one feature point per lattice cell, at its centre moved by uJitter
// times a hashed offset in [-1/2, 1/2)³; worleyDistance3d is the distance to the nearest (f1), the
// second nearest (f2), or f2 - f1 (the cells' borders), in the metric WORLEY_DISTANCE, with its
// gradient; worleyNoise3d maps it to 2r - 1, the basis the fractals sum. Return and metric are
// defines, for the reason value.glsl gives.
// Mirrors src/noise/worley.ts. With NOISE_PERIOD the cells wrap, so it tiles.
#ifndef NOISE_WORLEY
#define NOISE_WORLEY

#include <noise_hash>

uniform float uJitter;

#define WORLEY_F1 0
#define WORLEY_F2 1
#define WORLEY_F2_MINUS_F1 2
#define WORLEY_EUCLIDEAN 0
#define WORLEY_MANHATTAN 1
#define WORLEY_CHEBYSHEV 2
#ifndef WORLEY_RETURN
#define WORLEY_RETURN WORLEY_F1
#endif
#ifndef WORLEY_DISTANCE
#define WORLEY_DISTANCE WORLEY_EUCLIDEAN
#endif

// The cell's feature point offset, each coordinate in [0, 1): its lattice bits, hashed on twice.
vec3 nl_featurePoint(ivec3 c, int seed) {
  uint hx = nl_latticeBits(c, seed), hy = integerHashBits(hx), hz = integerHashBits(hy);
  return vec3(float(hx), float(hy), float(hz)) / 2147483648.0;
}

// |d| in the metric, and its gradient with respect to p (d = p - q).
vec4 nl_worleyMetric(vec3 d) {
#if WORLEY_DISTANCE == WORLEY_MANHATTAN
  return vec4(abs(d.x) + abs(d.y) + abs(d.z), sign(d));
#elif WORLEY_DISTANCE == WORLEY_CHEBYSHEV
  vec3 a = abs(d);
  if (a.x >= a.y && a.x >= a.z) return vec4(a.x, sign(d.x), 0.0, 0.0);
  if (a.y >= a.z) return vec4(a.y, 0.0, sign(d.y), 0.0);
  return vec4(a.z, 0.0, 0.0, sign(d.z));
#else
  float l = sqrt(dot(d, d));
  return l > 0.0 ? vec4(l, d / l) : vec4(0.0);
#endif
}

vec4 worleyDistance3d(vec3 p, int seed) {
  vec3 cell = floor(p);
  vec3 f = p - cell;
  ivec3 c = ivec3(cell);
  vec4 f1 = vec4(1e9, 0.0, 0.0, 0.0), f2 = f1;
  for (int k = -1; k <= 1; k++) {
    for (int j = -1; j <= 1; j++) {
      for (int i = -1; i <= 1; i++) {
        vec3 h = nl_featurePoint(c + ivec3(i, j, k), seed);
        vec3 q = vec3(i, j, k) + 0.5 + uJitter * (h - 0.5);
        vec4 d = nl_worleyMetric(f - q);
        if (d.x < f1.x) {
          f2 = f1;
          f1 = d;
        } else if (d.x < f2.x) {
          f2 = d;
        }
      }
    }
  }
#if WORLEY_RETURN == WORLEY_F2
  return f2;
#elif WORLEY_RETURN == WORLEY_F2_MINUS_F1
  return f2 - f1;
#else
  return f1;
#endif
}

float worleyDistance3(vec3 p, int seed) { return worleyDistance3d(p, seed).x; }

vec4 worleyNoise3d(vec3 p, int seed) {
  vec4 r = worleyDistance3d(p, seed);
  return vec4(2.0 * r.x - 1.0, 2.0 * r.yzw);
}

float worleyNoise3(vec3 p, int seed) { return worleyNoise3d(p, seed).x; }

#endif
