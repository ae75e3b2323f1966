// The live planet's albedo, linear: the palette at the fragment's height; wet over the sea. A
// planet read back from its .glb brings its own (imported-albedo.glsl, src/exports/preview.ts).
vec3 surfaceAlbedo(out float wet) {
  return pow(planetAlbedo(vHeight, vSurface, wet), vec3(2.2));
}
