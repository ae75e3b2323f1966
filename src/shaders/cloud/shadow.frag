// The cloud's shadow, seen from the sun: each texel marches one ray along the sunlight through
// the box (or the layer's shell) and keeps what the planet needs to shade any point on it (a "Beer shadow map"): the
// depth where the cloud begins, its mean extinction beyond, and the whole optical depth. The
// planet's transmittance at depth d is then exp(-min(total, mean * (d - front))).
precision highp float;

#include <cloud_density>

uniform vec3 uShadowRight;    // the map's axes: right, up, and toward the sun
uniform vec3 uShadowUp;
uniform vec3 uShadowToSun;
uniform float uShadowRadius;  // half the map's width, and half the depth it spans
uniform int uShadowSteps;
uniform int uShadowOctaves;

in vec2 vUv;
out vec4 fragColor;

const int MAX_SHADOW_STEPS = 64;

void main() {
  vec2 xy = (vUv * 2.0 - 1.0) * uShadowRadius;
  // From the sun's side of the box, away from the sun.
  vec3 origin = uShadowRight * xy.x + uShadowUp * xy.y + uShadowToSun * uShadowRadius;
#ifdef CLOUD_LAYER
  // The layer: only the shell's sunward crossing, down to its base. The ground lies below it, and
  // what lies beyond the planet is in the planet's own shadow.
  vec2 outer = intersectSphere(origin, -uShadowToSun, uShell.y), inner = intersectSphere(origin, -uShadowToSun, uShell.x);
  float t0 = outer.x, span = outer.y > outer.x ? (inner.y > inner.x ? inner.x : outer.y) - t0 : 0.0;
#else
  float t0 = 0.0, span = 2.0 * uShadowRadius;
#endif
  float dt = span / float(uShadowSteps);
  float front = -1.0, back = 0.0, tau = 0.0;
  for (int i = 0; i < MAX_SHADOW_STEPS; i++) {
    if (i >= uShadowSteps || span <= 0.0) break;
    float t = t0 + dt * (float(i) + 0.5);
    float sigma = density(origin - uShadowToSun * t, uShadowOctaves, false);
    if (sigma > 0.0) {
      if (front < 0.0) front = t - 0.5 * dt;
      back = t + 0.5 * dt;
      tau += sigma * dt;
    }
  }
  // A texel with no cloud keeps front 0 with no extinction: filtered beside a cloudy one it halves
  // that one's shadow, where a far front would cut it off at the texel's edge.
  fragColor = front < 0.0 ? vec4(0.0) : vec4(front, tau / max(back - front, 1e-3), tau, 1.0);
}
