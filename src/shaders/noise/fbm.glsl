// Fractal sums over any of the six bases (below). Octave i has amplitude persistence^i at frequency
// frequency * lacunarity^i, and the sum is divided by the sum of those amplitudes, so its range
// is the basis's whatever the octaves and persistence (as most noise tools do): the planet's
// Amplitude stays a fraction of its radius. Octaves is a uniform loop bound, so a slider never
// recompiles.
//   fractal 0 fBm:        sum a_i n_i
//   fractal 1 ridged:     sum a_i (1 - |n_i|)^2   (sharp crests where the noise crosses zero)
//   fractal 2 turbulence: sum a_i |n_i|           (creases where it crosses zero)
//   warp k:  f(p + k f(p)), the lecture's perturbation (k = 0: none).
// Basis (0 Perlin and 2 simplex, seeded through Perlin's tables; 1 value noise, 3 Worley and
// 4 Gabor, seeded through Fbm.seed; 5 the user's own userNoise, src/custom) and fractal
// type are the defines NOISE_BASIS and NOISE_FRACTAL, for the reason value.glsl gives.
// Mirrors src/noise/fbm.ts.
#ifndef NOISE_FBM
#define NOISE_FBM

#include <noise_perlin>
#include <noise_value>
#include <noise_simplex>
#include <noise_worley>
#include <noise_gabor>

const int MAX_OCTAVES = 10;
#define BASIS_PERLIN 0
#define BASIS_VALUE 1
#define BASIS_SIMPLEX 2
#define BASIS_WORLEY 3
#define BASIS_GABOR 4
#define BASIS_CUSTOM 5
#define FRACTAL_FBM 0
#define FRACTAL_RIDGED 1
#define FRACTAL_TURBULENCE 2
#ifndef NOISE_BASIS
#define NOISE_BASIS BASIS_PERLIN
#endif
#ifndef NOISE_FRACTAL
#define NOISE_FRACTAL FRACTAL_FBM
#endif

struct Fbm {
  int octaves;
  float persistence;
  float lacunarity;
  float frequency;
  float warp;
  int seed;
};

// Each octave's offset in its own lattice (src/noise/fbm.ts octaveOffset, set each frame by what
// moves); GL's default, zero, for whatever does not.
uniform vec3 uOctaveOffset[MAX_OCTAVES];

#ifdef OCTAVE_SPIN
// The cloud layer (src/cloud): instead of sliding, each octave turns about the planet's axis by its
// own drift angle (src/noise/fbm.ts octaveSpin), so its features drift along the lines of
// latitude, with no seam and no pole.
uniform float uOctaveSpin[MAX_OCTAVES];
vec3 nl_spinY(vec3 p, float angle) {
  float c = cos(angle), s = sin(angle);
  return vec3(c * p.x - s * p.z, p.y, s * p.x + c * p.z);
}
vec3 nl_octavePoint(vec3 p, int i, float freq) { return nl_spinY(p, uOctaveSpin[i]) * freq; }
#else
vec3 nl_octavePoint(vec3 p, int i, float freq) { return p * freq + uOctaveOffset[i]; }
#endif

// Octave i's frequency (src/noise/fbm.ts octaveFrequency): with TILE_OCTAVES (a period is set) a
// whole multiple of the first's, so every octave repeats within the first octave's period.
float octaveFrequency(Fbm s, float multiple) {
#ifdef TILE_OCTAVES
  return s.frequency * max(1.0, floor(multiple + 0.5));
#else
  return s.frequency * multiple;
#endif
}

#if NOISE_BASIS == BASIS_CUSTOM
// The user's function, appended after main by src/gpu/user-code.ts (setUserCode).
float userNoise(vec3 p);
// Never set, so 0: the loop below runs 6 + 0 times, a count the compiler cannot see, so it keeps
// the loop and compiles the user's function twice, not seven times (a software renderer compiles
// a long shader for minutes).
uniform int uTapsExtra;
// No analytic gradient: central differences, a step well under any lattice cell.
vec4 userNoise3d(vec3 p) {
  const float h = 1e-3;
  vec3 g = vec3(0.0);
  for (int k = 0; k < 6 + uTapsExtra; k++) {
    int axis = k / 2;
    float side = k % 2 == 0 ? 1.0 : -1.0;
    vec3 e = vec3(0.0);
    e[axis] = side * h;
    g[axis] += side * userNoise(p + e);
  }
  return vec4(userNoise(p), g / (2.0 * h));
}
#endif

vec4 basisNoise3d(vec3 p, Fbm s) {
#if NOISE_BASIS == BASIS_CUSTOM
  return userNoise3d(p);
#elif NOISE_BASIS == BASIS_VALUE
  return valueNoise3d(p, s.seed);
#elif NOISE_BASIS == BASIS_SIMPLEX
  return simplexNoise3d(p);
#elif NOISE_BASIS == BASIS_WORLEY
  return worleyNoise3d(p, s.seed);
#elif NOISE_BASIS == BASIS_GABOR
  return gaborNoise3d(p, s.seed);
#else
  return improvedNoise3d(p);
#endif
}

#ifdef BAKED_NOISE
#include <noise_baked>
#endif

float basisNoise3(vec3 p, Fbm s) {
#if defined(BAKED_NOISE)
  return bakedNoise(p);
#elif NOISE_BASIS == BASIS_CUSTOM
  return userNoise(p);
#elif NOISE_BASIS == BASIS_VALUE
  return valueNoise3(p, s.seed);
#elif NOISE_BASIS == BASIS_SIMPLEX
  return simplexNoise3(p);
#elif NOISE_BASIS == BASIS_WORLEY
  return worleyNoise3(p, s.seed);
#elif NOISE_BASIS == BASIS_GABOR
  return gaborNoise3(p, s.seed);
#else
  return improvedNoise3(p);
#endif
}

// One octave's contribution, shaped by the fractal type, with its gradient.
vec4 shapeOctave(vec4 n) {
#if NOISE_FRACTAL == FRACTAL_FBM
  return n;
#else
  float sg = n.x < 0.0 ? -1.0 : 1.0;
  float a = abs(n.x);
#if NOISE_FRACTAL == FRACTAL_TURBULENCE
  return vec4(a, sg * n.yzw);
#else
  return vec4((1.0 - a) * (1.0 - a), -2.0 * (1.0 - a) * sg * n.yzw);
#endif
#endif
}

float shapeOctave(float n) {
#if NOISE_FRACTAL == FRACTAL_FBM
  return n;
#elif NOISE_FRACTAL == FRACTAL_TURBULENCE
  return abs(n);
#else
  return (1.0 - abs(n)) * (1.0 - abs(n));
#endif
}

// The fractal sum, stopping as soon as the octaves left, each at most octaveBound in size, can no
// longer lift it above `floorValue`: then it returns what it has, which is below that. The cloud
// skips most of its empty space this way; fbmSum never stops early.
float fbmSumAbove(vec3 p, Fbm s, float floorValue, float octaveBound) {
  float norm = 0.0, amp = 1.0;
  for (int i = 0; i < MAX_OCTAVES; i++) {
    if (i >= s.octaves) break;
    norm += amp;
    amp *= s.persistence;
  }
  float sum = 0.0, left = norm, multiple = 1.0;
  amp = 1.0;
  for (int i = 0; i < MAX_OCTAVES; i++) {
    if (i >= s.octaves) break;
    sum += amp * shapeOctave(basisNoise3(nl_octavePoint(p, i, octaveFrequency(s, multiple)), s));
    left -= amp;
    if (sum + left * octaveBound < floorValue * norm) break;
    multiple *= s.lacunarity;
    amp *= s.persistence;
  }
  return sum / norm;
}

float fbmSum(vec3 p, Fbm s) { return fbmSumAbove(p, s, -1e30, 0.0); }

vec4 fbmSumD(vec3 p, Fbm s) {
  vec4 sum = vec4(0.0);
  float norm = 0.0, amp = 1.0, multiple = 1.0;
  for (int i = 0; i < MAX_OCTAVES; i++) {
    if (i >= s.octaves) break;
    float freq = octaveFrequency(s, multiple);
    vec4 n = shapeOctave(basisNoise3d(p * freq, s));
    sum += amp * vec4(n.x, n.yzw * freq);
    norm += amp;
    multiple *= s.lacunarity;
    amp *= s.persistence;
  }
  return sum / norm;
}

float fbm(vec3 p, Fbm s) {
  if (s.warp != 0.0) p += vec3(s.warp * fbmSum(p, s));
  return fbmSum(p, s);
}

// fBm and its gradient (still): vec4(f, df/dx, df/dy, df/dz). With warp, the chain rule:
// grad f(q(p)) = grad F + k grad w (1 . grad F), where q = p + k w(p) (1, 1, 1).
vec4 fbmD(vec3 p, Fbm s) {
  if (s.warp == 0.0) return fbmSumD(p, s);
  vec4 w = fbmSumD(p, s);
  vec4 f = fbmSumD(p + vec3(s.warp * w.x), s);
  return vec4(f.x, f.yzw + s.warp * w.yzw * (f.y + f.z + f.w));
}

#endif
