// Cloud: raymarch fBm density through the box. Beer–Lambert transmittance along the view ray,
// a short march toward the sun for self-shadowing, Henyey–Greenstein phase for the silver lining.
// The march stops at the planet's depth, so the planet hides the cloud and the cloud veils it.
precision highp float;

#include <noise_fbm>

uniform int uOctaves;
uniform float uPersistence;
uniform float uFrequency;
uniform float uLacunarity;
uniform float uWarp;
uniform int uSeed;
uniform float uDensity;
uniform float uCoverage;
uniform float uAnisotropy;
uniform float uSunlight;     // scales the sun's light on the cloud: low for a storm
uniform float uTime;

uniform vec3 uCenter;
uniform vec3 uHalfSize;
uniform vec3 uSunDirection;
uniform sampler2D uSceneDepth;
uniform mat4 uInverseViewProjection;
uniform vec2 uResolution;
uniform int uSteps;          // per ray, equal steps from box entry to box exit
uniform int uLightSteps;
uniform int uLightOctaves;   // octaves for the light march (its samples only shade)
uniform bool uAdaptive;      // jitter, early exit and empty-space skipping; off for Reference

in vec3 vWorld;
out vec4 fragColor;

const float PI = 3.14159265;
const int MAX_STEPS = 256;
const int MAX_LIGHT_STEPS = 16;

#ifdef MARCH_STATS
// Test instrumentation (tests/e2e/quality.spec.ts): noise evaluations skipped as empty space.
int skippedNoise = 0;
#endif

// The largest |fBm| can be, whatever the octaves (the sum is divided by its octave amplitudes):
// Perlin and two-point value noise stay within about 1.05, ridged and turbulence within 1; value
// noise's 4-point cubic overshoots its lattice values, up to 1.5 per axis.
#if NOISE_BASIS == BASIS_VALUE && NOISE_INTERPOLATION == INTERP_CUBIC
const float FBM_BOUND = 3.4;
#else
const float FBM_BOUND = 1.05;
#endif

// Density at p, relative to the box centre: an ellipsoid whose surface fBm eats into.
// Where even FBM_BOUND of noise could not make density, skip the noise.
float density(vec3 p, int octaves) {
  vec3 q = p / uHalfSize;
  // A cumulus: round on top, flattened underneath.
  float body = (1.0 - smoothstep(0.25, 1.0, length(q))) * smoothstep(-0.8, -0.35, q.y);
  // Zero before the box walls, so the proxy's faces never show.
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
  float n = fbm(p, Fbm(octaves, uPersistence, uLacunarity, uFrequency, uWarp, uSeed), uTime);
  return uDensity * walls * smoothstep(0.0, 0.35, base + reach * n);
}

float henyeyGreenstein(float cosTheta, float g) {
  float g2 = g * g;
  return (1.0 - g2) / (4.0 * PI * pow(max(1.0 + g2 - 2.0 * g * cosTheta, 1e-4), 1.5));
}

// Ray/box slab test; x = entry, y = exit (y < x: miss).
vec2 intersectBox(vec3 ro, vec3 rd) {
  vec3 inv = 1.0 / rd;
  vec3 t0 = (-uHalfSize - ro) * inv, t1 = (uHalfSize - ro) * inv;
  vec3 lo = min(t0, t1), hi = max(t0, t1);
  return vec2(max(max(lo.x, lo.y), lo.z), min(min(hi.x, hi.y), hi.z));
}

// Distance along the ray to whatever the opaque pass drew at this pixel.
float sceneDistance(vec3 ro, vec3 rd) {
  vec2 uv = gl_FragCoord.xy / uResolution;
  float depth = texture(uSceneDepth, uv).r;
  if (depth >= 1.0) return 1e9;
  vec4 h = uInverseViewProjection * vec4(vec3(uv, depth) * 2.0 - 1.0, 1.0);
  return dot(h.xyz / h.w - uCenter - ro, rd);
}

// Per-pixel start offset: trades step banding for fine grain. A fixed function of the pixel, so
// frames at one time repeat. Interleaved gradient noise: even, and cheap.
float jitter() {
  return fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715))));
}

void main() {
  vec3 ro = cameraPosition - uCenter;
  vec3 rd = normalize(vWorld - cameraPosition);
  vec2 box = intersectBox(ro, rd);
  box.x = max(box.x, 0.0);
  float tEnd = min(box.y, sceneDistance(ro, rd));
  if (tEnd <= box.x) discard;

  vec3 sun = normalize(uSunDirection);
  // Two lobes: the forward one (silver lining) set by the slider, and a little back-scatter.
  float cosTheta = dot(rd, sun);
  float phase = mix(henyeyGreenstein(cosTheta, -0.25), henyeyGreenstein(cosTheta, uAnisotropy), 0.7);
  float dt = (box.y - box.x) / float(uSteps);
  float lightDt = 0.8 * length(uHalfSize) / float(uLightSteps);

  vec3 sunColor = vec3(1.0, 0.95, 0.85) * 30.0 * uSunlight;
  vec3 ambient = vec3(0.35, 0.45, 0.65) * 0.15;
  vec3 light = vec3(0.0);
  float transmittance = 1.0;
  float start = uAdaptive ? jitter() : 0.5;
  int marched = 0;
  for (int i = 0; i < MAX_STEPS; i++) {
    // From the entry each time, not summed step by step: no drift past the exit on grazing rays.
    float t = box.x + dt * (start + float(i));
    if (i >= uSteps || t >= tEnd) break;
    if (uAdaptive && transmittance < 0.01) break;
    marched++;
    vec3 p = ro + rd * t;
    float sigma = density(p, uOctaves);
    if (sigma > 0.0) {
      float shadow = 0.0;
      for (int j = 0; j < MAX_LIGHT_STEPS; j++) {
        if (j >= uLightSteps) break;
        shadow += density(p + sun * lightDt * (float(j) + 0.5), uLightOctaves);
      }
      vec3 inscatter = sunColor * phase * exp(-shadow * lightDt) + ambient * (0.4 + 0.6 * clamp(p.y / uHalfSize.y + 0.5, 0.0, 1.0));
      float stepT = exp(-sigma * dt);
      // Scattering integrated exactly over the step, so thin and thick steps both conserve energy.
      light += transmittance * (1.0 - stepT) * inscatter;
      transmittance *= stepT;
    }
  }
#ifdef MARCH_STATS
  // What the march did, in place of the colour: samples, skipped noise, start offset in steps.
  fragColor = vec4(float(marched), float(min(skippedNoise, 255)), start * 255.0, 255.0) / 255.0;
  return;
#endif
  float alpha = 1.0 - transmittance;
  if (alpha < 0.002) discard;
  // A soft shoulder keeps the sunlit side from clipping to flat white. Output is premultiplied.
  vec3 mapped = 1.0 - exp(-1.3 * light / max(alpha, 1e-4));
  fragColor = vec4(pow(mapped, vec3(1.0 / 2.2)) * alpha, alpha);
}
