// The cloud's density field, shared by the march (cloud.frag) and the sun's shadow map
// (shadow.frag): one shape, so the shadow on the planet is the cloud's own.
#ifndef CLOUD_DENSITY
#define CLOUD_DENSITY

#include <noise_controls>
uniform float uDensity;
uniform float uCoverage;
uniform vec3 uCenter;
uniform vec3 uHalfSize;
uniform bool uAdaptive;      // skip noise where it cannot make density; off for Reference

#ifdef MARCH_STATS
// Test instrumentation (tests/e2e/quality.spec.ts): noise evaluations skipped as empty space.
int skippedNoise = 0;
#endif

// The largest |fBm| can be, whatever the octaves (the sum is divided by its octave amplitudes):
// Perlin, simplex and two-point value noise stay within about 1.05, ridged and turbulence within
// 1; value noise's 4-point cubic overshoots its lattice values, up to 1.5 per axis. Worley's 2r - 1
// is bounded by its largest distance: the own cell's point is in the cell (f1 ≤ √3, 3 or 1 by
// metric), the next nearest no further than a neighbour's (twice that); ridged squares 1 - |n|.
#if NOISE_BASIS == BASIS_VALUE && NOISE_INTERPOLATION == INTERP_CUBIC
const float FBM_BOUND = 3.4;
#elif NOISE_BASIS == BASIS_GABOR
// Three standard deviations make 1; sparse impulses leave rare peaks past 2.
const float FBM_BOUND = 3.0;
#elif NOISE_BASIS == BASIS_WORLEY
#if WORLEY_DISTANCE == WORLEY_MANHATTAN
const float WORLEY_REACH = 3.0;
#elif WORLEY_DISTANCE == WORLEY_CHEBYSHEV
const float WORLEY_REACH = 1.0;
#else
const float WORLEY_REACH = 1.7321;
#endif
const float WORLEY_BOUND = 2.0 * WORLEY_REACH * (WORLEY_RETURN == WORLEY_F1 ? 1.0 : 2.0) - 1.0;
const float FBM_BOUND = max(WORLEY_BOUND, (WORLEY_BOUND - 1.0) * (WORLEY_BOUND - 1.0));
#else
const float FBM_BOUND = 1.05;
#endif

// Density at p, relative to the box centre: an ellipsoid whose surface fBm eats into.
// Where even FBM_BOUND of noise could not make density, skip the noise.
float density(vec3 p, int octaves) {
  vec3 q = p / uHalfSize;
  // A cumulus: round on top, flattened underneath.
  float body = (1.0 - smoothstep(0.25, 1.0, length(q))) * smoothstep(-0.8, -0.35, q.y);
  // Zero before the box walls, so the box never shows.
  vec3 a = abs(q);
  float walls = 1.0 - smoothstep(0.6, 0.95, max(max(a.x, a.y), a.z));
  float base = body - (1.0 - uCoverage);
  // How far the noise moves the surface, deeper inside the body.
  float reach = 1.55 * (0.3 + 0.7 * body);
  if (uAdaptive && (walls <= 0.0 || base + reach * FBM_BOUND <= 0.0)) {
#ifdef MARCH_STATS
    skippedNoise++;
#endif
    return 0.0;
  }
  float n = fbm(p, controlledFbm(octaves));
  return uDensity * walls * smoothstep(0.0, 0.35, base + reach * n);
}

// Ray/box slab test, the ray relative to the box centre; x = entry, y = exit (y < x: miss).
vec2 intersectBox(vec3 ro, vec3 rd) {
  vec3 inv = 1.0 / rd;
  vec3 t0 = (-uHalfSize - ro) * inv, t1 = (uHalfSize - ro) * inv;
  vec3 lo = min(t0, t1), hi = max(t0, t1);
  return vec2(max(max(lo.x, lo.y), lo.z), min(min(hi.x, hi.y), hi.z));
}

#endif
