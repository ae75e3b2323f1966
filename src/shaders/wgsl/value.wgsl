// Value noise in 3D with its gradient: value.glsl in WGSL. NOISE_INTERPOLATION is a constant the
// generator writes: 0 linear, 1 cosine, 2 cubic through 4 points, 3 quintic.

fn nl_linearInterpolate(a: f32, b: f32, t: f32) -> f32 { return a * (1.0 - t) + b * t; }

// cos(pi t) on [0, 1] as -sin(pi (t - 1/2)), by its Taylor series to x^11 (error < 1e-7): the
// built-in cos need not be accurate (SwiftShader's is off by about 3e-4).
fn nl_cosPi(t: f32) -> f32 {
  let x = 3.14159265358979 * (t - 0.5);
  let x2 = x * x;
  return -x * (1.0 + x2 * (-1.0 / 6.0 + x2 * (1.0 / 120.0 + x2 * (-1.0 / 5040.0 + x2 * (1.0 / 362880.0 - x2 / 39916800.0)))));
}

// The two-point weight of the interpolation, and its derivative; sin(pi t) = cos(pi |t - 1/2|).
fn nl_weight(t: f32) -> vec2f {
  if (NOISE_INTERPOLATION == 1) { return vec2f((1.0 - nl_cosPi(t)) * 0.5, nl_cosPi(abs(t - 0.5)) * 1.5707963267949); }
  if (NOISE_INTERPOLATION == 3) { return vec2f(nl_fade(t), 30.0 * t * t * (t - 1.0) * (t - 1.0)); }
  return vec2f(t, 1.0);
}

// Two-point interpolation of jets (value, d/dx, d/dy, d/dz) along `axis`.
fn nl_interpolate2(a: vec4f, b: vec4f, t: f32, axis: i32) -> vec4f {
  let w = nl_weight(t);
  var r = a * (1.0 - w.x) + b * w.x;
  r[axis + 1] += w.y * (b.x - a.x);
  return r;
}

// The lecture's cubic_interpolate on jets along `axis`.
fn nl_interpolate4(v0: vec4f, v1: vec4f, v2: vec4f, v3: vec4f, t: f32, axis: i32) -> vec4f {
  let A = (v3 - v2) - (v0 - v1);
  let B = (v0 - v1) - A;
  let C = v2 - v0;
  var r = A * t * t * t + B * t * t + C * t + v1;
  r[axis + 1] += 3.0 * A.x * t * t + 2.0 * B.x * t + C.x;
  return r;
}

fn nl_valueJet(c: vec3i, seed: i32) -> vec4f { return vec4f(nl_latticeValue(c, seed), 0.0, 0.0, 0.0); }

fn valueNoise3d(p: vec3f, seed: i32) -> vec4f {
  let cell = floor(p);
  let f = p - cell;
  let c = vec3i(cell);
  if (NOISE_INTERPOLATION == 2) {
    var plane: array<vec4f, 4>;
    for (var k = 0; k < 4; k++) {
      var row: array<vec4f, 4>;
      for (var j = 0; j < 4; j++) {
        let q = c + vec3i(0, j - 1, k - 1);
        row[j] = nl_interpolate4(nl_valueJet(q + vec3i(-1, 0, 0), seed), nl_valueJet(q, seed),
                                 nl_valueJet(q + vec3i(1, 0, 0), seed), nl_valueJet(q + vec3i(2, 0, 0), seed), f.x, 0);
      }
      plane[k] = nl_interpolate4(row[0], row[1], row[2], row[3], f.y, 1);
    }
    return nl_interpolate4(plane[0], plane[1], plane[2], plane[3], f.z, 2);
  }
  var face: array<vec4f, 2>;
  for (var k = 0; k < 2; k++) {
    var edge: array<vec4f, 2>;
    for (var j = 0; j < 2; j++) {
      let q = c + vec3i(0, j, k);
      edge[j] = nl_interpolate2(nl_valueJet(q, seed), nl_valueJet(q + vec3i(1, 0, 0), seed), f.x, 0);
    }
    face[k] = nl_interpolate2(edge[0], edge[1], f.y, 1);
  }
  return nl_interpolate2(face[0], face[1], f.z, 2);
}

fn valueNoise3(p: vec3f, seed: i32) -> f32 { return valueNoise3d(p, seed).x; }
