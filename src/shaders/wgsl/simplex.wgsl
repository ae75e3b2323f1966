// 3D simplex noise with its gradient: simplex.glsl in WGSL (its constants explained in
// src/noise/simplex.ts). Needs perlin.wgsl for the corners' hashes and gradients.

const SIMPLEX_F3: f32 = 1.0 / 3.0;
const SIMPLEX_G3: f32 = 1.0 / 6.0;
const SIMPLEX_R2: f32 = 0.5;
const SIMPLEX_SCALE: f32 = 76.88;

// The second and third corners' offsets from the first: the axes in decreasing order of x0.
struct NlSimplexCorners { o1: vec3f, o2: vec3f }

fn nl_simplexCorners(x0: vec3f) -> NlSimplexCorners {
  if (x0.x >= x0.y) {
    if (x0.y >= x0.z) { return NlSimplexCorners(vec3f(1, 0, 0), vec3f(1, 1, 0)); }
    if (x0.x >= x0.z) { return NlSimplexCorners(vec3f(1, 0, 0), vec3f(1, 0, 1)); }
    return NlSimplexCorners(vec3f(0, 0, 1), vec3f(1, 0, 1));
  }
  if (x0.y < x0.z) { return NlSimplexCorners(vec3f(0, 0, 1), vec3f(0, 1, 1)); }
  if (x0.x < x0.z) { return NlSimplexCorners(vec3f(0, 1, 0), vec3f(0, 1, 1)); }
  return NlSimplexCorners(vec3f(0, 1, 0), vec3f(1, 1, 0));
}

// One corner's kernel (r² - |d|²)⁴ (g · d) and its gradient, d from the corner to the point.
fn nl_simplexKernel(hash: i32, d: vec3f) -> vec4f {
  let r = SIMPLEX_R2 - dot(d, d);
  if (r <= 0.0) { return vec4f(0.0); }
  let g = nl_gradVec(hash);
  let gd = dot(g, d);
  let r2 = r * r;
  return vec4f(r2 * r2 * gd, r2 * r2 * g - 8.0 * r2 * r * gd * d);
}

// The hash of the cube corner at offset o (each 0 or 1).
fn nl_cornerHash(h: NlCorners, o: vec3f) -> i32 {
  let i = i32(o.x) + 2 * i32(o.y);
  if (o.z > 0.5) { return h.hi[i]; }
  return h.lo[i];
}

fn simplexNoise3d(p: vec3f) -> vec4f {
  // Skewed in parts (see simplex.ts): only small numbers meet the fraction f.
  let P = floor(p);
  let f = p - P;
  let Pi = vec3i(P);
  let sum = Pi.x + Pi.y + Pi.z;
  let r = (sum + 3145728) % 3;
  let m = (sum - r) / 3;
  let fs = f.x + f.y + f.z;
  let c = floor(f + (f32(r) + fs) * SIMPLEX_F3);
  let x0 = f - c + (f32(r) + c.x + c.y + c.z) * SIMPLEX_G3;
  let cell = vec3f(Pi + m + vec3i(c));
  let o = nl_simplexCorners(x0);
  let h = nl_cornerHashes(nl_latticeCell(cell));
  let n = nl_simplexKernel(h.lo.x, x0)
        + nl_simplexKernel(nl_cornerHash(h, o.o1), x0 - o.o1 + SIMPLEX_G3)
        + nl_simplexKernel(nl_cornerHash(h, o.o2), x0 - o.o2 + 2.0 * SIMPLEX_G3)
        + nl_simplexKernel(h.hi.w, x0 - 1.0 + 3.0 * SIMPLEX_G3);
  return n * SIMPLEX_SCALE;
}

fn simplexNoise3(p: vec3f) -> f32 { return simplexNoise3d(p).x; }
