// The lecture's two hashes, the reference for src/shaders/noise/hash.glsl.

/** The masked 31-bit value of the integer hash, with 32-bit wrap-around as on the GPU. */
export function integerHashBits(x: number): number {
  x = ((x << 13) ^ x) | 0;
  const inner = (Math.imul(Math.imul(x, x), 15731) + 789221) | 0;
  return ((Math.imul(x, inner) + 1376312589) | 0) & 0x7fffffff;
}

/** 1 - bits / 1073741824, in (-1, 1]. */
export function integerHash(x: number): number {
  return 1 - integerHashBits(x) / 1073741824;
}

/** fract(sin(dot(p, (12.9898, 78.233))) * 43758.5453), in float64. */
export function sineHash(x: number, y: number): number {
  const s = Math.sin(x * 12.9898 + y * 78.233) * 43758.5453;
  return s - Math.floor(s);
}

/** c mod period, as the GLSL's wrapCell does with NOISE_PERIOD; period 0 leaves c alone. */
export const wrap = (c: number, period: number): number => (period ? c - period * Math.floor(c / period) : c);

/** A lattice point's 31 hash bits: the integer hash nested per axis, the point wrapped first where a period is set. */
export function latticeBits(x: number, y: number, z: number, seed = 0, period = 0): number {
  x = wrap(x, period);
  y = wrap(y, period);
  z = wrap(z, period);
  let h = integerHashBits((z + seed) | 0);
  h = integerHashBits((y + h) | 0);
  return integerHashBits((x + h) | 0);
}

/** Lattice value in (-1, 1]. */
export function latticeValue(x: number, y: number, z: number, seed = 0, period = 0): number {
  return 1 - latticeBits(x, y, z, seed, period) / 1073741824;
}
