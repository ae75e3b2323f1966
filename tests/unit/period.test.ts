import { describe, expect, it } from 'vitest';
import { BASES, PERIODIC_BASES, TWIN_BASES, fbm, octaveFrequency, type Basis, type Fbm } from '../../src/noise/fbm';
import { improvedNoise3, permutationTable } from '../../src/noise/perlin';
import { valueNoise3 } from '../../src/noise/value';
import { worleyNoise3 } from '../../src/noise/worley';

let s = 5;
const rnd = (): number => (s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 4294967296;

describe('periodic noise', () => {
  const perm = permutationTable(3);
  const bases: [string, number, (x: number, y: number, z: number) => number][] = [
    ['perlin', 24, (x, y, z) => improvedNoise3(x, y, z, perm, 24)],
    ['value, cubic', 7, (x, y, z) => valueNoise3(x, y, z, 'cubic', 1, 7)],
    ['worley, f2', 5, (x, y, z) => worleyNoise3(x, y, z, { return: 'f2', period: 5, seed: 4 })],
  ];
  for (const [name, period, noise] of bases) {
    it(`${name} repeats every ${period} cells along each axis, and differs within the period`, () => {
      let differ = 0;
      for (let n = 0; n < 500; n++) {
        const [x, y, z] = [rnd() * 200 - 100, rnd() * 200 - 100, rnd() * 200 - 100];
        const v = noise(x, y, z);
        // Whole shifts are exact in float64, so the values are equal, not close.
        expect(noise(x + period, y, z)).toBe(v);
        expect(noise(x, y - 3 * period, z)).toBe(v);
        expect(noise(x, y, z + period)).toBe(v);
        if (Math.abs(noise(x + period / 2, y, z) - v) > 1e-3) differ++;
      }
      expect(differ).toBeGreaterThan(400);
    });
  }

  it('is the plain noise inside the first period', () => {
    for (let n = 0; n < 500; n++) {
      const [x, y, z] = [rnd() * 30, rnd() * 30, rnd() * 30];
      expect(improvedNoise3(x, y, z, perm, 32)).toBe(improvedNoise3(x, y, z, perm));
    }
  });

  it('an fBm whose octaves all see a period of the same cells repeats after it at frequency 1 and lacunarity 2', () => {
    // Octave i samples the basis at 2^i p: a shift of the period moves it 2^i periods.
    const f: Fbm = { octaves: 5, persistence: 0.5, lacunarity: 2, frequency: 1, period: 16, perm };
    for (let n = 0; n < 200; n++) {
      const [x, y, z] = [rnd() * 50, rnd() * 50, rnd() * 50];
      expect(fbm(x + 16, y, z, f)).toBeCloseTo(fbm(x, y, z, f), 12);
    }
  });

  it('with a period, each octave is a whole multiple of the first (rounded lacunarity^i)', () => {
    const f = { frequency: 1.6, lacunarity: 2.1, period: 8 };
    expect([0, 1, 2, 3, 4].map((i) => octaveFrequency(f, i) / 1.6)).toEqual([1, 2, 4, 9, 19]);
    expect([0, 1, 2, 3].map((i) => octaveFrequency({ ...f, lacunarity: 1.2 }, i) / 1.6)).toEqual([1, 1, 1, 2]);
    // Without one, the lacunarity as it is.
    expect(octaveFrequency({ ...f, period: 0 }, 3)).toBeCloseTo(1.6 * 2.1 ** 3, 12);
  });

  // The custom basis has no twin: its period is its author's word, baked as they say (e2e custom.spec.ts).
  for (const basis of PERIODIC_BASES.filter((b) => TWIN_BASES.includes(b)) as Basis[]) {
    it(`a ${basis} fractal with a period repeats after period / frequency, whatever the lacunarity, warp and fractal`, () => {
      const f: Fbm = {
        octaves: 4,
        persistence: 0.6,
        lacunarity: 2.3,
        frequency: 1.3,
        period: 6,
        basis,
        perm,
        warp: 0.3,
        fractal: 'ridged',
        worleyReturn: 'f2-f1',
        gaborFrequency: 1.5,
        impulses: 4,
      };
      const T = 6 / 1.3;
      let differ = 0;
      for (let n = 0; n < 40; n++) {
        const [x, y, z] = [rnd() * 8 - 4, rnd() * 8 - 4, rnd() * 8 - 4];
        const v = fbm(x, y, z, f);
        expect(fbm(x + T, y, z, f)).toBeCloseTo(v, 9);
        expect(fbm(x, y - T, z, f)).toBeCloseTo(v, 9);
        expect(fbm(x, y, z + 2 * T, f)).toBeCloseTo(v, 9);
        if (Math.abs(fbm(x + T / 2, y, z, f) - v) > 1e-3) differ++;
      }
      expect(differ).toBeGreaterThan(30);
    });
  }

  it('without a period, the same shift lands elsewhere in the noise (and only simplex cannot tile)', () => {
    const f: Fbm = { octaves: 4, persistence: 0.6, lacunarity: 2.3, frequency: 1.3, period: 0, perm };
    const T = 6 / 1.3;
    // No period: the same shift lands elsewhere in the noise.
    const gaps = Array.from({ length: 20 }, () => {
      const [x, y, z] = [rnd() * 8, rnd() * 8, rnd() * 8];
      return Math.abs(fbm(x + T, y, z, f) - fbm(x, y, z, f));
    });
    expect(Math.max(...gaps)).toBeGreaterThan(0.05);
    expect(BASES.filter((b) => !PERIODIC_BASES.includes(b))).toEqual(['simplex']);
  });
});
