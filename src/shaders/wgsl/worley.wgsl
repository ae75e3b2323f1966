// Worley (cellular) noise with its gradient: worley.glsl in WGSL. WORLEY_RETURN (0 f1, 1 f2,
// 2 f2 - f1) and WORLEY_DISTANCE (0 euclidean, 1 manhattan, 2 chebyshev) are constants the
// generator writes; uJitter is a control.

// The cell's feature point offset, each coordinate in [0, 1): its lattice bits, hashed on twice.
fn nl_featurePoint(c: vec3i, seed: i32) -> vec3f {
  let hx = nl_latticeBits(c, seed);
  let hy = integerHashBits(hx);
  let hz = integerHashBits(hy);
  return vec3f(f32(hx), f32(hy), f32(hz)) / 2147483648.0;
}

// |d| in the metric, and its gradient with respect to p (d = p - q).
fn nl_worleyMetric(d: vec3f) -> vec4f {
  if (WORLEY_DISTANCE == 1) { return vec4f(abs(d.x) + abs(d.y) + abs(d.z), sign(d)); }
  if (WORLEY_DISTANCE == 2) {
    let a = abs(d);
    if (a.x >= a.y && a.x >= a.z) { return vec4f(a.x, sign(d.x), 0.0, 0.0); }
    if (a.y >= a.z) { return vec4f(a.y, 0.0, sign(d.y), 0.0); }
    return vec4f(a.z, 0.0, 0.0, sign(d.z));
  }
  let l = sqrt(dot(d, d));
  if (l > 0.0) { return vec4f(l, d / l); }
  return vec4f(0.0);
}

fn worleyDistance3d(p: vec3f, seed: i32) -> vec4f {
  let cell = floor(p);
  let f = p - cell;
  let c = vec3i(cell);
  var f1 = vec4f(1e9, 0.0, 0.0, 0.0);
  var f2 = f1;
  for (var k = -1; k <= 1; k++) {
    for (var j = -1; j <= 1; j++) {
      for (var i = -1; i <= 1; i++) {
        let h = nl_featurePoint(c + vec3i(i, j, k), seed);
        let q = vec3f(f32(i), f32(j), f32(k)) + 0.5 + uJitter * (h - 0.5);
        let d = nl_worleyMetric(f - q);
        if (d.x < f1.x) {
          f2 = f1;
          f1 = d;
        } else if (d.x < f2.x) {
          f2 = d;
        }
      }
    }
  }
  if (WORLEY_RETURN == 1) { return f2; }
  if (WORLEY_RETURN == 2) { return f2 - f1; }
  return f1;
}

fn worleyDistance3(p: vec3f, seed: i32) -> f32 { return worleyDistance3d(p, seed).x; }

// As a basis for the fractals: 2r - 1, with its gradient.
fn worleyNoise3d(p: vec3f, seed: i32) -> vec4f {
  let r = worleyDistance3d(p, seed);
  return vec4f(2.0 * r.x - 1.0, 2.0 * r.yzw);
}

fn worleyNoise3(p: vec3f, seed: i32) -> f32 { return worleyNoise3d(p, seed).x; }
