import { describe, expect, it, test } from 'vitest';
import { LEVEL_SHARES, fbmStats, surfaceHeights, surfaceLevels, type NoiseAt } from '../../src/noise/stats';
import { fbm, type Fbm } from '../../src/noise/fbm';

const base: Fbm = { octaves: 5, persistence: 0.5, lacunarity: 2.1, frequency: 1.2, seed: 0 };

describe('fbmStats', () => {
  test("Perlin's fBm is centred on 0 with a spread of about 0.16; ridged sits high, turbulence low", () => {
    const perlin = fbmStats(base);
    expect(Math.abs(perlin.mean)).toBeLessThan(0.02);
    expect(perlin.std).toBeGreaterThan(0.13);
    expect(perlin.std).toBeLessThan(0.19);
    const ridged = fbmStats({ ...base, fractal: 'ridged' });
    expect(ridged.mean).toBeGreaterThan(0.5);
    expect(ridged.std).toBeGreaterThan(0.08);
    expect(ridged.std).toBeLessThan(0.2);
    const turbulence = fbmStats({ ...base, fractal: 'turbulence' });
    expect(turbulence.mean).toBeGreaterThan(0.15);
    expect(turbulence.mean).toBeLessThan(0.3);
  });

  test("Worley's returns and metrics sit where their distances put them", () => {
    const worley = (worleyReturn: Fbm['worleyReturn'], distance: Fbm['distance']) =>
      fbmStats({ ...base, basis: 'worley', worleyReturn, distance, jitter: 1 }).mean;
    expect(worley('f2', 'manhattan')).toBeGreaterThan(0.9);
    expect(worley('f2-f1', 'euclidean')).toBeLessThan(-0.4);
    expect(Math.abs(worley('f1', 'euclidean'))).toBeLessThan(0.15);
  });

  test('more octaves averaged narrow the spread: one octave of Perlin spreads wider than six', () => {
    expect(fbmStats({ ...base, octaves: 1 }).std).toBeGreaterThan(1.2 * fbmStats({ ...base, octaves: 6 }).std);
  });
});

describe('surfaceLevels', () => {
  test('are the heights at each sixteenth of the sphere, lowest first', () => {
    const levels = surfaceLevels({ ...base, octaves: 6, frequency: 1.4 }, 2048);
    expect(levels).toHaveLength(LEVEL_SHARES + 1);
    for (let i = 1; i < levels.length; i++) expect(levels[i]!).toBeGreaterThanOrEqual(levels[i - 1]!);
  });

  test("split the sphere into sixteenths: an independent sample of uniform points lies i/16 below level i, for every basis, return and fractal, at the app's counts", () => {
    // Uniform points on the sphere from normalised Gaussian triples (Box–Muller on a seeded LCG), not the spiral.
    let state = 12345;
    const uniform = (): number => ((state = (Math.imul(state, 1664525) + 1013904223) >>> 0) + 0.5) / 2 ** 32;
    const gauss = (): number => Math.sqrt(-2 * Math.log(uniform())) * Math.cos(2 * Math.PI * uniform());
    const points = Array.from({ length: 4000 }, () => {
      const v = [gauss(), gauss(), gauss()];
      const r = Math.hypot(...v);
      return v.map((x) => x / r) as [number, number, number];
    });
    const cases: Fbm[] = [
      ...(['fbm', 'ridged', 'turbulence'] as const).map((fractal) => ({
        ...base,
        octaves: 6,
        frequency: 1.4,
        fractal,
      })),
      ...(['f1', 'f2', 'f2-f1'] as const).map((worleyReturn) => ({
        ...base,
        octaves: 4,
        frequency: 1.4,
        basis: 'worley' as const,
        worleyReturn,
        distance: 'euclidean' as const,
        jitter: 1,
      })),
      { ...base, octaves: 4, frequency: 1.4, basis: 'value', interpolation: 'quintic' },
      { ...base, octaves: 6, frequency: 1.4, basis: 'simplex', warp: 0.6 },
      {
        ...base,
        octaves: 3,
        frequency: 1.4,
        basis: 'gabor',
        gaborFrequency: 1,
        bandwidth: 1.5,
        impulses: 8,
        isotropic: true,
      },
    ];
    // The custom basis is measured through a NoiseAt (the GPU's float32 values): here a stand-in of
    // the default template's value noise with cosine interpolation.
    const custom = { ...base, octaves: 5, frequency: 1.4, basis: 'value', interpolation: 'cosine' } satisfies Fbm;
    const customAt: NoiseAt = (p) =>
      Float32Array.from({ length: p.length / 3 }, (_, k) => fbm(p[3 * k]!, p[3 * k + 1]!, p[3 * k + 2]!, custom));
    const all: { name: string; noise: Fbm | NoiseAt; at: (x: number, y: number, z: number) => number; n: number }[] = [
      // The app's counts (palette-levels.ts): 512 points, Gabor 128 (its kernels cost twenty times
      // more), where a sixteenth's level moves further.
      ...cases.map((s) => ({
        name: `${s.basis ?? 'perlin'} ${s.fractal ?? 'fbm'} ${s.worleyReturn ?? ''}`,
        noise: s,
        at: (x: number, y: number, z: number) => fbm(x, y, z, s),
        n: s.basis === 'gabor' ? 128 : 512,
      })),
      { name: 'custom', noise: customAt, at: (x, y, z) => Math.fround(fbm(x, y, z, custom)), n: 512 },
    ];
    for (const { name, noise, at, n } of all) {
      const levels = surfaceLevels(noise, n);
      expect(levels).toHaveLength(LEVEL_SHARES + 1);
      const heights = points.map(([x, y, z]) => at(x, y, z));
      for (const i of [2, 4, 8, 12, 14]) {
        const below = heights.filter((h) => h < levels[i]!).length / heights.length;
        expect(Math.abs(below - i / LEVEL_SHARES), `${name} level ${i}`).toBeLessThan(0.035);
      }
    }
  });

  test("follow each fractal's own range: ridged sits in [0, 1], above fBm's middle", () => {
    const fbmLevels = surfaceLevels(base);
    const ridged = surfaceLevels({ ...base, fractal: 'ridged' });
    expect(ridged[0]!).toBeGreaterThanOrEqual(0);
    expect(ridged[LEVEL_SHARES]!).toBeLessThanOrEqual(1);
    // fBm's median is near 0, ridged's well above it: a fixed sea level would drown one and dry the other.
    expect(Math.abs(fbmLevels[LEVEL_SHARES / 2]!)).toBeLessThan(0.08);
    expect(ridged[LEVEL_SHARES / 2]!).toBeGreaterThan(0.4);
  });
});

describe('surfaceHeights without a gradient', () => {
  // A noise known everywhere: the height of the point along x.
  const along: NoiseAt = (points) => Float64Array.from({ length: points.length / 3 }, (_, k) => points[3 * k]!);
  it('hands the search the lowest and the highest points, each with its sign and signed value, and keeps the extremes it climbs to', () => {
    const asked: { starts: [number, number, number][]; value: number[]; signs: number[] }[] = [];
    const climbed = surfaceHeights(along, 256, {
      climbers: 4,
      search: (starts, value, signs) => {
        asked.push({ starts, value, signs });
        // Each start climbs 0.5 further in its own direction.
        return value.map((v) => v + 0.5);
      },
    });
    expect(asked).toHaveLength(1);
    const { starts, value, signs } = asked[0]!;
    expect(signs).toEqual([-1, -1, -1, -1, 1, 1, 1, 1]);
    // The four lowest x first (as −f), then the four highest.
    const xs = starts.map((p) => p[0]);
    expect(Math.max(...xs.slice(0, 4))).toBeLessThan(-0.9);
    expect(Math.min(...xs.slice(4))).toBeGreaterThan(0.9);
    expect(value).toEqual(xs.map((x, i) => signs[i]! * x));
    // The lowest is −(the best −f), the highest the best f: each 0.5 past the start's own.
    expect(climbed.lowest).toBeCloseTo(Math.min(...xs) - 0.5, 12);
    expect(climbed.highest).toBeCloseTo(Math.max(...xs) + 0.5, 12);
    // Without a search, or with none to climb, the levels' own ends.
    const plain = surfaceHeights(along, 256);
    expect([plain.lowest, plain.highest]).toEqual([plain.levels[0], plain.levels[plain.levels.length - 1]]);
    expect(surfaceHeights(along, 256, { climbers: 0, search: () => [9] }).highest).toBe(plain.highest);
  });
});
