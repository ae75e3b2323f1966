// Detail erosion, as in Perlin–Worley cloud noise: an inverted Worley fBm (1 - F1: round cells,
// brightest at their feature points) at a higher frequency than the cloud's base noise. It
// repeats every EROSION_PERIOD cells, so it bakes into a small tileable texture (src/cloud/bake.ts);
// the march and the bake call the same function.
#ifndef CLOUD_EROSION
#define CLOUD_EROSION

#include <noise_worley>

// EROSION_PERIOD, the cells it repeats after, is a define from src/cloud/bake.ts.
const int EROSION_OCTAVES = 3;

// 1 - F1 (euclidean, fully jittered), over cells wrapped every `period`; in [0, 1].
float invertedWorley(vec3 p, int period, int seed) {
  vec3 cell = floor(p);
  vec3 f = p - cell;
  ivec3 c = ivec3(cell);
  float nearest = 1.0;
  for (int k = -1; k <= 1; k++) {
    for (int j = -1; j <= 1; j++) {
      for (int i = -1; i <= 1; i++) {
        ivec3 o = ivec3(i, j, k), n = c + o;
        ivec3 wrapped = n - period * ivec3(floor(vec3(n) / float(period)));
        vec3 d = f - (vec3(o) + nl_featurePoint(wrapped, seed));
        nearest = min(nearest, dot(d, d));
      }
    }
  }
  return 1.0 - sqrt(nearest);
}

// EROSION_OCTAVES octaves of it at frequencies 1, 2, 4 (whole multiples, so the sum keeps the
// period), amplitudes 1, 1/2, 1/4, normalised to [0, 1].
float erosionNoise(vec3 s, int seed) {
  float sum = 0.0, amp = 1.0, norm = 0.0;
  int scale = 1;
  for (int i = 0; i < EROSION_OCTAVES; i++) {
    sum += amp * invertedWorley(s * float(scale), EROSION_PERIOD * scale, seed + 101 * i);
    norm += amp;
    amp *= 0.5;
    scale *= 2;
  }
  return sum / norm;
}

#endif
