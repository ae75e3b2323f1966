// The noise view (src/noise-view/explorer.ts): the slice z = uSliceZ through one object's noise, computed by
// the same fbm with that object's uniforms and defines, coloured, with the lattice's cell lines at
// the first octave's frequency. Variants:
//   STORED:      read the noise from uStored, the slice stored over one period (the lecture's
//                explicit noise), filtered bilinearly, instead of computing it;
//   STORE_SLICE: write the noise at uRegionOrigin + fragment × uRegionStep, one texel a fragment:
//                the stored slice, and the image exports (src/exports/image.ts);
//   STORE_ERROR: write |stored - computed| there, for the largest-error readout.
precision highp float;

#include <noise_controls>
#include <planet_palette>

uniform vec2 uResolution;
uniform vec2 uCentre;     // where the view's centre is drawn, in pixels: clear of the panels
uniform float uViewX;
uniform float uViewY;
uniform float uViewWidth;
uniform float uSliceZ;
uniform bool uLattice;
uniform int uColormap;   // 0 grey, 1 viridis, 2 the planet's palette
uniform int uSurface;    // 0 the slice z = uSliceZ, 1 the sphere of radius uSurfaceRadius, unrolled
uniform float uSurfaceRadius;
uniform int uLayer;      // 0 the noise, 1 the lattice hash alone: one random value a cell,
                         // 2 the basis minus the function COMPARE_BASIS names (src/noise-view/explorer.ts)
#if defined(STORED) || defined(STORE_ERROR)
uniform highp sampler2D uStored;
uniform float uStoredCells;   // the period, in lattice cells at the first octave's frequency
#endif
#ifdef CLIMATE_BANDS
// The cloud layer's sphere with its climate bands on: where its noise clears the banded coverage
// (the march's threshold, density.glsl) the view shows cloud, so the bands show as the deck has them.
#include <cloud_climate>
uniform float uCoverage;
uniform float uBands;
uniform float uNoiseMean;
uniform float uNoiseSpread;
#endif
#if defined(STORE_SLICE) || defined(STORE_ERROR)
uniform vec2 uRegionOrigin;
uniform float uRegionStep;
#endif

out vec4 fragColor;

#ifdef COMPARE_BASIS
// The built-in function the basis is compared with, at lattice coordinates q (src/custom).
float compared(vec3 q) {
#if COMPARE_BASIS == 0
  return improvedNoise3(q);
#elif COMPARE_BASIS == 1
  return valueNoise3(q, uSeed);
#elif COMPARE_BASIS == 2
  return simplexNoise3(q);
#else
  return worleyDistance3(q, uSeed);
#endif
}
#endif

float computed(vec3 p) {
  if (uLayer == 1) return nl_latticeValue(ivec3(floor(p * uFrequency)), uSeed);
#ifdef COMPARE_BASIS
  // The first octave's basis alone, against the built-in, both at the first octave's lattice.
  if (uLayer == 2) return basisNoise3(p * uFrequency, controlledFbm(1)) - compared(p * uFrequency);
#endif
  return fbm(p, controlledFbm(uOctaves));
}

#if defined(STORED) || defined(STORE_ERROR)
float stored(vec3 p) { return texture(uStored, p.xy * uFrequency / uStoredCells).r; }
#endif

// Viridis (matplotlib's perceptually uniform map) at nine stops, linearly between them.
const vec3 VIRIDIS[9] = vec3[9](
  vec3(0.267, 0.005, 0.329), vec3(0.278, 0.176, 0.482), vec3(0.231, 0.322, 0.545),
  vec3(0.173, 0.447, 0.557), vec3(0.129, 0.569, 0.549), vec3(0.157, 0.682, 0.502),
  vec3(0.369, 0.788, 0.384), vec3(0.678, 0.863, 0.188), vec3(0.992, 0.906, 0.145));

vec3 viridis(float t) {
  float x = clamp(t, 0.0, 1.0) * 8.0;
  int i = min(int(x), 7);
  return mix(VIRIDIS[i], VIRIDIS[i + 1], x - float(i));
}

vec3 colour(float v, vec3 p) {
  // A difference: black where the two agree, brighter the more they differ (0.01 already shows).
  if (uLayer == 2) return vec3(1.0, 0.62, 0.24) * min(1.0, sqrt(10.0 * abs(v)));
  if (uColormap == 1) return viridis(0.5 + 0.5 * v);
  if (uColormap == 2) {
    float wet;
    return planetAlbedo(v, normalize(p + vec3(0.0, 0.0, 1e-6)), wet);
  }
  return vec3(clamp(0.5 + 0.5 * v, 0.0, 1.0));
}

// The noise's point at view coordinates uv: on the slice, or with the sphere, uv as arc lengths
// on it: longitude from +z toward +x, latitude up (src/noise-view/explorer.ts unrollSphere). False beyond
// the poles, where the sphere has nothing.
bool surfacePoint(vec2 uv, out vec3 p) {
  p = vec3(uv, uSliceZ);
  if (uSurface == 0) return true;
  float lon = uv.x / uSurfaceRadius, lat = uv.y / uSurfaceRadius;
  if (abs(lat) > 1.5707963) return false;
  p = uSurfaceRadius * vec3(cos(lat) * sin(lon), sin(lat), cos(lat) * cos(lon));
  return true;
}

void main() {
  vec3 p;
#if defined(STORE_SLICE) || defined(STORE_ERROR)
  bool on = surfacePoint(uRegionOrigin + gl_FragCoord.xy * uRegionStep, p);
#ifdef STORE_SLICE
  // Alpha 0: no point there (an export's pixel beyond the poles).
  fragColor = on ? vec4(computed(p), 0.0, 0.0, 1.0) : vec4(0.0);
#else
  fragColor = vec4(abs(stored(p) - computed(p)), 0.0, 0.0, 1.0);
#endif
#else
  if (!surfacePoint(vec2(uViewX, uViewY) + (gl_FragCoord.xy - uCentre) * (uViewWidth / uResolution.x), p)) {
    fragColor = vec4(0.04, 0.04, 0.06, 1.0);
    return;
  }
#ifdef STORED
  float v = uLayer == 1 ? computed(p) : stored(p);
#else
  float v = computed(p);
#endif
  vec3 c = colour(v, p);
#ifdef CLIMATE_BANDS
  if (uLayer == 0) {
    float cover = 1.0 - bandedCoverage(p, uCoverage, uBands);
    c = 0.5 + 0.5 * (v - uNoiseMean) / uNoiseSpread > cover ? mix(c, vec3(1.0), 0.75) : c * 0.45;
  }
#endif
  if (uLattice && uSurface == 0) {
    // Lattice lines where p · frequency is whole, about a pixel wide; gone when cells are a few pixels.
    vec2 q = p.xy * uFrequency;
    float perPixel = uViewWidth / uResolution.x * uFrequency;
    vec2 d = abs(fract(q + 0.5) - 0.5) / perPixel;
    float line = (1.0 - smoothstep(0.5, 1.5, min(d.x, d.y))) * (1.0 - smoothstep(0.15, 0.3, perPixel));
    c = mix(c, vec3(1.0, 0.42, 0.1), 0.85 * line);
  }
  fragColor = vec4(c, 1.0);
#endif
}
