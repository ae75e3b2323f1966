// Fractal sums over the chosen basis, with the gradient: fbm.glsl in WGSL, still (no octave
// drift). The generator writes basisNoise3 and basisNoise3d for the basis, and the constants
// NOISE_FRACTAL (0 fBm, 1 ridged, 2 turbulence) and TILE_OCTAVES (a period is set).

struct Fbm {
  octaves: i32,
  persistence: f32,
  lacunarity: f32,
  frequency: f32,
  warp: f32,
  seed: i32,
}

// With TILE_OCTAVES each octave's frequency is a whole multiple of the first's.
fn octaveFrequency(s: Fbm, multiple: f32) -> f32 {
  if (TILE_OCTAVES) { return s.frequency * max(1.0, floor(multiple + 0.5)); }
  return s.frequency * multiple;
}

fn shapeOctave(n: f32) -> f32 {
  if (NOISE_FRACTAL == 2) { return abs(n); }
  if (NOISE_FRACTAL == 1) { return (1.0 - abs(n)) * (1.0 - abs(n)); }
  return n;
}

// At the fold (n = 0) the side n > 0's gradient.
fn shapeOctaveD(n: vec4f) -> vec4f {
  if (NOISE_FRACTAL == 0) { return n; }
  let sg = select(1.0, -1.0, n.x < 0.0);
  let a = abs(n.x);
  if (NOISE_FRACTAL == 2) { return vec4f(a, sg * n.yzw); }
  return vec4f((1.0 - a) * (1.0 - a), -2.0 * (1.0 - a) * sg * n.yzw);
}

fn fbmSum(p: vec3f, s: Fbm) -> f32 {
  var norm = 0.0;
  var amp = 1.0;
  for (var i = 0; i < s.octaves; i++) {
    norm += amp;
    amp *= s.persistence;
  }
  var sum = 0.0;
  var multiple = 1.0;
  amp = 1.0;
  for (var i = 0; i < s.octaves; i++) {
    sum += amp * shapeOctave(basisNoise3(p * octaveFrequency(s, multiple), s.seed));
    multiple *= s.lacunarity;
    amp *= s.persistence;
  }
  return sum / norm;
}

fn fbmSumD(p: vec3f, s: Fbm) -> vec4f {
  var sum = vec4f(0.0);
  var norm = 0.0;
  var amp = 1.0;
  var multiple = 1.0;
  for (var i = 0; i < s.octaves; i++) {
    let freq = octaveFrequency(s, multiple);
    let n = shapeOctaveD(basisNoise3d(p * freq, s.seed));
    sum += amp * vec4f(n.x, n.yzw * freq);
    norm += amp;
    multiple *= s.lacunarity;
    amp *= s.persistence;
  }
  return sum / norm;
}

// The lecture's perturbation: f(p + k f(p)) on each axis (k = 0: none).
fn fbm(p: vec3f, s: Fbm) -> f32 {
  if (s.warp != 0.0) { return fbmSum(p + vec3f(s.warp * fbmSum(p, s)), s); }
  return fbmSum(p, s);
}

// With warp, the chain rule: grad f(q(p)) = grad F + k grad w (1 . grad F), q = p + k w(p) (1, 1, 1).
fn fbmD(p: vec3f, s: Fbm) -> vec4f {
  if (s.warp == 0.0) { return fbmSumD(p, s); }
  let w = fbmSumD(p, s);
  let f = fbmSumD(p + vec3f(s.warp * w.x), s);
  return vec4f(f.x, f.yzw + s.warp * w.yzw * (f.y + f.z + f.w));
}
