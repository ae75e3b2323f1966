// Sparse Gabor convolution noise (Lagae et al. 2009): a Poisson number of impulses per lattice
// cell (mean uGaborImpulses, Knuth's draw against uGaborThreshold = e^-λ, in float32 on both
// sides), each with a random weight in [-1, 1] and the kernel exp(-π a² |d|²) cos(2π F0 ω·d);
// the 27 cells around p are summed. ω is random per impulse (GABOR_DIRECTIONS isotropic), or
// uGaborDirection. With its analytic gradient; divided by uGaborScale (three standard deviations,
// computed in src/noise/gabor.ts). Mirrors src/noise/gabor.ts. With NOISE_PERIOD it tiles.
#ifndef NOISE_GABOR
#define NOISE_GABOR

#include <noise_hash>
#include <noise_value>

uniform float uGaborFrequency;   // F0, cycles per lattice unit
uniform float uGaborBandwidth;   // a
uniform float uGaborThreshold;   // e^-λ, rounded to float32 on the CPU
uniform float uGaborScale;
uniform vec3 uGaborDirection;    // ω when anisotropic

const int MAX_IMPULSES = 32;
#define GABOR_ISOTROPIC 0
#define GABOR_ANISOTROPIC 1
#ifndef GABOR_DIRECTIONS
#define GABOR_DIRECTIONS GABOR_ISOTROPIC
#endif
const uint GABOR_STRIDE = 0x27d4eb2du;

// cos(2π c) from the accurate cos(π t) on [0, 1] (value.glsl): the built-in may be off by 3e-4.
float nl_cos2pi(float c) {
  float u = 2.0 * (c - floor(c));
  return nl_cosPi(u <= 1.0 ? u : 2.0 - u);
}

vec4 gaborNoise3d(vec3 p, int seed) {
  vec3 cell = floor(p);
  vec3 f = p - cell;
  ivec3 c = ivec3(cell);
  float a2 = 3.14159265358979 * uGaborBandwidth * uGaborBandwidth;
  vec4 sum = vec4(0.0);
  for (int k = -1; k <= 1; k++) {
    for (int j = -1; j <= 1; j++) {
      for (int i = -1; i <= 1; i++) {
        // The cell's random numbers: its lattice bits plus a counter, hashed.
        uint base = nl_latticeBits(c + ivec3(i, j, k), seed);
        uint counter = 0u;
#define GABOR_NEXT (float(integerHashBits(base + (++counter) * GABOR_STRIDE)) / 2147483648.0)
        float product = GABOR_NEXT;
        for (int n = 0; n < MAX_IMPULSES; n++) {
          if (!(product > uGaborThreshold)) break;
          float ux = GABOR_NEXT, uy = GABOR_NEXT, uz = GABOR_NEXT;
          vec3 d = f - (vec3(i, j, k) + vec3(ux, uy, uz));
          float w = 2.0 * GABOR_NEXT - 1.0;
          vec3 omega = uGaborDirection;
#if GABOR_DIRECTIONS == GABOR_ISOTROPIC
          float z = 2.0 * GABOR_NEXT - 1.0, phi = GABOR_NEXT;
          float r = sqrt(max(0.0, 1.0 - z * z));
          omega = vec3(r * nl_cos2pi(phi), r * nl_cos2pi(phi - 0.25), z);
#endif
          float gauss = exp(-a2 * dot(d, d));
          float phase = uGaborFrequency * dot(omega, d);
          float cs = nl_cos2pi(phase), sn = nl_cos2pi(phase - 0.25);
          float g = w * gauss;
          sum += g * vec4(cs, -2.0 * a2 * d * cs - 6.28318530717959 * uGaborFrequency * omega * sn);
          product *= GABOR_NEXT;
        }
#undef GABOR_NEXT
      }
    }
  }
  return sum / uGaborScale;
}

float gaborNoise3(vec3 p, int seed) { return gaborNoise3d(p, seed).x; }

#endif
