// Value noise: a hashed value on each integer lattice point, interpolated in 2D or 3D.
// Range (-1, 1]. Mirrors src/noise/value.ts, whose `interpolation` argument is the define
// NOISE_INTERPOLATION here: 0 linear, 1 cosine, 2 cubic through 4 points, 3 quintic fade
// 6t^5 - 15t^4 + 10t^3. A define, not a uniform: software rasterisers run every branch of a
// uniform switch, and the cubic's 64 lattice hashes would then cost every interpolation.
// The 3D form carries its gradient along (a "jet": value, d/dx, d/dy, d/dz), since interpolation
// is linear in the values: each axis adds only its own weight's derivative.
#ifndef NOISE_VALUE
#define NOISE_VALUE

#include <noise_hash>
#include <noise_perlin>

#define INTERP_LINEAR 0
#define INTERP_COSINE 1
#define INTERP_CUBIC 2
#define INTERP_QUINTIC 3
#ifndef NOISE_INTERPOLATION
#define NOISE_INTERPOLATION INTERP_QUINTIC
#endif

float nl_linearInterpolate(float a, float b, float t) { return a * (1.0 - t) + b * t; }

// cos(pi t) on [0, 1] as -sin(pi (t - 1/2)), by its Taylor series to x^11 (error < 1e-7).
// Built-in cos is not required to be accurate: SwiftShader's is off by about 3e-4.
float nl_cosPi(float t) {
  float x = 3.14159265358979 * (t - 0.5);
  float x2 = x * x;
  return -x * (1.0 + x2 * (-1.0 / 6.0 + x2 * (1.0 / 120.0 + x2 * (-1.0 / 5040.0 + x2 * (1.0 / 362880.0 - x2 / 39916800.0)))));
}

float nl_cosineInterpolate(float a, float b, float t) {
  float cosT = (1.0 - nl_cosPi(t)) * 0.5;
  return nl_linearInterpolate(a, b, cosT);
}

// The lecture's cubic_interpolate, with its P read as (v0 - v1) - A.
float nl_cubicInterpolate(float v0, float v1, float v2, float v3, float t) {
  float A = (v3 - v2) - (v0 - v1);
  float B = (v0 - v1) - A;
  float C = v2 - v0;
  float D = v1;
  return A * t * t * t + B * t * t + C * t + D;
}

// The two-point weight of the interpolation, and its derivative.
vec2 nl_weight(float t) {
#if NOISE_INTERPOLATION == INTERP_COSINE
  // sin(pi t) = cos(pi |t - 1/2|): the built-in sin carries SwiftShader's error too.
  return vec2((1.0 - nl_cosPi(t)) * 0.5, nl_cosPi(abs(t - 0.5)) * 1.5707963267949);
#elif NOISE_INTERPOLATION == INTERP_QUINTIC
  return vec2(nl_fade(t), 30.0 * t * t * (t - 1.0) * (t - 1.0));
#else
  return vec2(t, 1.0);
#endif
}

// Two-point interpolation of jets along axis `axis`.
vec4 nl_interpolate2(vec4 a, vec4 b, float t, int axis) {
  vec2 w = nl_weight(t);
  vec4 r = a * (1.0 - w.x) + b * w.x;
  r[axis + 1] += w.y * (b.x - a.x);
  return r;
}

// cubicInterpolate on jets along `axis`.
vec4 nl_interpolate4(vec4 v0, vec4 v1, vec4 v2, vec4 v3, float t, int axis) {
  vec4 A = (v3 - v2) - (v0 - v1);
  vec4 B = (v0 - v1) - A;
  vec4 C = v2 - v0;
  vec4 r = A * t * t * t + B * t * t + C * t + v1;
  r[axis + 1] += 3.0 * A.x * t * t + 2.0 * B.x * t + C.x;
  return r;
}

float valueNoise2(vec2 p, int seed) {
  vec2 cell = floor(p);
  vec2 f = p - cell;
  ivec2 c = ivec2(cell);
#if NOISE_INTERPOLATION == INTERP_CUBIC
  {
    float row[4];
    for (int j = 0; j < 4; j++) {
      ivec3 q = ivec3(c.x, c.y + j - 1, 0);
      row[j] = nl_cubicInterpolate(nl_latticeValue(q + ivec3(-1, 0, 0), seed), nl_latticeValue(q, seed),
                                nl_latticeValue(q + ivec3(1, 0, 0), seed), nl_latticeValue(q + ivec3(2, 0, 0), seed), f.x);
    }
    return nl_cubicInterpolate(row[0], row[1], row[2], row[3], f.y);
  }
#else
  float w0 = nl_weight(f.x).x, w1 = nl_weight(f.y).x;
  float a = nl_linearInterpolate(nl_latticeValue(ivec3(c, 0), seed), nl_latticeValue(ivec3(c + ivec2(1, 0), 0), seed), w0);
  float b = nl_linearInterpolate(nl_latticeValue(ivec3(c + ivec2(0, 1), 0), seed), nl_latticeValue(ivec3(c + ivec2(1, 1), 0), seed), w0);
  return nl_linearInterpolate(a, b, w1);
#endif
}

// Value noise in 3D and its gradient: vec4(n, dn/dx, dn/dy, dn/dz).
vec4 valueNoise3d(vec3 p, int seed) {
  vec3 cell = floor(p);
  vec3 f = p - cell;
  ivec3 c = ivec3(cell);
#if NOISE_INTERPOLATION == INTERP_CUBIC
  {
    vec4 plane[4];
    for (int k = 0; k < 4; k++) {
      vec4 row[4];
      for (int j = 0; j < 4; j++) {
        ivec3 q = c + ivec3(0, j - 1, k - 1);
        row[j] = nl_interpolate4(vec4(nl_latticeValue(q + ivec3(-1, 0, 0), seed), 0, 0, 0), vec4(nl_latticeValue(q, seed), 0, 0, 0),
                              vec4(nl_latticeValue(q + ivec3(1, 0, 0), seed), 0, 0, 0), vec4(nl_latticeValue(q + ivec3(2, 0, 0), seed), 0, 0, 0), f.x, 0);
      }
      plane[k] = nl_interpolate4(row[0], row[1], row[2], row[3], f.y, 1);
    }
    return nl_interpolate4(plane[0], plane[1], plane[2], plane[3], f.z, 2);
  }
#else
  vec4 face[2];
  for (int k = 0; k < 2; k++) {
    vec4 edge[2];
    for (int j = 0; j < 2; j++) {
      ivec3 q = c + ivec3(0, j, k);
      edge[j] = nl_interpolate2(vec4(nl_latticeValue(q, seed), 0, 0, 0), vec4(nl_latticeValue(q + ivec3(1, 0, 0), seed), 0, 0, 0), f.x, 0);
    }
    face[k] = nl_interpolate2(edge[0], edge[1], f.y, 1);
  }
  return nl_interpolate2(face[0], face[1], f.z, 2);
#endif
}

float valueNoise3(vec3 p, int seed) { return valueNoise3d(p, seed).x; }

#endif
