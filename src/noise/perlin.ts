// Ken Perlin's Improved Noise (2002), the float64 reference for src/shaders/noise/perlin.glsl.
// Same names, same constants, same order of operations.
import { wrap } from './hash';

/** Perlin's reference permutation of 0..255. */
export const PERMUTATION: readonly number[] = [
  151, 160, 137, 91, 90, 15, 131, 13, 201, 95, 96, 53, 194, 233, 7, 225, 140, 36, 103, 30, 69, 142, 8, 99, 37, 240, 21,
  10, 23, 190, 6, 148, 247, 120, 234, 75, 0, 26, 197, 62, 94, 252, 219, 203, 117, 35, 11, 32, 57, 177, 33, 88, 237, 149,
  56, 87, 174, 20, 125, 136, 171, 168, 68, 175, 74, 165, 71, 134, 139, 48, 27, 166, 77, 146, 158, 231, 83, 111, 229,
  122, 60, 211, 133, 230, 220, 105, 92, 41, 55, 46, 245, 40, 244, 102, 143, 54, 65, 25, 63, 161, 1, 216, 80, 73, 209,
  76, 132, 187, 208, 89, 18, 169, 200, 196, 135, 130, 116, 188, 159, 86, 164, 100, 109, 198, 173, 186, 3, 64, 52, 217,
  226, 250, 124, 123, 5, 202, 38, 147, 118, 126, 255, 82, 85, 212, 207, 206, 59, 227, 47, 16, 58, 17, 182, 189, 28, 42,
  223, 183, 170, 213, 119, 248, 152, 2, 44, 154, 163, 70, 221, 153, 101, 155, 167, 43, 172, 9, 129, 22, 39, 253, 19, 98,
  108, 110, 79, 113, 224, 232, 178, 185, 112, 104, 218, 246, 97, 228, 251, 34, 242, 193, 238, 210, 144, 12, 191, 179,
  162, 241, 81, 51, 145, 235, 249, 14, 239, 107, 49, 192, 214, 31, 181, 199, 106, 157, 184, 84, 204, 176, 115, 121, 50,
  45, 127, 4, 150, 254, 138, 236, 205, 93, 222, 114, 67, 29, 24, 72, 243, 141, 128, 195, 78, 66, 215, 61, 156, 180,
];

/**
 * The 512-entry table p[] (the permutation written twice, so p[i + 1] never needs a wrap).
 * Seed 0 is Perlin's table; any other seed shuffles it (Fisher–Yates driven by mulberry32).
 */
export function permutationTable(seed = 0): Uint8Array {
  const base = PERMUTATION.slice();
  if (seed !== 0) {
    let s = seed >>> 0;
    const random = (): number => {
      s = (s + 0x6d2b79f5) >>> 0;
      let t = s;
      t = Math.imul(t ^ (t >>> 15), t | 1);
      t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
      return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
    };
    for (let i = 255; i > 0; i--) {
      const j = Math.floor(random() * (i + 1));
      [base[i], base[j]] = [base[j]!, base[i]!];
    }
  }
  const p = new Uint8Array(512);
  for (let i = 0; i < 512; i++) p[i] = base[i & 255]!;
  return p;
}

const REFERENCE = permutationTable(0);

export const fade = (t: number): number => t * t * t * (t * (t * 6 - 15) + 10);
/** d fade / dt = 30 t^2 (t - 1)^2 */
export const fadeDerivative = (t: number): number => 30 * t * t * (t - 1) * (t - 1);
export const lerp = (t: number, a: number, b: number): number => a + t * (b - a);

/** One of the 12 cube-edge directions (16 entries, 4 repeated), picked by the low 4 bits. */
export function gradVec(hash: number): [number, number, number] {
  const h = hash & 15;
  const su = (h & 1) === 0 ? 1 : -1;
  const sv = (h & 2) === 0 ? 1 : -1;
  const g: [number, number, number] = [0, 0, 0];
  g[h < 8 ? 0 : 1] += su;
  g[h < 4 ? 1 : h === 12 || h === 14 ? 0 : 2] += sv;
  return g;
}

/** dot(gradVec(hash), (x, y, z)), without building the vector: Perlin's own form. */
export function grad(hash: number, x: number, y: number, z: number): number {
  const h = hash & 15;
  const u = h < 8 ? x : y;
  const v = h < 4 ? y : h === 12 || h === 14 ? x : z;
  return ((h & 1) === 0 ? u : -u) + ((h & 2) === 0 ? v : -v);
}

/**
 * The hashes of the 8 cell corners, in the order 000, 100, 010, 110, 001, 101, 011, 111. With a
 * period each corner's lattice point is wrapped first, p[p[p[X] + Y] + Z] (X, Y, Z mod period).
 */
export function cornerHashes(X: number, Y: number, Z: number, p: Uint8Array, period = 0): number[] {
  if (period) {
    const x = [wrap(X, period), wrap(X + 1, period)],
      y = [wrap(Y, period), wrap(Y + 1, period)],
      z = [wrap(Z, period), wrap(Z + 1, period)];
    const h = (i: number, j: number, k: number): number => p[p[p[x[i]!]! + y[j]!]! + z[k]!]!;
    return [h(0, 0, 0), h(1, 0, 0), h(0, 1, 0), h(1, 1, 0), h(0, 0, 1), h(1, 0, 1), h(0, 1, 1), h(1, 1, 1)];
  }
  const A = p[X]! + Y,
    AA = p[A]! + Z,
    AB = p[A + 1]! + Z;
  const B = p[X + 1]! + Y,
    BA = p[B]! + Z,
    BB = p[B + 1]! + Z;
  return [p[AA]!, p[BA]!, p[AB]!, p[BB]!, p[AA + 1]!, p[BA + 1]!, p[AB + 1]!, p[BB + 1]!];
}

/** Improved Noise at (x, y, z); range about [-1, 1], 0 on every lattice point. With a period
 * (lattice cells, up to 256; 0 for none) it repeats every `period` along each axis. */
export function improvedNoise3(x: number, y: number, z: number, p: Uint8Array = REFERENCE, period = 0): number {
  const fx = Math.floor(x),
    fy = Math.floor(y),
    fz = Math.floor(z);
  const h = period ? cornerHashes(fx, fy, fz, p, period) : cornerHashes(fx & 255, fy & 255, fz & 255, p);
  x -= fx;
  y -= fy;
  z -= fz;
  const u = fade(x),
    v = fade(y),
    w = fade(z);
  return lerp(
    w,
    lerp(
      v,
      lerp(u, grad(h[0]!, x, y, z), grad(h[1]!, x - 1, y, z)),
      lerp(u, grad(h[2]!, x, y - 1, z), grad(h[3]!, x - 1, y - 1, z)),
    ),
    lerp(
      v,
      lerp(u, grad(h[4]!, x, y, z - 1), grad(h[5]!, x - 1, y, z - 1)),
      lerp(u, grad(h[6]!, x, y - 1, z - 1), grad(h[7]!, x - 1, y - 1, z - 1)),
    ),
  );
}

/** Improved Noise and its analytic gradient: [n, dn/dx, dn/dy, dn/dz]. */
export function improvedNoise3d(
  x: number,
  y: number,
  z: number,
  p: Uint8Array = REFERENCE,
  period = 0,
): [number, number, number, number] {
  const fx = Math.floor(x),
    fy = Math.floor(y),
    fz = Math.floor(z);
  x -= fx;
  y -= fy;
  z -= fz;
  const u = fade(x),
    v = fade(y),
    w = fade(z);
  const h = period ? cornerHashes(fx, fy, fz, p, period) : cornerHashes(fx & 255, fy & 255, fz & 255, p);
  const g = h.map(gradVec);
  const d: [number, number, number][] = [
    [x, y, z],
    [x - 1, y, z],
    [x, y - 1, z],
    [x - 1, y - 1, z],
    [x, y, z - 1],
    [x - 1, y, z - 1],
    [x, y - 1, z - 1],
    [x - 1, y - 1, z - 1],
  ];
  const n = g.map((gi, i) => gi[0] * d[i]![0] + gi[1] * d[i]![1] + gi[2] * d[i]![2]);
  const [n000, n100, n010, n110, n001, n101, n011, n111] = n as [
    number,
    number,
    number,
    number,
    number,
    number,
    number,
    number,
  ];

  const value = lerp(
    w,
    lerp(v, lerp(u, n000, n100), lerp(u, n010, n110)),
    lerp(v, lerp(u, n001, n101), lerp(u, n011, n111)),
  );

  // n = k0 + k1 u + k2 v + k3 w + k4 uv + k5 vw + k6 wu + k7 uvw, differentiated through the fade.
  const k1 = n100 - n000,
    k2 = n010 - n000,
    k3 = n001 - n000;
  const k4 = n000 - n100 - n010 + n110,
    k5 = n000 - n010 - n001 + n011,
    k6 = n000 - n100 - n001 + n101;
  const k7 = -n000 + n100 + n010 - n110 + n001 - n101 - n011 + n111;
  const du = fadeDerivative(x),
    dv = fadeDerivative(y),
    dw = fadeDerivative(z);
  const out: [number, number, number, number] = [value, 0, 0, 0];
  for (let a = 0; a < 3; a++) {
    // The corners' gradients, blended with the same weights as the values.
    const ga = (i: number): number => g[i]![a]!;
    out[a + 1] = lerp(
      w,
      lerp(v, lerp(u, ga(0), ga(1)), lerp(u, ga(2), ga(3))),
      lerp(v, lerp(u, ga(4), ga(5)), lerp(u, ga(6), ga(7))),
    );
  }
  out[1] += du * (k1 + k4 * v + k6 * w + k7 * v * w);
  out[2] += dv * (k2 + k4 * u + k5 * w + k7 * u * w);
  out[3] += dw * (k3 + k5 * v + k6 * u + k7 * u * v);
  return out;
}
