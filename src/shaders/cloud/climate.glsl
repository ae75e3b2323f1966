// The layer's climate bands (src/model/climate.ts): the coverage multiplier by latitude, every 5°
// from the equator to the pole, linearly between. Latitude is the planet's (its axis is y),
// whatever the layer's turn. Shared by the march (density.glsl) and the noise view.
#ifndef CLOUD_CLIMATE
#define CLOUD_CLIMATE

uniform float uClimate[19];

float climateBands(vec3 p) {
  float x = degrees(asin(clamp(abs(p.y) / length(p), 0.0, 1.0))) / 5.0;
  int i = min(int(x), 17);
  return mix(uClimate[i], uClimate[i + 1], x - float(i));
}

// The coverage at p with the bands at `bands` (0–1): the control's, never above 1.
float bandedCoverage(vec3 p, float coverage, float bands) {
  return min(coverage * mix(1.0, climateBands(p), bands), 1.0);
}

#endif
