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
#ifdef CLOUD_LAYER
// The layer (cloud.shape layer): a thin deck about the planet's centre (uCenter), from its base to
// its top radius; the terrain cuts through it (the march ends at the ground).
uniform vec2 uShell;
uniform float uBands;  // 0: the same coverage everywhere; 1: the climate's by latitude
// The weather's frame: the planet's spin plus the flow (src/noise/fbm.ts layerFlow), the angle
// about the planet's axis the noise is read at; the octaves drift within it.
uniform float uLayerTurn;
#endif

#ifdef MARCH_STATS
// Test instrumentation (tests/e2e/quality.spec.ts): noise evaluations skipped as empty space.
int skippedNoise = 0;
#endif

// The cumulus model, after Schneider (Nubis): the noise decides the silhouette and the box only
// bounds it. The cloud's fractal, in [0, 1], is remapped by coverage, so only its highest
// 1 - (1 - coverage) survives; a vertical profile shapes it (a flat base, tops that thin out);
// then a higher-frequency inverted Worley fBm erodes it: wisps where it thins near the base,
// billows on the tops.
uniform float uProfile;           // 0: a flat stratus sheet; 1: a tall cumulus
uniform float uErosion;           // the erosion's strength (0: none)
uniform float uErosionFrequency;  // its cells per unit
#include <cloud_erosion>
#ifdef BAKED_EROSION
uniform highp sampler3D uBakedErosion;
#endif

float remap(float v, float lo, float hi, float newLo, float newHi) {
  return newLo + (v - lo) * (newHi - newLo) / (hi - lo);
}

// The profile over the box's height h in [0, 1]: where the base and the top are, and how density
// falls toward the top (its shoulder). A stratus is a thin low sheet; a cumulus rises from a
// flat base almost to the top of the box and thins out over most of its height.
float heightProfile(float h) {
  float base = mix(0.3, 0.08, uProfile), top = mix(0.5, 0.98, uProfile);
  float x = (h - base) / (top - base);
  return smoothstep(0.0, 0.06, x) * (1.0 - smoothstep(mix(0.55, 0.15, uProfile), 1.0, x));
}

// Where p is across the cloud's height, 0 at the bottom and 1 at the top: the box's, or the shell's.
float heightFraction(vec3 p) {
#ifdef CLOUD_LAYER
  return (length(p) - uShell.x) / (uShell.y - uShell.x);
#else
  return 0.5 + 0.5 * p.y / uHalfSize.y;
#endif
}

#ifdef CLOUD_LAYER
#include <cloud_climate>
#endif

// The bounds: zero before the box's walls, so the box never shows, narrower toward a cumulus's top.
float bounds(vec3 q, float h) {
  float r = length(q.xz) / mix(1.0, 0.7, uProfile * h);
  return 1.0 - smoothstep(0.55, 0.95, r);
}

// The base noise as [0, 1]: the fractal standardised by its own mean and spread (measured on its
// float64 twin, src/noise/stats.ts), since the bases' and fractals' ranges differ.
uniform float uNoiseMean;
uniform float uNoiseSpread;

// The largest one octave can be, after the fractal shapes it: Perlin, simplex and two-point value
// noise stay within about 1.05, ridged and turbulence within 1; value noise's 4-point cubic
// overshoots its lattice values, up to 1.5 per axis. Worley's 2r - 1 is bounded by its largest
// distance: the own cell's point is in the cell (f1 ≤ √3, 3 or 1 by metric), the next nearest no
// further than a neighbour's (twice that); ridged squares 1 - |n|.
#if NOISE_BASIS == BASIS_VALUE && NOISE_INTERPOLATION == INTERP_CUBIC
const float OCTAVE_BOUND = 3.4;
#elif NOISE_BASIS == BASIS_GABOR
// Three standard deviations make 1; sparse impulses leave rare peaks past 2.
const float OCTAVE_BOUND = 3.0;
#elif NOISE_BASIS == BASIS_WORLEY
#if WORLEY_DISTANCE == WORLEY_MANHATTAN
const float WORLEY_REACH = 3.0;
#elif WORLEY_DISTANCE == WORLEY_CHEBYSHEV
const float WORLEY_REACH = 1.0;
#else
const float WORLEY_REACH = 1.7321;
#endif
const float WORLEY_BOUND = 2.0 * WORLEY_REACH * (WORLEY_RETURN == WORLEY_F1 ? 1.0 : 2.0) - 1.0;
const float OCTAVE_BOUND = max(WORLEY_BOUND, (WORLEY_BOUND - 1.0) * (WORLEY_BOUND - 1.0));
#else
const float OCTAVE_BOUND = 1.05;
#endif

// `threshold`: where, in [0, 1], the noise begins to make cloud. With uAdaptive the octaves stop
// once the ones left could not reach it (the sample is empty either way).
float baseNoise(vec3 p, int octaves, float threshold) {
  Fbm s = controlledFbm(octaves);
  if (s.warp != 0.0) p += vec3(s.warp * fbmSum(p, s));
  float floorValue = uAdaptive ? uNoiseMean + uNoiseSpread * (2.0 * threshold - 1.0) : -1e30;
  float f = fbmSumAbove(p, s, floorValue, OCTAVE_BOUND);
  return clamp(0.5 + 0.5 * (f - uNoiseMean) / uNoiseSpread, 0.0, 1.0);
}

// The erosion noise at p: it drifts with the base's first octave (the layer: with its weather), so
// the detail moves with the cloud.
float detailNoise(vec3 p) {
#ifdef CLOUD_LAYER
  vec3 s = p * uErosionFrequency;
#else
  vec3 s = (p + uOctaveOffset[0] / uFrequency) * uErosionFrequency;
#endif
#ifdef BAKED_EROSION
  return texture(uBakedErosion, s / float(EROSION_PERIOD)).r;
#else
  return erosionNoise(s, uSeed);
#endif
}

// Density at p, relative to the box centre. With uAdaptive, noise is skipped where the profile
// and bounds leave nothing for it to carve. The light march and the shadow map leave out the
// erosion (`eroded` false): fine detail barely changes the light that reaches a point, and it is
// the costliest noise.
float density(vec3 p, int octaves, bool eroded) {
  float h = heightFraction(p);
#ifdef CLOUD_LAYER
  // The layer has no walls: the profile across the shell is its only envelope.
  float envelope = heightProfile(h);
#else
  vec3 q = p / uHalfSize;
  float envelope = heightProfile(h) * bounds(q, h);
#endif
  if (uAdaptive && envelope <= 0.0) {
#ifdef MARCH_STATS
    skippedNoise++;
#endif
    return 0.0;
  }
#ifdef CLOUD_LAYER
  float coverage = bandedCoverage(p, uCoverage, uBands);
#else
  // Coverage thins toward the bounds, as a weather map would, so one cumulus stands in the middle.
  float r = length(q.xz);
  float coverage = uCoverage * (1.0 - 0.45 * r * r);
#endif
  // Coverage first: where the climate leaves none, no noise is read.
  if (coverage <= 0.0) return 0.0;
#ifdef CLOUD_LAYER
  // All of the layer's noise, the warp's too, in the weather's frame: it turns as one.
  vec3 n = nl_spinY(p, uLayerTurn);
#else
  vec3 n = p;
#endif
  float d = clamp(remap(baseNoise(n, octaves, 1.0 - coverage), 1.0 - coverage, 1.0, 0.0, 1.0), 0.0, 1.0) * envelope;
  if (d > 0.0 && eroded && uErosion > 0.0) {
    float detail = detailNoise(n);
    // Near the base the erosion takes the cells (leaving wisps between them), higher up the gaps
    // between them (leaving billows).
    float erode = mix(detail, 1.0 - detail, clamp(h * 4.0, 0.0, 1.0));
    d = clamp(remap(d, uErosion * erode, 1.0, 0.0, 1.0), 0.0, 1.0);
  }
  // The square root steepens density's rise from the silhouette inward, so edges are crisp.
  return uDensity * sqrt(d);
}

// Ray/box slab test, the ray relative to the box centre; x = entry, y = exit (y < x: miss).
vec2 intersectBox(vec3 ro, vec3 rd) {
  vec3 inv = 1.0 / rd;
  vec3 t0 = (-uHalfSize - ro) * inv, t1 = (uHalfSize - ro) * inv;
  vec3 lo = min(t0, t1), hi = max(t0, t1);
  return vec2(max(max(lo.x, lo.y), lo.z), min(min(hi.x, hi.y), hi.z));
}

// Ray/sphere about the centre, radius r; x = entry, y = exit (y < x: miss).
vec2 intersectSphere(vec3 ro, vec3 rd, float r) {
  float b = dot(ro, rd), c = dot(ro, ro) - r * r;
  float disc = b * b - c;
  if (disc < 0.0) return vec2(1e9, -1e9);
  float s = sqrt(disc);
  return vec2(-b - s, -b + s);
}

#endif
