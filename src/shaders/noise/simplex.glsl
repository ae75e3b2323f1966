// 3D simplex noise (Perlin 2001, in the form Gustavson's notes explain): the cube lattice skewed
// into simplices (tetrahedra); a point sums the kernels (r² - |d|²)⁴ (g · d) of its simplex's 4
// corners, each gradient g from Perlin's hash of that corner. Range ±1, with its analytic
// gradient. Mirrors src/noise/simplex.ts (constants explained there). Not periodic: the skewed
// lattice does not repeat along the axes.
#ifndef NOISE_SIMPLEX
#define NOISE_SIMPLEX

#include <noise_perlin>

const float SIMPLEX_F3 = 1.0 / 3.0;
const float SIMPLEX_G3 = 1.0 / 6.0;
const float SIMPLEX_R2 = 0.5;
const float SIMPLEX_SCALE = 76.88;

// The second and third corners' offsets from the first: the axes in decreasing order of x0.
void nl_simplexCorners(vec3 x0, out vec3 o1, out vec3 o2) {
  if (x0.x >= x0.y) {
    if (x0.y >= x0.z) { o1 = vec3(1, 0, 0); o2 = vec3(1, 1, 0); }
    else if (x0.x >= x0.z) { o1 = vec3(1, 0, 0); o2 = vec3(1, 0, 1); }
    else { o1 = vec3(0, 0, 1); o2 = vec3(1, 0, 1); }
  } else {
    if (x0.y < x0.z) { o1 = vec3(0, 0, 1); o2 = vec3(0, 1, 1); }
    else if (x0.x < x0.z) { o1 = vec3(0, 1, 0); o2 = vec3(0, 1, 1); }
    else { o1 = vec3(0, 1, 0); o2 = vec3(1, 1, 0); }
  }
}

// One corner's kernel and its gradient, for d from the corner to the point.
vec4 nl_simplexKernel(int hash, vec3 d) {
  float r = SIMPLEX_R2 - dot(d, d);
  if (r <= 0.0) return vec4(0.0);
  vec3 g = nl_gradVec(hash);
  float gd = dot(g, d), r2 = r * r;
  return vec4(r2 * r2 * gd, r2 * r2 * g - 8.0 * r2 * r * gd * d);
}

// The hash of the cube corner at offset o (each 0 or 1), from the cube's 8 (perlin.glsl order).
int nl_cornerHash(ivec4 lo, ivec4 hi, vec3 o) {
  int i = int(o.x) + 2 * int(o.y);
  return o.z > 0.5 ? hi[i] : lo[i];
}

vec4 simplexNoise3d(vec3 p) {
  // Skewed in parts (see simplex.ts): only small numbers meet the fraction f.
  vec3 P = floor(p), f = p - P;
  ivec3 Pi = ivec3(P);
  int sum = Pi.x + Pi.y + Pi.z;
  int r = (sum + 3145728) % 3, m = (sum - r) / 3;
  float fs = f.x + f.y + f.z;
  vec3 c = floor(f + (float(r) + fs) * SIMPLEX_F3);
  vec3 x0 = f - c + (float(r) + c.x + c.y + c.z) * SIMPLEX_G3;
  vec3 cell = vec3(Pi + m + ivec3(c));
  vec3 o1, o2;
  nl_simplexCorners(x0, o1, o2);
  ivec4 lo, hi;
  nl_cornerHashes(LATTICE_CELL(cell), lo, hi);
  vec4 n = nl_simplexKernel(lo.x, x0)
         + nl_simplexKernel(nl_cornerHash(lo, hi, o1), x0 - o1 + SIMPLEX_G3)
         + nl_simplexKernel(nl_cornerHash(lo, hi, o2), x0 - o2 + 2.0 * SIMPLEX_G3)
         + nl_simplexKernel(hi.w, x0 - 1.0 + 3.0 * SIMPLEX_G3);
  return n * SIMPLEX_SCALE;
}

float simplexNoise3(vec3 p) { return simplexNoise3d(p).x; }

#endif
