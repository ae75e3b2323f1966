// Planet colour from the noise height, lit by the sun with the rebuilt normal.
precision highp float;

#include <planet_palette>
uniform vec3 uSunDirection;

// The cloud's shadow map (shadow.frag), in the sun's frame around the cloud's centre.
uniform sampler2D uCloudShadow;
uniform bool uCloudShadows;
uniform vec3 uCloudCenter;
uniform vec3 uShadowRight;
uniform vec3 uShadowUp;
uniform vec3 uShadowToSun;
uniform float uShadowRadius;

in vec3 vNormal;
in vec3 vSurface;
in vec3 vWorld;
in float vHeight;

#include <planet_albedo>

out vec4 fragColor;

// Sunlight left after the cloud: the map gives where the cloud begins along the sun's ray, its
// mean extinction and its whole optical depth.
float cloudShadow(vec3 world) {
  if (!uCloudShadows) return 1.0;
  vec3 q = world - uCloudCenter;
  vec2 uv = vec2(dot(q, uShadowRight), dot(q, uShadowUp)) / uShadowRadius * 0.5 + 0.5;
  if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) return 1.0;
  vec3 s = texture(uCloudShadow, uv).xyz;
  float depth = uShadowRadius - dot(q, uShadowToSun);
  return exp(-min(s.z, s.y * max(depth - s.x, 0.0)));
}

void main() {
  vec3 N = normalize(vNormal);
  vec3 V = normalize(cameraPosition - vWorld);
  vec3 L = normalize(uSunDirection);
  float wet;
  vec3 albedo = surfaceAlbedo(wet);

  float shadow = cloudShadow(vWorld);
  float diffuse = max(dot(N, L), 0.0) * shadow;
  vec3 H = normalize(L + V);
  float specular = wet * pow(max(dot(N, H), 0.0), 120.0) * 0.25 * shadow;
  float rim = pow(1.0 - max(dot(N, V), 0.0), 3.0);
  vec3 color = albedo * (0.006 + 1.2 * diffuse) + specular + vec3(0.25, 0.45, 1.0) * rim * (0.02 + 0.6 * diffuse);
  fragColor = vec4(pow(color, vec3(1.0 / 2.2)), 1.0);
}
