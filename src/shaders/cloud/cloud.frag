// Cloud march: Beer–Lambert transmittance along the view ray through the density field, a short
// march toward the sun at each sample, and Wrenninge's octaves of multiple scattering on it.
// Drawn as a fullscreen pass. It marches every pixel (stride 1), or, with temporal reuse, one
// pixel of each stride × stride block: this fragment's pixel is its block's corner plus the
// block's place in the cycle (cycle.glsl), and resolve.frag fills in the rest. Either way a
// pixel's value depends on its pixel, the camera and the time only, so the partial marches add up
// to the full one exactly.
// The march stops at the planet's depth, so the planet hides the cloud and the cloud veils it.
precision highp float;

#include <cloud_density>
#include <cloud_cycle>

uniform float uAnisotropy;
uniform float uSunlight;     // scales the sun's light on the cloud: low for a storm
uniform int uMultiScatter;   // octaves of scattering, 1 = single
uniform float uPowder;

uniform vec3 uSunDirection;
uniform sampler2D uSceneDepth;
uniform mat4 uInverseViewProjection;
uniform vec2 uResolution;    // the cloud target's, in pixels
uniform int uSteps;          // per ray, equal steps from box entry to box exit
uniform int uLightSteps;
uniform int uLightOctaves;   // octaves for the light march (its samples only shade)
uniform float uLimbChord;    // the layer: the longest path through the shell, at the limb
uniform bool uPlanetShadow;  // the layer: the planet is shown, and shades it

layout(location = 0) out vec4 fragColor;  // premultiplied
layout(location = 1) out vec4 fragDepth;  // x: the light-weighted distance from the camera; y: it times the opacity; z: the opacity

const float PI = 3.14159265;
const int MAX_STEPS = 256;
const int MAX_LIGHT_STEPS = 16;
const int MAX_SCATTER_OCTAVES = 8;
// Ambient light: the sky above the cloud, and the planet's lit face below it bouncing sunlight.
const vec3 SKY = vec3(0.35, 0.45, 0.65) * 0.2;
const vec3 PLANET_ALBEDO = vec3(0.22, 0.27, 0.2);
// The powder term's depth scale: how much cloud it takes before in-scattered light builds up.
const float POWDER_DEPTH = 0.1;
// Exposure of the tone curve, set for the default four scattering octaves: lower than single
// scattering would want, so their extra light still shades instead of clipping to white.
const float EXPOSURE = 0.35;
// The planet's shadow edge on the layer, as a share of the shell's thickness.
const float SHADOW_SOFTNESS = 0.3;

float henyeyGreenstein(float cosTheta, float g) {
  float g2 = g * g;
  return (1.0 - g2) / (4.0 * PI * pow(max(1.0 + g2 - 2.0 * g * cosTheta, 1e-4), 1.5));
}

// Two lobes: the forward one (silver lining) set by the slider, and a little back-scatter;
// `scale` narrows both for the higher scattering octaves.
float phase(float cosTheta, float scale) {
  return mix(henyeyGreenstein(cosTheta, -0.25 * scale), henyeyGreenstein(cosTheta, uAnisotropy * scale), 0.7);
}

// Distance along the ray to whatever the opaque pass drew at this pixel.
float sceneDistance(vec2 pixel, vec3 ro, vec3 rd) {
  vec2 uv = pixel / uResolution;
  float depth = texture(uSceneDepth, uv).r;
  if (depth >= 1.0) return 1e9;
  vec4 h = uInverseViewProjection * vec4(vec3(uv, depth) * 2.0 - 1.0, 1.0);
  return dot(h.xyz / h.w - uCenter - ro, rd);
}

// The sunlight the planet leaves at p. The layer beyond the terminator sees the sun only over the
// planet's edge, through the air below the layer, which the march does not hold: the shadow is
// cast by the planet with that air, a sphere out to the layer's base, so its base darkens at the
// terminator and its tops a little further on, as sunset lights them. The box has none.
float planetShadow(vec3 p, vec3 sun) {
#ifdef CLOUD_LAYER
  if (!uPlanetShadow) return 1.0;
  vec3 q = uCenter + p;
  float b = dot(q, sun);
  float edge = uShell.x, soft = SHADOW_SOFTNESS * (uShell.y - uShell.x);
  return b >= 0.0 ? 1.0 : smoothstep((edge - soft) * (edge - soft), edge * edge, dot(q, q) - b * b);
#else
  return 1.0;
#endif
}

// Per-pixel start offset: trades step banding for fine grain. A fixed function of the pixel, so
// frames at one time repeat. Interleaved gradient noise: even, and cheap.
float jitter(vec2 pixel) {
  return fract(52.9829189 * fract(dot(pixel, vec2(0.06711056, 0.00583715))));
}

void main() {
  vec2 pixel = marchedPixel(ivec2(gl_FragCoord.xy), uResolution);
  vec4 far = uInverseViewProjection * vec4(pixel / uResolution * 2.0 - 1.0, 1.0, 1.0);
  vec3 ro = cameraPosition - uCenter;
  vec3 rd = normalize(far.xyz / far.w - cameraPosition);
  float tScene = sceneDistance(pixel, ro, rd);
  // The march covers up to two segments of the ray, [a0, a0 + lenA] and [b0, b0 + lenB], with
  // equal steps over their joint length; it stops at the scene's depth.
#ifdef CLOUD_LAYER
  // The deck: in through the top and down to the base; a ray that passes the base without meeting
  // the ground (near the limb) goes on through the far side of the deck. Both segments end at the
  // ground, so the steps go where cloud can be, and the peaks that rise through the deck cut it.
  vec2 outer = intersectSphere(ro, rd, uShell.y), inner = intersectSphere(ro, rd, uShell.x);
  float a0 = max(outer.x, 0.0);
  bool through = inner.y > inner.x && inner.y < tScene;
  float lenA = min(inner.y > inner.x && inner.x > 0.0 ? inner.x : outer.y, tScene) - a0;
  float b0 = through ? max(inner.y, 0.0) : outer.y;
  float lenB = through ? min(outer.y, tScene) - b0 : 0.0;
  if (outer.y <= outer.x || outer.y <= 0.0) lenA = lenB = 0.0;
  lenA = max(lenA, 0.0);
  lenB = max(lenB, 0.0);
  float span = lenA + lenB;
  // Steps where density can be: Reference's uSteps whatever the ray; the adaptive levels give a
  // ray its share of them by its length in the shell, the limb's chord being the longest.
  int steps = uAdaptive ? int(clamp(ceil(float(uSteps) * span / uLimbChord), float(uSteps / 4), float(uSteps))) : uSteps;
#else
  vec2 box = intersectBox(ro, rd);
  float a0 = max(box.x, 0.0), lenA = box.y - a0, b0 = box.y, lenB = 0.0, span = lenA;
  int steps = uSteps;
#endif
  float tEnd = min(lenB > 0.0 ? b0 + lenB : a0 + lenA, tScene);
  fragDepth = vec4(0.0);
  if (span <= 0.0 || tEnd <= a0) {
    fragColor = vec4(0.0);
    return;
  }

  vec3 sun = normalize(uSunDirection);
  float cosTheta = dot(rd, sun);
  // Octave k scatters c^k as forward, sees a^k of the optical depth and adds b^k of the light.
  float phases[MAX_SCATTER_OCTAVES];
  float c = 1.0;
  for (int k = 0; k < MAX_SCATTER_OCTAVES; k++) {
    phases[k] = phase(cosTheta, c);
    c *= MS_ECCENTRICITY;
  }
  float dt = span / float(steps);
  // The light march's steps grow with the square of the distance: in dense cloud the light is
  // decided within the first few tenths of a unit, where the short steps are, so a few steps
  // agree with many.
#ifdef CLOUD_LAYER
  float lightLength = 3.0 * (uShell.y - uShell.x);
#else
  float lightLength = 0.8 * length(uHalfSize);
#endif
  float lightSteps = float(uLightSteps);

  vec3 sunColor = vec3(1.0, 0.95, 0.85) * 30.0 * uSunlight;
  vec3 light = vec3(0.0);
  float transmittance = 1.0, depthSum = 0.0, weightSum = 0.0;
  float start = uAdaptive ? jitter(pixel) : 0.5;
  int marched = 0;
  for (int i = 0; i < MAX_STEPS; i++) {
    // From the entry each time, not summed step by step: no drift past the exit on grazing rays.
    float along = dt * (start + float(i));
    float t = along < lenA ? a0 + along : b0 + (along - lenA);
    if (i >= steps || t >= tEnd) break;
    if (uAdaptive && transmittance < 0.01) break;
    marched++;
    vec3 p = ro + rd * t;
    float sigma = density(p, uOctaves, true);
    if (sigma > 0.0) {
      float lit = planetShadow(p, sun);
      float tau = 0.0;
      for (int j = 0; j < MAX_LIGHT_STEPS; j++) {
        if (j >= uLightSteps || lit == 0.0) break;
        float a0 = float(j) / lightSteps, a1 = float(j + 1) / lightSteps, am = (float(j) + 0.5) / lightSteps;
        tau += density(p + sun * (lightLength * am * am), uLightOctaves, false) * lightLength * (a1 * a1 - a0 * a0);
      }
      float direct = 0.0, a = 1.0, b = 1.0;
      for (int k = 0; k < MAX_SCATTER_OCTAVES; k++) {
        if (k >= uMultiScatter) break;
        direct += b * phases[k] * exp(-a * tau);
        a *= MS_ATTENUATION;
        b *= MS_CONTRIBUTION;
      }
      // Powder: light scattered in needs cloud to scatter in, so thin edges stay darker.
      direct *= mix(1.0, 1.0 - exp(-2.0 * sigma * POWDER_DEPTH), uPowder) * lit;
      vec3 up = normalize(uCenter + p);
      float h = clamp(heightFraction(p), 0.0, 1.0);
      float day = max(dot(up, sun), 0.0);
#ifdef CLOUD_LAYER
      // The sky's light fades out across the terminator: the night side's air is dark too.
      float twilight = smoothstep(-0.25, 0.15, dot(up, sun));
#else
      float twilight = 1.0;
#endif
      vec3 ambient = SKY * (0.15 + 0.85 * h) * (0.3 + 0.7 * day) * twilight + PLANET_ALBEDO * sunColor * (0.004 * (1.0 - h) * day);
      vec3 inscatter = sunColor * direct + ambient;
      float stepT = exp(-sigma * dt);
      // Scattering integrated exactly over the step, so thin and thick steps both conserve energy.
      float w = transmittance * (1.0 - stepT);
      light += w * inscatter;
      depthSum += w * t;
      weightSum += w;
      transmittance *= stepT;
    }
  }
  float alpha = 1.0 - transmittance;
  // Where the ray found no cloud, the middle of the box stands in for its depth. y and z: the
  // depth weighted by the opacity, and the opacity, so that a filtered read can weigh the
  // samples that hold cloud (resolve.frag).
  float depth = weightSum > 1e-4 ? depthSum / weightSum : a0 + 0.5 * lenA;
  fragDepth = vec4(depth, depth * (1.0 - transmittance), 1.0 - transmittance, 1.0);
#ifdef MARCH_STATS
  // What the march did, in place of the colour: samples, skipped noise, start offset in steps, and
  // which pixel of its block it marched (1 + x + 4y).
  ivec2 inBlock = marchedIn(ivec2(gl_FragCoord.xy));
  fragColor = vec4(float(marched), float(min(skippedNoise, 255)), start * 255.0, float(1 + inBlock.x + 4 * inBlock.y)) / 255.0;
  return;
#endif
  if (alpha < 0.002) {
    fragColor = vec4(0.0);
    return;
  }
  // A soft shoulder keeps the sunlit side from clipping to flat white. Output is premultiplied.
  vec3 mapped = 1.0 - exp(-EXPOSURE * light / max(alpha, 1e-4));
  fragColor = vec4(pow(mapped, vec3(1.0 / 2.2)) * alpha, alpha);
}
