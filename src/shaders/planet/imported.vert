// A planet read back from its own .glb export (src/exports/preview.ts): the mesh brings its
// displaced positions, normals, linear colours (or its texture's UVs) and sea, and planet.frag
// lights them as it lights the planet, so the two can be compared pixel for pixel.
in float _sea;

out vec3 vNormal;     // world space
out vec3 vSurface;    // the unit direction, as the planet's
out vec3 vWorld;
out float vHeight;
out vec3 vColor;
out vec2 vUv;
out float vSea;

void main() {
  vec4 world = modelMatrix * vec4(position, 1.0);
  vNormal = normalize(mat3(modelMatrix) * normal);
  vSurface = normalize(position);
  vWorld = world.xyz;
  vHeight = 0.0;
#ifdef IMPORTED_TEXTURE
  vColor = vec3(1.0);
  vUv = uv;
#else
  vColor = color;
  vUv = vec2(0.0);
#endif
  vSea = _sea;
  gl_Position = projectionMatrix * viewMatrix * world;
}
