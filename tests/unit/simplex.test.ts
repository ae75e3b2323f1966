import { describe, expect, it } from 'vitest';
import { cornerHashes, gradVec, permutationTable } from '../../src/noise/perlin';
import { SIMPLEX_G3, SIMPLEX_R2, SIMPLEX_SCALE, simplexNoise3, simplexNoise3d } from '../../src/noise/simplex';

let s = 99;
const rnd = (): number => (s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 4294967296;

/** A point of space from skewed-lattice cell (i, j, k) and offset (x0, y0, z0) inside it. */
function unskew(i: number, j: number, k: number, x0: number, y0: number, z0: number): [number, number, number] {
  const t = (i + j + k) * SIMPLEX_G3;
  return [i - t + x0, j - t + y0, k - t + z0];
}

/** Simplex noise as the textbook skews it, whole: s = (x + y + z) / 3, the cell, its simplex
 * from the order of the offsets, four kernels. The twin skews in parts, for float32's sake. */
function textbook(x: number, y: number, z: number, p = permutationTable(0)): number {
  const s = (x + y + z) / 3;
  const [i, j, k] = [Math.floor(x + s), Math.floor(y + s), Math.floor(z + s)];
  const t = (i + j + k) * SIMPLEX_G3;
  const d0 = [x - (i - t), y - (j - t), z - (k - t)] as const;
  const [a, b, c] = d0;
  const [o1, o2] =
    a >= b
      ? b >= c
        ? [
            [1, 0, 0],
            [1, 1, 0],
          ]
        : a >= c
          ? [
              [1, 0, 0],
              [1, 0, 1],
            ]
          : [
              [0, 0, 1],
              [1, 0, 1],
            ]
      : b < c
        ? [
            [0, 0, 1],
            [0, 1, 1],
          ]
        : a < c
          ? [
              [0, 1, 0],
              [0, 1, 1],
            ]
          : [
              [0, 1, 0],
              [1, 1, 0],
            ];
  const h = cornerHashes(i & 255, j & 255, k & 255, p);
  let sum = 0;
  [[0, 0, 0], o1!, o2!, [1, 1, 1]].forEach((o, n) => {
    const d = d0.map((v, axis) => v - o[axis]! + n * SIMPLEX_G3);
    const r = SIMPLEX_R2 - (d[0]! ** 2 + d[1]! ** 2 + d[2]! ** 2);
    if (r <= 0) return;
    const g = gradVec(h[o[0]! + 2 * o[1]! + 4 * o[2]!]!);
    sum += r ** 4 * (g[0] * d[0]! + g[1] * d[1]! + g[2] * d[2]!);
  });
  return sum * SIMPLEX_SCALE;
}

describe('simplex noise', () => {
  it("is the textbook's simplex noise, skewed whole, at 3,000 points; and 0 at every vertex of its lattice", () => {
    const seven = permutationTable(7);
    for (let n = 0; n < 3000; n++) {
      const [x, y, z] = [rnd() * 200 - 100, rnd() * 200 - 100, rnd() * 200 - 100];
      expect(simplexNoise3(x, y, z), `${x}, ${y}, ${z}`).toBeCloseTo(textbook(x, y, z), 10);
      if (n % 10 === 0) expect(simplexNoise3(x, y, z, seven)).toBeCloseTo(textbook(x, y, z, seven), 10);
    }
    for (let n = 0; n < 500; n++) {
      const [x, y, z] = unskew(
        Math.floor(rnd() * 64 - 32),
        Math.floor(rnd() * 64 - 32),
        Math.floor(rnd() * 64 - 32),
        0,
        0,
        0,
      );
      expect(Math.abs(simplexNoise3(x, y, z))).toBeLessThan(1e-12);
    }
  });

  it('spans about ±1 and averages 0', () => {
    let lo = Infinity,
      hi = -Infinity,
      sum = 0;
    const n = 200_000;
    for (let i = 0; i < n; i++) {
      const v = simplexNoise3(rnd() * 512 - 256, rnd() * 512 - 256, rnd() * 512 - 256);
      lo = Math.min(lo, v);
      hi = Math.max(hi, v);
      sum += v;
    }
    expect(hi).toBeLessThanOrEqual(1.0005);
    expect(lo).toBeGreaterThanOrEqual(-1.0005);
    expect(Math.min(hi, -lo)).toBeGreaterThan(0.85);
    expect(Math.abs(sum / n)).toBeLessThan(0.01);
  });

  it('has the analytic gradient its value has', () => {
    const h = 1e-6;
    for (let n = 0; n < 2000; n++) {
      const [x, y, z] = [rnd() * 100 - 50, rnd() * 100 - 50, rnd() * 100 - 50];
      const [, gx, gy, gz] = simplexNoise3d(x, y, z);
      const fd = [
        (simplexNoise3(x + h, y, z) - simplexNoise3(x - h, y, z)) / (2 * h),
        (simplexNoise3(x, y + h, z) - simplexNoise3(x, y - h, z)) / (2 * h),
        (simplexNoise3(x, y, z + h) - simplexNoise3(x, y, z - h)) / (2 * h),
      ];
      expect(Math.hypot(gx - fd[0]!, gy - fd[1]!, gz - fd[2]!)).toBeLessThan(1e-5);
    }
  });

  it('is smooth across simplex faces: value and gradient agree on both sides of every kind of face', () => {
    const e = 1e-9;
    let faces = 0;
    for (let n = 0; n < 3000; n++) {
      const [i, j, k] = [Math.floor(rnd() * 64 - 32), Math.floor(rnd() * 64 - 32), Math.floor(rnd() * 64 - 32)];
      const a = rnd(),
        b = rnd(),
        c = rnd();
      // A face inside the cube (x0 = y0, y0 = z0 or x0 = z0), crossed along its normal; or the
      // cube's own face x0 = 0, crossed along x.
      const kind = n % 4;
      const [x0, y0, z0] = kind === 0 ? [a, a, b] : kind === 1 ? [a, b, b] : kind === 2 ? [a, b, a] : [0, b, c];
      const normal = kind === 0 ? [1, -1, 0] : kind === 1 ? [0, 1, -1] : kind === 2 ? [1, 0, -1] : [1, 0, 0];
      const [x, y, z] = unskew(i, j, k, x0, y0, z0);
      const before = simplexNoise3d(x - e * normal[0]!, y - e * normal[1]!, z - e * normal[2]!);
      const after = simplexNoise3d(x + e * normal[0]!, y + e * normal[1]!, z + e * normal[2]!);
      expect(Math.abs(after[0] - before[0])).toBeLessThan(1e-7);
      expect(Math.hypot(after[1] - before[1], after[2] - before[2], after[3] - before[3])).toBeLessThan(1e-6);
      faces++;
    }
    expect(faces).toBe(3000);
  });

  it("is seeded through Perlin's table: another seed is another noise", () => {
    const perm = permutationTable(7);
    let differ = 0;
    for (let n = 0; n < 200; n++) {
      const [x, y, z] = [rnd() * 40, rnd() * 40, rnd() * 40];
      if (Math.abs(simplexNoise3(x, y, z) - simplexNoise3(x, y, z, perm)) > 0.05) differ++;
    }
    expect(differ).toBeGreaterThan(100);
  });
});
