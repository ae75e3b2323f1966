// One slice of the cloud's baked noise: the basis at each texel centre, made periodic over the
// bake's lattice cells (NOISE_PERIOD) so the texture tiles; or, with BAKE_EROSION, the erosion's
// inverted Worley fBm over its EROSION_PERIOD cells. The same functions the procedural march calls.
precision highp float;

#include <noise_fbm>
#include <cloud_erosion>

uniform int uSeed;
uniform float uSlice;
uniform float uTexelsPerCell;

out vec4 fragColor;

void main() {
  vec3 p = vec3(gl_FragCoord.xy, uSlice + 0.5) / uTexelsPerCell;
#ifdef BAKE_EROSION
  fragColor = vec4(erosionNoise(p, uSeed), 0.0, 0.0, 1.0);
#else
  fragColor = vec4(basisNoise3(p, Fbm(1, 0.0, 1.0, 1.0, 0.0, uSeed)), 0.0, 0.0, 1.0);
#endif
}
