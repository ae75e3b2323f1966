// The code editor's templates for the custom basis, and what the user's code may call: part of
// the editor's chunk (the first, the default code, is in ./default-code.ts). Each template
// defines `float userNoise(vec3 p)`, in lattice units (the fractal scales p by each octave's frequency).
import { DEFAULT_CODE } from '../model/default-code';

export { DEFAULT_CODE };

export interface Template {
  name: string;
  code: string;
}

const GRADIENT = `// Gradient noise: a random gradient at each lattice point. Each corner adds the dot of its
// gradient with the offset to p, and Perlin's quintic fade blends the eight.
vec3 cornerGradient(ivec3 c) {
  uint h = integerHashBits(uint(c.z));
  h = integerHashBits(uint(c.y) + h);
  h = integerHashBits(uint(c.x) + h);
  // Your own gradients: here a random direction, from two more hashes.
  float z = 1.0 - 2.0 * float(h & 1023u) / 1023.0;
  float a = 6.2831853 * float((h >> 10) & 1023u) / 1024.0;
  float r = sqrt(1.0 - z * z);
  return vec3(r * cos(a), r * sin(a), z);
}

float fadeCurve(float t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

float corner(ivec3 i, vec3 f, ivec3 o) { return dot(cornerGradient(i + o), f - vec3(o)); }

float userNoise(vec3 p) {
  ivec3 i = ivec3(floor(p));
  vec3 f = p - floor(p);
  vec3 u = vec3(fadeCurve(f.x), fadeCurve(f.y), fadeCurve(f.z));
  float y0z0 = mix(corner(i, f, ivec3(0, 0, 0)), corner(i, f, ivec3(1, 0, 0)), u.x);
  float y1z0 = mix(corner(i, f, ivec3(0, 1, 0)), corner(i, f, ivec3(1, 1, 0)), u.x);
  float y0z1 = mix(corner(i, f, ivec3(0, 0, 1)), corner(i, f, ivec3(1, 0, 1)), u.x);
  float y1z1 = mix(corner(i, f, ivec3(0, 1, 1)), corner(i, f, ivec3(1, 1, 1)), u.x);
  // Gradient noise peaks near ±0.9 in 3D: scale it to about [-1, 1].
  return 1.1 * mix(mix(y0z0, y1z0, u.y), mix(y0z1, y1z1, u.y), u.z);
}
`;

const WHITE = `// White noise: every point its own random value, nothing shared with its neighbours, so
// the power spectrum is flat. The hash reads the position's bits themselves.
float userNoise(vec3 p) {
  uvec3 b = floatBitsToUint(p);
  uint h = integerHashBits(b.z);
  h = integerHashBits(b.y ^ h);
  return 1.0 - float(integerHashBits(b.x ^ h)) / 1073741824.0;
}
`;

export const TEMPLATES: readonly Template[] = [
  { name: 'Value noise (lecture hash, cosine)', code: DEFAULT_CODE },
  { name: 'Gradient noise (your own gradients)', code: GRADIENT },
  { name: 'White noise', code: WHITE },
];

/** The app's functions the user's code may call (src/shaders/noise), for the editor's help. */
export const REFERENCE: readonly string[] = [
  'float userNoise(vec3 p): yours to write, about -1 to 1; p is in lattice cells',
  "uint integerHashBits(uint x): the lecture's integer hash, 31 bits",
  'float integerHash(int x): the same, scaled to (-1, 1]',
  'float sineHash(vec2 p): fract(sin(dot(p, (12.9898, 78.233))) · 43758.5453), in [0, 1)',
  "float improvedNoise3(vec3 p): Perlin's Improved Noise (the object's seed)",
  "int perlinPermutation(int i): Perlin's table p[i & 255] (the object's seed); faster than a const array of your own",
  "float valueNoise3(vec3 p, int seed): value noise, the object's Interpolation",
  'float valueNoise2(vec2 p, int seed): 2D value noise',
  'float simplexNoise3(vec3 p): simplex noise',
  'float worleyNoise3(vec3 p, int seed): Worley as the fractals use it, 2r − 1',
  "float worleyDistance3(vec3 p, int seed): Worley's raw distance (f1 by default)",
  "NOISE_PERIOD: defined (in cells) when the object's Period is set; wrap your lattice with it to tile",
];
