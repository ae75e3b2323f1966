// Ken Perlin's Improved Noise (2002) in 3D: his permutation table, the 12 cube-edge gradients,
// the quintic fade. Range about [-1, 1]; 0 on lattice points. Needs highp.
// Mirrors src/noise/perlin.ts. A cell's 8 corner hashes come from noise_perm: in the app the
// table p[] in two textures (perm-textures.glsl), in an export a const array (perm-array.glsl).
#ifndef NOISE_PERLIN
#define NOISE_PERLIN

#include <noise_hash>
#include <noise_perm>

float nl_fade(float t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }
vec3 nl_fade(vec3 t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }
// d fade / dt = 30 t^2 (t - 1)^2
vec3 nl_fadeDerivative(vec3 t) { return 30.0 * t * t * (t - 1.0) * (t - 1.0); }
float nl_lerp(float t, float a, float b) { return a + t * (b - a); }
vec3 nl_lerp(float t, vec3 a, vec3 b) { return a + t * (b - a); }

// The gradient that nl_grad() dots with: low 4 bits pick one of 12 edge directions.
vec3 nl_gradVec(int hash) {
  int h = hash & 15;
  float su = (h & 1) == 0 ? 1.0 : -1.0;
  float sv = (h & 2) == 0 ? 1.0 : -1.0;
  vec3 g = vec3(0.0);
  if (h < 8) g.x += su; else g.y += su;
  if (h < 4) g.y += sv; else if (h == 12 || h == 14) g.x += sv; else g.z += sv;
  return g;
}

float nl_grad(int hash, float x, float y, float z) { return dot(nl_gradVec(hash), vec3(x, y, z)); }

float improvedNoise3(vec3 p) {
  vec3 cell = floor(p);
  vec3 f = p - cell;
  ivec4 lo, hi;
  nl_cornerHashes(LATTICE_CELL(cell), lo, hi);
  vec3 u = nl_fade(f);
  return nl_lerp(u.z,
    nl_lerp(u.y, nl_lerp(u.x, nl_grad(lo.x, f.x, f.y, f.z), nl_grad(lo.y, f.x - 1.0, f.y, f.z)),
              nl_lerp(u.x, nl_grad(lo.z, f.x, f.y - 1.0, f.z), nl_grad(lo.w, f.x - 1.0, f.y - 1.0, f.z))),
    nl_lerp(u.y, nl_lerp(u.x, nl_grad(hi.x, f.x, f.y, f.z - 1.0), nl_grad(hi.y, f.x - 1.0, f.y, f.z - 1.0)),
              nl_lerp(u.x, nl_grad(hi.z, f.x, f.y - 1.0, f.z - 1.0), nl_grad(hi.w, f.x - 1.0, f.y - 1.0, f.z - 1.0))));
}

// Improved Noise and its analytic gradient: vec4(n, dn/dx, dn/dy, dn/dz).
vec4 improvedNoise3d(vec3 p) {
  vec3 cell = floor(p);
  vec3 f = p - cell;
  ivec4 lo, hi;
  nl_cornerHashes(LATTICE_CELL(cell), lo, hi);
  vec3 u = nl_fade(f);
  vec3 du = nl_fadeDerivative(f);
  vec3 g0 = nl_gradVec(lo.x), g1 = nl_gradVec(lo.y), g2 = nl_gradVec(lo.z), g3 = nl_gradVec(lo.w);
  vec3 g4 = nl_gradVec(hi.x), g5 = nl_gradVec(hi.y), g6 = nl_gradVec(hi.z), g7 = nl_gradVec(hi.w);
  float n0 = dot(g0, f), n1 = dot(g1, f - vec3(1, 0, 0)), n2 = dot(g2, f - vec3(0, 1, 0)), n3 = dot(g3, f - vec3(1, 1, 0));
  float n4 = dot(g4, f - vec3(0, 0, 1)), n5 = dot(g5, f - vec3(1, 0, 1)), n6 = dot(g6, f - vec3(0, 1, 1)), n7 = dot(g7, f - vec3(1, 1, 1));

  float value = nl_lerp(u.z, nl_lerp(u.y, nl_lerp(u.x, n0, n1), nl_lerp(u.x, n2, n3)), nl_lerp(u.y, nl_lerp(u.x, n4, n5), nl_lerp(u.x, n6, n7)));
  // n = k0 + k1 u + k2 v + k3 w + k4 uv + k5 vw + k6 wu + k7 uvw, differentiated through the fade.
  float k1 = n1 - n0, k2 = n2 - n0, k3 = n4 - n0;
  float k4 = n0 - n1 - n2 + n3, k5 = n0 - n2 - n4 + n6, k6 = n0 - n1 - n4 + n5;
  float k7 = -n0 + n1 + n2 - n3 + n4 - n5 - n6 + n7;
  vec3 gradient = nl_lerp(u.z, nl_lerp(u.y, nl_lerp(u.x, g0, g1), nl_lerp(u.x, g2, g3)), nl_lerp(u.y, nl_lerp(u.x, g4, g5), nl_lerp(u.x, g6, g7)));
  gradient += du * vec3(k1 + k4 * u.y + k6 * u.z + k7 * u.y * u.z,
                        k2 + k4 * u.x + k5 * u.z + k7 * u.x * u.z,
                        k3 + k5 * u.y + k6 * u.x + k7 * u.x * u.y);
  return vec4(value, gradient);
}

#endif
