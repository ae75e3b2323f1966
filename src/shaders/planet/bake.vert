// Bake the planet's height and gradient: one point per vertex of the icosphere, written to the
// texel numbered like the vertex, so planet.vert can fetch it by gl_VertexID. The noise only
// changes with its parameters, so this runs then, not every frame.
#include <planet_height>

uniform int uBakeWidth;
uniform vec2 uBakeSize;
out vec4 vHeight;

void main() {
  vHeight = planetHeight(normalize(position));
  vec2 texel = vec2(gl_VertexID % uBakeWidth, gl_VertexID / uBakeWidth) + 0.5;
  gl_Position = vec4(texel / uBakeSize * 2.0 - 1.0, 0.0, 1.0);
  gl_PointSize = 1.0;
}
