// Ken Perlin's Improved Noise (2002) with its analytic gradient: perlin.glsl and perm-array.glsl
// in WGSL. PERM, Perlin's table for the seed twice over (512 entries), is written by the generator.

fn perlinPermutation(i: i32) -> i32 { return PERM[i & 255]; }

fn nl_permHash(x: i32, y: i32, z: i32) -> i32 { return PERM[PERM[PERM[x] + y] + z]; }

// A cell's 8 corner hashes: lo = 000, 100, 010, 110 and hi = 001, 101, 011, 111.
struct NlCorners { lo: vec4i, hi: vec4i }

fn nl_cornerHashes(c: vec3i) -> NlCorners {
  // Without a period c is within 0-255 and p[256 + i] = p[i], so c + 1 needs no wrap.
  var a = c;
  var b = c + 1;
  if (NOISE_PERIOD > 0) {
    a = nl_wrapCell(c);
    b = nl_wrapCell(c + 1);
  }
  return NlCorners(
    vec4i(nl_permHash(a.x, a.y, a.z), nl_permHash(b.x, a.y, a.z), nl_permHash(a.x, b.y, a.z), nl_permHash(b.x, b.y, a.z)),
    vec4i(nl_permHash(a.x, a.y, b.z), nl_permHash(b.x, a.y, b.z), nl_permHash(a.x, b.y, b.z), nl_permHash(b.x, b.y, b.z)),
  );
}

fn nl_latticeCell(cell: vec3f) -> vec3i {
  if (NOISE_PERIOD > 0) { return vec3i(cell); }
  return vec3i(cell) & vec3i(255);
}

fn nl_fade(t: f32) -> f32 { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }
fn nl_fade3(t: vec3f) -> vec3f { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }
fn nl_fadeDerivative3(t: vec3f) -> vec3f { return 30.0 * t * t * (t - 1.0) * (t - 1.0); }
fn nl_lerp(t: f32, a: f32, b: f32) -> f32 { return a + t * (b - a); }
fn nl_lerp3(t: f32, a: vec3f, b: vec3f) -> vec3f { return a + t * (b - a); }

// The low 4 bits of the hash pick one of the 12 cube-edge directions.
fn nl_gradVec(hash: i32) -> vec3f {
  let h = hash & 15;
  let su = select(-1.0, 1.0, (h & 1) == 0);
  let sv = select(-1.0, 1.0, (h & 2) == 0);
  var g = vec3f(0.0);
  if (h < 8) { g.x += su; } else { g.y += su; }
  if (h < 4) { g.y += sv; } else if (h == 12 || h == 14) { g.x += sv; } else { g.z += sv; }
  return g;
}

fn nl_grad(hash: i32, x: f32, y: f32, z: f32) -> f32 { return dot(nl_gradVec(hash), vec3f(x, y, z)); }

fn improvedNoise3(p: vec3f) -> f32 {
  let cell = floor(p);
  let f = p - cell;
  let h = nl_cornerHashes(nl_latticeCell(cell));
  let u = nl_fade3(f);
  return nl_lerp(u.z,
    nl_lerp(u.y, nl_lerp(u.x, nl_grad(h.lo.x, f.x, f.y, f.z), nl_grad(h.lo.y, f.x - 1.0, f.y, f.z)),
                 nl_lerp(u.x, nl_grad(h.lo.z, f.x, f.y - 1.0, f.z), nl_grad(h.lo.w, f.x - 1.0, f.y - 1.0, f.z))),
    nl_lerp(u.y, nl_lerp(u.x, nl_grad(h.hi.x, f.x, f.y, f.z - 1.0), nl_grad(h.hi.y, f.x - 1.0, f.y, f.z - 1.0)),
                 nl_lerp(u.x, nl_grad(h.hi.z, f.x, f.y - 1.0, f.z - 1.0), nl_grad(h.hi.w, f.x - 1.0, f.y - 1.0, f.z - 1.0))));
}

// vec4f(n, dn/dx, dn/dy, dn/dz).
fn improvedNoise3d(p: vec3f) -> vec4f {
  let cell = floor(p);
  let f = p - cell;
  let h = nl_cornerHashes(nl_latticeCell(cell));
  let u = nl_fade3(f);
  let du = nl_fadeDerivative3(f);
  let g0 = nl_gradVec(h.lo.x); let g1 = nl_gradVec(h.lo.y); let g2 = nl_gradVec(h.lo.z); let g3 = nl_gradVec(h.lo.w);
  let g4 = nl_gradVec(h.hi.x); let g5 = nl_gradVec(h.hi.y); let g6 = nl_gradVec(h.hi.z); let g7 = nl_gradVec(h.hi.w);
  let n0 = dot(g0, f); let n1 = dot(g1, f - vec3f(1, 0, 0)); let n2 = dot(g2, f - vec3f(0, 1, 0)); let n3 = dot(g3, f - vec3f(1, 1, 0));
  let n4 = dot(g4, f - vec3f(0, 0, 1)); let n5 = dot(g5, f - vec3f(1, 0, 1)); let n6 = dot(g6, f - vec3f(0, 1, 1)); let n7 = dot(g7, f - vec3f(1, 1, 1));
  let value = nl_lerp(u.z, nl_lerp(u.y, nl_lerp(u.x, n0, n1), nl_lerp(u.x, n2, n3)), nl_lerp(u.y, nl_lerp(u.x, n4, n5), nl_lerp(u.x, n6, n7)));
  // n = k0 + k1 u + k2 v + k3 w + k4 uv + k5 vw + k6 wu + k7 uvw, differentiated through the fade.
  let k1 = n1 - n0; let k2 = n2 - n0; let k3 = n4 - n0;
  let k4 = n0 - n1 - n2 + n3; let k5 = n0 - n2 - n4 + n6; let k6 = n0 - n1 - n4 + n5;
  let k7 = -n0 + n1 + n2 - n3 + n4 - n5 - n6 + n7;
  var gradient = nl_lerp3(u.z, nl_lerp3(u.y, nl_lerp3(u.x, g0, g1), nl_lerp3(u.x, g2, g3)), nl_lerp3(u.y, nl_lerp3(u.x, g4, g5), nl_lerp3(u.x, g6, g7)));
  gradient += du * vec3f(k1 + k4 * u.y + k6 * u.z + k7 * u.y * u.z,
                         k2 + k4 * u.x + k5 * u.z + k7 * u.x * u.z,
                         k3 + k5 * u.y + k6 * u.x + k7 * u.x * u.y);
  return vec4f(value, gradient);
}
