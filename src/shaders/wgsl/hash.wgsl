// The lecture's integer hash and the lattice's hash bits: hash.glsl in WGSL (see it for the
// constants). u32 arithmetic wraps, as GLSL's uint does; u32(i32) keeps the bits.
// NOISE_PERIOD (lattice cells, 0 for none) is a constant the generator (src/noise/wgsl.ts) writes.

fn integerHashBits(x0: u32) -> u32 {
  let x = (x0 << 13u) ^ x0;
  return (x * (x * x * 15731u + 789221u) + 1376312589u) & 0x7fffffffu;
}

fn integerHash(x: i32) -> f32 { return 1.0 - f32(integerHashBits(u32(x))) / 1073741824.0; }

// The lattice point wrapped by the period, by floor division (% truncates toward zero).
fn nl_wrapCell(c: vec3i) -> vec3i {
  if (NOISE_PERIOD == 0) { return c; }
  return c - NOISE_PERIOD * vec3i(floor(vec3f(c) / f32(NOISE_PERIOD)));
}

fn nl_latticeBits(cell: vec3i, seed: i32) -> u32 {
  let c = nl_wrapCell(cell);
  var h = integerHashBits(u32(c.z) + u32(seed));
  h = integerHashBits(u32(c.y) + h);
  return integerHashBits(u32(c.x) + h);
}

fn nl_latticeValue(c: vec3i, seed: i32) -> f32 { return 1.0 - f32(nl_latticeBits(c, seed)) / 1073741824.0; }
