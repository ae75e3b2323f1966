// Planet: displace the unit icosphere along its normal by fBm of the 3D position (solid
// texturing: no UV seams), and rebuild the normal from the fBm's analytic gradient.
// With BAKED_HEIGHT the fBm comes from bake.vert's texture, else it is computed here.
#ifdef BAKED_HEIGHT
uniform highp sampler2D uBaked;
uniform int uBakeWidth;
#else
#include <planet_height>
#endif

#include <planet_levels>

uniform float uAmplitude;
// The height's centre and scale (src/model/planet-heights.ts): Amplitude is the largest displacement.
uniform vec2 uHeightFrame;
uniform int uPalette;

out vec3 vNormal;     // world space
out vec3 vSurface;    // undisplaced unit position, the noise domain
out vec3 vWorld;
out float vHeight;    // fBm value before the sea floor is flattened

void main() {
  vec3 n = normalize(position);
#ifdef BAKED_HEIGHT
  vec4 f = texelFetch(uBaked, ivec2(gl_VertexID % uBakeWidth, gl_VertexID / uBakeWidth), 0);
#else
  vec4 f = planetHeight(n);
#endif
  float h = f.x;
  vec3 g = f.yzw;
  // Terrain: the sea is a flat surface over its share of the planet.
  if (uPalette == 0) {
    float sea = shareHeight(seaShare());
    if (h < sea) { h = sea; g = vec3(0.0); }
  }

  float lift = uAmplitude * uHeightFrame.y;
  float r = 1.0 + lift * (h - uHeightFrame.x);
  // A floor under the surface (value noise's cubic overshoots its lattice values): however the
  // noise is set, the planet stays a body instead of turning inside out.
  if (r < CORE_RADIUS) { r = CORE_RADIUS; g = vec3(0.0); }
  // Normal of S(n) = n (1 + L (h - c)): r n - L (the tangential part of grad h).
  vec3 tangential = g - dot(g, n) * n;
  vec3 objectNormal = normalize(r * n - lift * tangential);

  vec4 world = modelMatrix * vec4(n * r, 1.0);
  vNormal = normalize(mat3(modelMatrix) * objectNormal);
  vSurface = n;
  vWorld = world.xyz;
  vHeight = f.x;
  gl_Position = projectionMatrix * viewMatrix * world;
}
