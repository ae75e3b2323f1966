// The albedo of a planet read back from its .glb, in place of albedo.glsl: the file's colours are
// linear (its texture's once sampled), and its sea is a vertex attribute.
in vec3 vColor;
in vec2 vUv;
in float vSea;
uniform sampler2D uBaseColor;

vec3 surfaceAlbedo(out float wet) {
  wet = vSea;
#ifdef IMPORTED_TEXTURE
  return texture(uBaseColor, vUv).rgb;
#else
  return vColor;
#endif
}
