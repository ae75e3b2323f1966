import { describe, expect, it } from 'vitest';
import { PERMUTATION, improvedNoise3, improvedNoise3d, permutationTable } from '../../src/noise/perlin';
import { fbm, fbmD } from '../../src/noise/fbm';

/** The first entries of seeds 1's and 42's tables, as the shuffle has made them since it was written (ab160e4). */
const SEED_1 = [209, 124, 43, 91, 36, 231, 105, 7];
const SEED_42 = [122, 81, 196, 24, 157, 154, 197, 95];

describe('Improved Noise reference', () => {
  it("matches Ken Perlin's Java reference", () => {
    expect(improvedNoise3(3.14, 42, 7)).toBe(0.13691995878400012);
  });

  it('uses a permutation of 0..255, doubled', () => {
    expect([...PERMUTATION].sort((a, b) => a - b)).toEqual([...Array(256).keys()]);
    const p = permutationTable(0);
    expect(p.length).toBe(512);
    expect(Array.from(p.subarray(256))).toEqual(Array.from(p.subarray(0, 256)));
  });

  it('is zero on lattice points, including negative ones', () => {
    for (const [x, y, z] of [
      [0, 0, 0],
      [1, 2, 3],
      [-5, 7, -300],
      [1000, -1000, 255],
    ] as const) {
      expect(improvedNoise3(x, y, z)).toBe(0);
    }
  });

  it("seed 0 is Perlin's own table; any other seed's is that of the links saved with it, and any entry may land anywhere", () => {
    expect(Array.from(permutationTable(0).subarray(0, 256))).toEqual(PERMUTATION);
    // A saved link's seed must draw the noise it drew: the shuffle's first entries, pinned.
    expect(Array.from(permutationTable(1).subarray(0, 8))).toEqual(SEED_1);
    expect(Array.from(permutationTable(42).subarray(0, 8))).toEqual(SEED_42);
    // Fisher–Yates: an entry may stay where it is. Over 2,000 seeds the last stays about 8 times.
    let stayed = 0;
    for (let seed = 1; seed <= 2000; seed++) stayed += permutationTable(seed)[255] === PERMUTATION[255] ? 1 : 0;
    expect(stayed).toBeGreaterThan(0);
    expect(stayed).toBeLessThan(30);
  });

  it('shuffles the table for a non-zero seed, deterministically', () => {
    const a = permutationTable(7),
      b = permutationTable(7),
      c = permutationTable(8);
    expect(Array.from(a)).toEqual(Array.from(b));
    expect(Array.from(a)).not.toEqual(Array.from(c));
    expect([...a.subarray(0, 256)].sort((x, y) => x - y)).toEqual([...Array(256).keys()]);
  });

  it('has an analytic gradient that agrees with finite differences', () => {
    const h = 1e-6;
    for (const [x, y, z] of [
      [0.3, 1.7, -2.2],
      [10.5, -3.25, 7.75],
      [-0.9, -0.1, 0.6],
    ] as const) {
      const [, gx, gy, gz] = improvedNoise3d(x, y, z);
      expect(gx).toBeCloseTo((improvedNoise3(x + h, y, z) - improvedNoise3(x - h, y, z)) / (2 * h), 5);
      expect(gy).toBeCloseTo((improvedNoise3(x, y + h, z) - improvedNoise3(x, y - h, z)) / (2 * h), 5);
      expect(gz).toBeCloseTo((improvedNoise3(x, y, z + h) - improvedNoise3(x, y, z - h)) / (2 * h), 5);
    }
  });
});

describe('fBm reference', () => {
  const s = { octaves: 6, persistence: 0.5, lacunarity: 2, frequency: 1.3 };

  it('is the weighted sum of its octaves, divided by the sum of their amplitudes', () => {
    const one = fbm(0.37, 0.51, -0.2, { ...s, octaves: 1 });
    expect(one).toBe(improvedNoise3(0.37 * 1.3, 0.51 * 1.3, -0.2 * 1.3));
    const two = fbm(0.37, 0.51, -0.2, { ...s, octaves: 2 });
    expect(two * 1.5).toBeCloseTo(one + 0.5 * improvedNoise3(0.37 * 2.6, 0.51 * 2.6, -0.2 * 2.6), 12);
  });

  it("keeps the basis's range at any octaves and persistence, so Amplitude is a fraction of the radius", () => {
    // Persistence 1 and 10 octaves summed to about ±3.4 before the division.
    let worst = 0;
    for (const persistence of [0, 0.5, 1]) {
      for (const octaves of [1, 10]) {
        for (let i = 0; i < 4000; i++) {
          const t = i * 0.7548776662,
            u = i * 0.569840291;
          const v = fbm(3 * Math.sin(t), 3 * Math.cos(u), 3 * Math.sin(t + u), {
            octaves,
            persistence,
            lacunarity: 2,
            frequency: 1.7,
          });
          worst = Math.max(worst, Math.abs(v));
        }
      }
    }
    expect(worst).toBeLessThanOrEqual(1.05);
    expect(worst).toBeGreaterThan(0.5);
  });

  it('fbmD gives the same value and a gradient matching finite differences', () => {
    const h = 1e-6;
    const [x, y, z] = [0.4, -0.7, 0.2];
    const d = fbmD(x, y, z, s);
    expect(d[0]).toBeCloseTo(fbm(x, y, z, s), 12);
    expect(d[1]).toBeCloseTo((fbm(x + h, y, z, s) - fbm(x - h, y, z, s)) / (2 * h), 4);
    expect(d[3]).toBeCloseTo((fbm(x, y, z + h, s) - fbm(x, y, z - h, s)) / (2 * h), 4);
  });
});
