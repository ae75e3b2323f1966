// 3D simplex noise (Perlin 2001, in the form Gustavson's notes explain), the float64 reference
// for src/shaders/noise/simplex.glsl. Same names, same constants, same order of operations.
// Space is skewed so that the cube lattice becomes a lattice of simplices (tetrahedra); a point
// sums the kernels of its simplex's 4 corners, not a cube's 8, each corner's gradient from
// Perlin's hash of that corner (the 12 cube edges of gradVec).
import { cornerHashes, gradVec, permutationTable } from './perlin';

/** Skew (x, y, z) by (x + y + z) F3 onto the cube lattice; unskew by G3. */
export const SIMPLEX_F3 = 1 / 3;
export const SIMPLEX_G3 = 1 / 6;
/**
 * The kernel (r² - |d|²)⁴ reaches r² = 1/2: the distance from a corner to the far faces of the
 * simplices around it, so a kernel is zero before the point could leave them, and the sum has no
 * creases where the simplices meet (0.6, also seen, leaves steps there).
 */
export const SIMPLEX_R2 = 0.5;
/** Brings the sum to ±1: its largest value, found by climbing its gradient, is 0.98854 × 76 (tests/unit/noise.test.ts checks the range). */
export const SIMPLEX_SCALE = 76.88;

const REFERENCE = permutationTable(0);
/** A multiple of 3 that makes any lattice sum within ±3·2²⁰ positive, for its remainder. */
const SKEW_OFFSET = 3 * 2 ** 20;
type Jet = [number, number, number, number];

/**
 * The simplex containing the skewed point, as the second and third corners' offsets from the
 * first: the axes in decreasing order of x0, y0, z0.
 */
export function simplexCorners(
  x0: number,
  y0: number,
  z0: number,
): [[number, number, number], [number, number, number]] {
  if (x0 >= y0) {
    if (y0 >= z0)
      return [
        [1, 0, 0],
        [1, 1, 0],
      ];
    if (x0 >= z0)
      return [
        [1, 0, 0],
        [1, 0, 1],
      ];
    return [
      [0, 0, 1],
      [1, 0, 1],
    ];
  }
  if (y0 < z0)
    return [
      [0, 0, 1],
      [0, 1, 1],
    ];
  if (x0 < z0)
    return [
      [0, 1, 0],
      [0, 1, 1],
    ];
  return [
    [0, 1, 0],
    [1, 1, 0],
  ];
}

/** Simplex noise and its analytic gradient: [n, dn/dx, dn/dy, dn/dz]. With a period the corner
 * hashes wrap as Perlin's do (the GLSL shares their tables); that does not make it tile. */
export function simplexNoise3d(x: number, y: number, z: number, p: Uint8Array = REFERENCE, period = 0): Jet {
  // Skewed in parts, p = P + f with P on the cube lattice: P's skew is m whole cells and r thirds,
  // so only small numbers meet f, and float32 (in the GLSL) keeps the offsets exact far out.
  const X = Math.floor(x),
    Y = Math.floor(y),
    Z = Math.floor(z);
  const fx = x - X,
    fy = y - Y,
    fz = z - Z;
  const sum = X + Y + Z;
  const r = (sum + SKEW_OFFSET) % 3,
    m = (sum - r) / 3;
  const fs = fx + fy + fz;
  const cx = Math.floor(fx + (r + fs) * SIMPLEX_F3),
    cy = Math.floor(fy + (r + fs) * SIMPLEX_F3),
    cz = Math.floor(fz + (r + fs) * SIMPLEX_F3);
  const t = (r + cx + cy + cz) * SIMPLEX_G3;
  const x0 = fx - cx + t,
    y0 = fy - cy + t,
    z0 = fz - cz + t;
  const i = X + m + cx,
    j = Y + m + cy,
    k = Z + m + cz;
  const [o1, o2] = simplexCorners(x0, y0, z0);
  // The cube's 8 corner hashes, 000, 100, 010, 110, 001, 101, 011, 111: a simplex uses 4.
  const h = period ? cornerHashes(i, j, k, p, period) : cornerHashes(i & 255, j & 255, k & 255, p);
  const out: Jet = [0, 0, 0, 0];
  const offsets: [number, number, number][] = [[0, 0, 0], o1, o2, [1, 1, 1]];
  offsets.forEach((o, n) => {
    const dx = x0 - o[0] + n * SIMPLEX_G3,
      dy = y0 - o[1] + n * SIMPLEX_G3,
      dz = z0 - o[2] + n * SIMPLEX_G3;
    const r = SIMPLEX_R2 - (dx * dx + dy * dy + dz * dz);
    if (r <= 0) return;
    const g = gradVec(h[o[0] + 2 * o[1] + 4 * o[2]]!);
    const gd = g[0] * dx + g[1] * dy + g[2] * dz;
    const r2 = r * r,
      r4 = r2 * r2;
    // d/dp of r⁴ (g · d) = r⁴ g - 8 r³ (g · d) d
    out[0] += r4 * gd;
    out[1] += r4 * g[0] - 8 * r2 * r * gd * dx;
    out[2] += r4 * g[1] - 8 * r2 * r * gd * dy;
    out[3] += r4 * g[2] - 8 * r2 * r * gd * dz;
  });
  return out.map((v) => v * SIMPLEX_SCALE) as Jet;
}

export function simplexNoise3(x: number, y: number, z: number, p: Uint8Array = REFERENCE, period = 0): number {
  return simplexNoise3d(x, y, z, p, period)[0];
}
