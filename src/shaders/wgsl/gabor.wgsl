// Sparse Gabor convolution noise (Lagae et al. 2009) with its gradient: gabor.glsl in WGSL (see it
// for the draw). GABOR_DIRECTIONS (0 isotropic, 1 one direction) is a constant the generator
// writes; uGaborFrequency (F0), uGaborBandwidth (a), uGaborThreshold (e^-λ), uGaborScale and
// uGaborDirection are controls.
// Needs value.wgsl for nl_cosPi.

const MAX_IMPULSES: i32 = 32;
const GABOR_STRIDE: u32 = 0x27d4eb2du;

// cos(2π c) from the accurate cos(π t) on [0, 1].
fn nl_cos2pi(c: f32) -> f32 {
  let u = 2.0 * (c - floor(c));
  return nl_cosPi(select(2.0 - u, u, u <= 1.0));
}

// The cell's next random number in [0, 1): its lattice bits plus a counter, hashed.
fn nl_gaborNext(base: u32, counter: ptr<function, u32>) -> f32 {
  *counter += 1u;
  return f32(integerHashBits(base + *counter * GABOR_STRIDE)) / 2147483648.0;
}

fn gaborNoise3d(p: vec3f, seed: i32) -> vec4f {
  let cell = floor(p);
  let f = p - cell;
  let c = vec3i(cell);
  let a2 = 3.14159265358979 * uGaborBandwidth * uGaborBandwidth;
  var sum = vec4f(0.0);
  for (var k = -1; k <= 1; k++) {
    for (var j = -1; j <= 1; j++) {
      for (var i = -1; i <= 1; i++) {
        let base = nl_latticeBits(c + vec3i(i, j, k), seed);
        var counter = 0u;
        var product = nl_gaborNext(base, &counter);
        for (var n = 0; n < MAX_IMPULSES; n++) {
          if (!(product > uGaborThreshold)) { break; }
          let ux = nl_gaborNext(base, &counter);
          let uy = nl_gaborNext(base, &counter);
          let uz = nl_gaborNext(base, &counter);
          let d = f - (vec3f(f32(i), f32(j), f32(k)) + vec3f(ux, uy, uz));
          let w = 2.0 * nl_gaborNext(base, &counter) - 1.0;
          var omega = uGaborDirection;
          if (GABOR_DIRECTIONS == 0) {
            let z = 2.0 * nl_gaborNext(base, &counter) - 1.0;
            let phi = nl_gaborNext(base, &counter);
            let r = sqrt(max(0.0, 1.0 - z * z));
            omega = vec3f(r * nl_cos2pi(phi), r * nl_cos2pi(phi - 0.25), z);
          }
          let gauss = exp(-a2 * dot(d, d));
          let phase = uGaborFrequency * dot(omega, d);
          let cs = nl_cos2pi(phase);
          let sn = nl_cos2pi(phase - 0.25);
          let g = w * gauss;
          sum += g * vec4f(cs, -2.0 * a2 * d * cs - 6.28318530717959 * uGaborFrequency * omega * sn);
          product *= nl_gaborNext(base, &counter);
        }
      }
    }
  }
  return sum / uGaborScale;
}

fn gaborNoise3(p: vec3f, seed: i32) -> f32 { return gaborNoise3d(p, seed).x; }
