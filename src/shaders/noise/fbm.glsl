// Fractional Brownian motion over Improved Noise: octave i has amplitude persistence^i at
// frequency * lacunarity^i. Octaves is a uniform loop bound, so a slider never recompiles.
// Mirrors src/noise/fbm.ts.
#ifndef NOISE_FBM
#define NOISE_FBM

#include <noise_perlin>

const int MAX_OCTAVES = 10;

struct Fbm {
  int octaves;
  float persistence;
  float lacunarity;
  float frequency;
};

// Each octave drifts its own way, finer ones faster: animated fBm billows instead of sliding.
vec3 octaveDrift(int i) {
  float k = float(i);
  float speed = 0.35 + 0.25 * k;
  return vec3(sin(1.7 * k + 0.3), cos(2.3 * k + 0.1), sin(0.9 * k + 1.3)) * speed;
}

float fbm(vec3 p, Fbm s, float time) {
  float sum = 0.0, amp = 1.0, freq = s.frequency;
  for (int i = 0; i < MAX_OCTAVES; i++) {
    if (i >= s.octaves) break;
    sum += amp * improvedNoise3(p * freq + time * octaveDrift(i));
    freq *= s.lacunarity;
    amp *= s.persistence;
  }
  return sum;
}

// fBm and its gradient (time 0): vec4(f, df/dx, df/dy, df/dz).
vec4 fbmD(vec3 p, Fbm s) {
  vec4 sum = vec4(0.0);
  float amp = 1.0, freq = s.frequency;
  for (int i = 0; i < MAX_OCTAVES; i++) {
    if (i >= s.octaves) break;
    vec4 n = improvedNoise3d(p * freq);
    sum += amp * vec4(n.x, n.yzw * freq);
    freq *= s.lacunarity;
    amp *= s.persistence;
  }
  return sum;
}

#endif
