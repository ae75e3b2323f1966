// Where a height lies in the planet's own distribution (src/gpu/palette-levels.ts): the palettes and
// the sea use shares of the surface, not raw values, so every noise, whatever its range, gets
// half sea at sea level 0 and the same bands.
#ifndef PLANET_LEVELS
#define PLANET_LEVELS

#define LEVEL_SHARES 16
// The height below which 0, 1/16, ..., 16/16 of the surface lies.
uniform float uHeightLevels[LEVEL_SHARES + 1];
uniform float uSeaLevel;

// The share of the surface lower than h, 0 to 1, linear within each sixteenth.
float heightShare(float h) {
  if (h <= uHeightLevels[0]) return 0.0;
  for (int i = 1; i <= LEVEL_SHARES; i++) {
    float hi = uHeightLevels[i];
    if (h < hi) {
      float lo = uHeightLevels[i - 1];
      return (float(i - 1) + (h - lo) / max(hi - lo, 1e-9)) / float(LEVEL_SHARES);
    }
  }
  return 1.0;
}

// The share of the surface under the sea: none at sea level -1, half at 0, all at 1.
float seaShare() {
  return 0.5 * (uSeaLevel + 1.0);
}

// The height with `share` of the surface below it: where the sea's flat surface lies.
float shareHeight(float share) {
  float x = clamp(share, 0.0, 1.0) * float(LEVEL_SHARES);
  int i = min(int(x), LEVEL_SHARES - 1);
  return mix(uHeightLevels[i], uHeightLevels[i + 1], x - float(i));
}

#endif
