import { expect, test, type Page } from '@playwright/test';
import { PERIODIC_BASES, TWIN_BASES, fbm, type Basis, type Fbm } from '../../src/noise/fbm';
import { integerHash, integerHashBits, sineHash } from '../../src/noise/hash';
import { improvedNoise3, permutationTable } from '../../src/noise/perlin';
import { gaborNoise3 } from '../../src/noise/gabor';
import { simplexNoise3 } from '../../src/noise/simplex';
import { WORLEY_DISTANCES, WORLEY_RETURNS, worleyDistance3 } from '../../src/noise/worley';
import { INTERPOLATIONS, valueNoise2, valueNoise3 } from '../../src/noise/value';
import type { SampleFunction, SampleOptions } from '../../src/gpu/sampler';
import { bandedCoverage } from '../../src/model/climate';
import { openApp } from './helpers';

/**
 * 4608 points as the GPU sees them (float32): random ones at three scales, negative included,
 * out to |x| = 1000, plus exact lattice points and points just either side of cell faces.
 */
function conformancePoints(): Float32Array {
  let s = 12345;
  const rnd = (): number => (s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 4294967296;
  const pts: number[] = [];
  for (const scale of [4, 64, 1000])
    for (let i = 0; i < 1024; i++) pts.push((rnd() * 2 - 1) * scale, (rnd() * 2 - 1) * scale, (rnd() * 2 - 1) * scale);
  for (let i = 0; i < 768; i++)
    pts.push(Math.round((rnd() * 2 - 1) * 300), Math.round((rnd() * 2 - 1) * 300), Math.round((rnd() * 2 - 1) * 300));
  for (let i = 0; i < 768; i++) {
    const c = Math.round((rnd() * 2 - 1) * 50);
    const e = (rnd() < 0.5 ? -1 : 1) * 1e-3 * rnd();
    pts.push(c + e, (rnd() * 2 - 1) * 50, -c - e);
  }
  return new Float32Array(pts);
}

async function gpu(
  page: Page,
  fn: SampleFunction,
  points: Float32Array,
  options?: SampleOptions,
): Promise<Float64Array> {
  const values = await page.evaluate(
    async ([f, p, o]) => Array.from(await window.noiseLab!.sample(f, new Float32Array(p), o)),
    [fn, Array.from(points), options] as const,
  );
  return Float64Array.from(values);
}

function maxError(
  points: Float32Array,
  got: Float64Array,
  reference: (x: number, y: number, z: number) => number,
): { max: number; at: number[] } {
  let max = 0,
    at: number[] = [];
  for (let i = 0; i < got.length; i++) {
    const [x, y, z] = [points[i * 3]!, points[i * 3 + 1]!, points[i * 3 + 2]!];
    const e = Math.abs(got[i]! - reference(x, y, z));
    if (!(e <= max)) {
      max = e;
      at = [x, y, z];
    }
  }
  return { max, at };
}

const points = conformancePoints();

test.describe('GPU noise matches the float64 TypeScript reference', () => {
  test.beforeEach(async ({ page }) => openApp(page, '?t=0&cloud.enabled=false&planet.enabled=false'));

  test('Improved Noise, seed 0 and a shuffled seed', async ({ page }) => {
    expect(points.length / 3).toBeGreaterThanOrEqual(4096);
    const r0 = maxError(points, await gpu(page, 'perlin', points), (x, y, z) => improvedNoise3(x, y, z));
    expect(r0.max, `worst at ${r0.at}`).toBeLessThanOrEqual(1e-4);
    const perm = permutationTable(42);
    const r42 = maxError(points, await gpu(page, 'fbm', points, { octaves: 1, seed: 42 }), (x, y, z) =>
      improvedNoise3(x, y, z, perm),
    );
    expect(r42.max, `worst at ${r42.at}`).toBeLessThanOrEqual(1e-4);
  });

  test('simplex noise, seed 0 and a shuffled seed', async ({ page }) => {
    const r0 = maxError(points, await gpu(page, 'simplex', points), (x, y, z) => simplexNoise3(x, y, z));
    expect(r0.max, `worst at ${r0.at}`).toBeLessThanOrEqual(1e-4);
    const perm = permutationTable(42);
    const r42 = maxError(
      points,
      await gpu(page, 'fbm', points, { octaves: 1, seed: 42, basis: 'simplex' }),
      (x, y, z) => simplexNoise3(x, y, z, perm),
    );
    expect(r42.max, `worst at ${r42.at}`).toBeLessThanOrEqual(1e-4);
  });

  test('Worley noise with each return and distance, jitter 1 and 0.4: the raw distances', async ({ page }) => {
    // sample('worley') is the distance itself (the fractals' 2r - 1 is checked under fBm below).
    // Its values are continuous: where two feature points tie for nearest, f1 and f2 do not jump,
    // so float32's rounding of a tie costs no more than it costs any other point.
    for (const ret of WORLEY_RETURNS) {
      for (const distance of WORLEY_DISTANCES) {
        for (const jitter of [1, 0.4]) {
          const o = { return: ret, distance, jitter, seed: 11 };
          const r = maxError(points, await gpu(page, 'worley', points, o), (x, y, z) => worleyDistance3(x, y, z, o));
          expect(r.max, `${JSON.stringify(o)}, worst at ${r.at}`).toBeLessThanOrEqual(1e-4);
        }
      }
    }
  });

  test('Gabor noise, isotropic and anisotropic, seeded and periodic', async ({ page }) => {
    // Its sum of exponentials and cosines in float32 (the cosine from value.glsl's accurate
    // cos(π t), not the built-in) stays within 1e-6 of the float64 twin here (the issue asks 1e-3):
    // each cell's Poisson count is drawn against the same float32 e^-λ on both sides.
    const cases = [
      {},
      { isotropic: false, orientation: 0.6, frequency: 3, bandwidth: 1.5, impulses: 16, seed: 4 },
      { isotropic: true, frequency: 1.2, bandwidth: 3, impulses: 4, period: 6 },
    ];
    for (const o of cases) {
      const r = maxError(points, await gpu(page, 'gabor', points, o), (x, y, z) => gaborNoise3(x, y, z, o));
      // The README quotes the worst of these: 7.6e-7 on SwiftShader; 2e-6 allows another float32 exp.
      console.log(`Gabor ${JSON.stringify(o)}: worst error ${r.max.toExponential(2)} at ${r.at}`);
      expect(r.max, `${JSON.stringify(o)}, worst at ${r.at}`).toBeLessThanOrEqual(2e-6);
    }
  });

  test('with a period, Perlin, value and Worley noise match their twins and repeat after it', async ({ page }) => {
    // Periods that divide 256 and one that does not; Perlin's tables are laid out for each.
    const cases: [SampleFunction, SampleOptions, (x: number, y: number, z: number) => number][] = [
      ['perlin', { period: 32 }, (x, y, z) => improvedNoise3(x, y, z, undefined, 32)],
      ['fbm', { octaves: 1, period: 24, seed: 9 }, (x, y, z) => improvedNoise3(x, y, z, permutationTable(9), 24)],
      ['value', { period: 16, interpolation: 'cubic', seed: 4 }, (x, y, z) => valueNoise3(x, y, z, 'cubic', 4, 16)],
      ['value', { period: 5, interpolation: 'linear' }, (x, y, z) => valueNoise3(x, y, z, 'linear', 0, 5)],
      [
        'worley',
        { period: 8, return: 'f2-f1', jitter: 0.9, seed: 2 },
        (x, y, z) => worleyDistance3(x, y, z, { return: 'f2-f1', jitter: 0.9, seed: 2, period: 8 }),
      ],
    ];
    // Near the origin (|x| ≤ 4), where float32 rounds p + period by under 5e-7: the noise's
    // slope (up to 2, for Worley's f2 - f1) keeps that under 1e-5.
    const near = points.filter((_, i) => i < 1024 * 3);
    for (const [fn, options, reference] of cases) {
      const r = maxError(points, await gpu(page, fn, points, options), reference);
      expect(r.max, `${fn} ${JSON.stringify(options)}, worst at ${r.at}`).toBeLessThanOrEqual(1e-4);
      const at = await gpu(page, fn, near, options);
      for (let axis = 0; axis < 3; axis++) {
        const moved = near.map((v, i) => (i % 3 === axis ? v + options.period! : v));
        const there = await gpu(page, fn, moved, options);
        const worst = Math.max(...Array.from(at, (v, i) => Math.abs(v - there[i]!)));
        expect(worst, `${fn} ${JSON.stringify(options)} along axis ${axis}`).toBeLessThanOrEqual(1e-5);
      }
    }
    // Without the period the same shift is another noise.
    const moved = near.map((v, i) => (i % 3 === 0 ? v + 32 : v));
    const a = await gpu(page, 'perlin', near),
      b = await gpu(page, 'perlin', moved);
    expect(Math.max(...Array.from(a, (v, i) => Math.abs(v - b[i]!)))).toBeGreaterThan(0.3);
  });

  test('a tileable fractal (a period set) matches its twin and repeats after period / frequency, not after the period: every basis that tiles, under fBm, ridged, turbulence and warp', async ({
    page,
  }) => {
    // Frequency 1.5, so period / frequency (16/3) is not the period (8), and a shift of the period
    // moves the first octave 12 cells, half its own period off. Lacunarity 2.3 rounds to octaves at
    // 1, 2, 5 and 12 times the first: whole multiples, so each octave repeats inside the first's
    // period. |x| ≤ 4, where float32 holds p · 18 (the finest octave) to 4e-6.
    const period = 8,
      frequency = 1.5,
      repeat = period / frequency;
    const near = points.filter((_, i) => i < 1024 * 3);
    // Towards the origin, so float32's rounding of the shifted points (and of p · 18) stays small.
    const shifted = (axis: number, by: number): Float32Array =>
      near.map((v, i) => (i % 3 === axis ? (v < 0 ? v + by : v - by) : v));
    const own: Record<string, Partial<Fbm>> = {
      perlin: {},
      value: { interpolation: 'cubic' },
      worley: { worleyReturn: 'f2-f1' },
      gabor: { gaborFrequency: 1.5, impulses: 4 },
    };
    // The README's list: fBm, ridged, turbulence, and warp (over fBm).
    const forms: Partial<Fbm>[] = [
      { fractal: 'fbm' },
      { fractal: 'ridged' },
      { fractal: 'turbulence' },
      { fractal: 'fbm', warp: 0.3 },
    ];
    // The custom basis has no twin to match: custom.spec.ts and export.spec.ts test its tiling.
    const twinned = PERIODIC_BASES.filter((b) => TWIN_BASES.includes(b));
    expect(twinned).toEqual(Object.keys(own));
    for (const basis of twinned as Basis[]) {
      for (const form of forms) {
        const s: Fbm = {
          octaves: 4,
          persistence: 0.6,
          lacunarity: 2.3,
          frequency,
          seed: 3,
          perm: permutationTable(3),
          period,
          basis,
          ...own[basis],
          ...form,
        };
        const name = JSON.stringify({ basis, ...form });
        const options = { ...s, return: s.worleyReturn };
        const at = await gpu(page, 'fbm', near, options);
        const r = maxError(near, at, (x, y, z) => fbm(x, y, z, s));
        expect(r.max, `${name}, worst at ${r.at}`).toBeLessThanOrEqual(1e-4);
        let differHalf = 0,
          differPeriod = 0;
        const differ = (other: Float64Array): number =>
          Array.from(at, (v, i) => Math.abs(v - other[i]!)).filter((d) => d > 1e-3).length;
        for (let axis = 0; axis < 3; axis++) {
          const there = await gpu(page, 'fbm', shifted(axis, repeat), options);
          const worst = Math.max(...Array.from(at, (v, i) => Math.abs(v - there[i]!)));
          expect(worst, `${name} along axis ${axis}`).toBeLessThanOrEqual(5e-5);
          differHalf += differ(await gpu(page, 'fbm', shifted(axis, repeat / 2), options));
          differPeriod += differ(await gpu(page, 'fbm', shifted(axis, period), options));
        }
        // Half the repeat on, and the period itself on, are another noise.
        expect(differHalf, `${name}: half of period / frequency on`).toBeGreaterThan(0.9 * at.length * 3);
        expect(differPeriod, `${name}: the period on`).toBeGreaterThan(0.9 * at.length * 3);
      }
    }
  });

  test('value noise with each interpolation, in 3D and 2D', async ({ page }) => {
    for (const interpolation of INTERPOLATIONS) {
      const r3 = maxError(points, await gpu(page, 'value', points, { interpolation, seed: 3 }), (x, y, z) =>
        valueNoise3(x, y, z, interpolation, 3),
      );
      expect(r3.max, `${interpolation} 3D, worst at ${r3.at}`).toBeLessThanOrEqual(1e-4);
      const r2 = maxError(points, await gpu(page, 'value2', points, { interpolation }), (x, y) =>
        valueNoise2(x, y, interpolation),
      );
      expect(r2.max, `${interpolation} 2D, worst at ${r2.at}`).toBeLessThanOrEqual(1e-4);
    }
  });

  // Frequency 1 and lacunarity 2 keep every octave's p · frequency exact in float32 out to
  // |x| = 1000 (float32 cannot hold 1000 · 1.7), so the whole point set applies.
  const FORMS = [
    {},
    { fractal: 'ridged' },
    { fractal: 'turbulence' },
    ...INTERPOLATIONS.map((interpolation) => ({ basis: 'value' as const, interpolation })),
    { basis: 'value', interpolation: 'cubic', fractal: 'ridged' },
    { basis: 'simplex' },
    { basis: 'simplex', fractal: 'turbulence' },
    { basis: 'worley', worleyReturn: 'f2-f1', distance: 'manhattan', jitter: 0.8 },
    { basis: 'worley', fractal: 'ridged' },
    { basis: 'gabor', gaborFrequency: 2.5, isotropic: false, orientation: 0.4, impulses: 6 },
  ] as const;
  for (const extra of FORMS) {
    test(`8-octave fBm on every point: ${JSON.stringify(extra)}`, async ({ page }) => {
      // Seed 5: Perlin through its shuffled table, value noise through its hash.
      const s: Fbm = {
        octaves: 8,
        persistence: 0.5,
        lacunarity: 2,
        frequency: 1,
        seed: 5,
        perm: permutationTable(5),
        ...extra,
      };
      // The sampler names Worley's return `return`, as noiseLab.sample does.
      const r = maxError(points, await gpu(page, 'fbm', points, { ...s, return: s.worleyReturn }), (x, y, z) =>
        fbm(x, y, z, s),
      );
      expect(r.max, `worst at ${r.at}`).toBeLessThanOrEqual(1e-4);
    });
  }

  test('8-octave warped fBm, where float32 can hold the warped point', async ({ page }) => {
    // f(p + k f(p)) moves p by a float32 sum: at |x| = 300, where float32 numbers are 3e-5 apart,
    // that rounding alone changes the finest octave by more than 1e-4. So: |x| ≤ 64.
    const near = points.filter((_, i) => i < 2048 * 3);
    expect(Math.max(...Array.from(near, Math.abs))).toBeLessThanOrEqual(64);
    for (const extra of [{ warp: 0.5 }, { warp: 2, basis: 'value', interpolation: 'cosine' }] as const) {
      const s: Fbm = { octaves: 8, persistence: 0.5, lacunarity: 2, frequency: 1, ...extra };
      const e = maxError(near, await gpu(page, 'fbm', near, s), (x, y, z) => fbm(x, y, z, s));
      expect(e.max, `${JSON.stringify(extra)}, worst at ${e.at}`).toBeLessThanOrEqual(1e-4);
    }
  });

  test("the integer hash is exact, with 32-bit wrap-around: bit for bit the float32 of the reference's integer", async ({
    page,
  }) => {
    const ints = new Float32Array(4096 * 3);
    for (let i = 0; i < 4096; i++) ints[i * 3] = (i - 2048) * 997;
    // The 31 bits are integer arithmetic; 1 - bits / 2^30 then rounds to float32 twice, as on the GPU.
    const r = maxError(ints, await gpu(page, 'integerHash', ints), (x) =>
      Math.fround(1 - Math.fround(integerHashBits(x)) / 1073741824),
    );
    expect(r.max, `worst at ${r.at}`).toBe(0);
    // And within float32's rounding of the float64 formula.
    expect(maxError(ints, await gpu(page, 'integerHash', ints), (x) => integerHash(x)).max).toBeLessThanOrEqual(
      2 ** -23,
    );
  });

  test('the sine hash: sound at highp, collapses at mediump (binary16)', async ({ page }) => {
    const lattice = new Float32Array(4096 * 3);
    for (let i = 0; i < 4096; i++) lattice.set([(i % 64) + 1, Math.floor(i / 64) + 1, 0], i * 3);
    const high = await gpu(page, 'sineHash', lattice);
    const medium = await gpu(page, 'sineHash', lattice, { precision: 'mediump' });
    const distinct = (v: Float64Array): number => new Set(Array.from(v, (x) => x.toFixed(6))).size;
    // highp (float32): sin(d) * 43758.5 reaches 43758, where float32 numbers are 1/256 apart, so
    // only about 8 bits survive fract(): coarse but spread evenly. float64 keeps all 4096 distinct.
    const dHigh = distinct(high),
      dMedium = distinct(medium);
    const d64 = distinct(Float64Array.from({ length: 4096 }, (_, i) => sineHash(lattice[i * 3]!, lattice[i * 3 + 1]!)));
    console.log(
      `sine hash over 4096 lattice points: ${dHigh} distinct values at highp, ${dMedium} at mediump, ${d64} in float64`,
    );
    expect(dHigh).toBeGreaterThan(500);
    expect(dHigh).toBeLessThan(d64 / 2);
    const bins = new Array<number>(10).fill(0);
    for (const v of high) bins[Math.min(9, Math.floor(v * 10))]!++;
    for (const b of bins) expect(Math.abs(b - 409.6)).toBeLessThan(100);
    // mediump (binary16): numbers that large are 32 apart, so fract() leaves nothing.
    expect(dMedium).toBeLessThan(20);
    expect(maxError(lattice, medium, (x, y) => sineHash(x, y)).max).toBeGreaterThan(0.5);
  });

  // The layer's coverage by latitude: climate.glsl's lookup, as the march reads it, against the
  // table's interpolation in climate.ts (bandedCoverage, at a coverage of 0.5 so nothing caps it).
  test('the climate bands: climate.glsl interpolates the table as bandedCoverage does, at 2000 latitudes', async ({
    page,
  }) => {
    const latitudes = Array.from({ length: 2000 }, (_, i) => -90 + (180 * (i + 0.5)) / 2000);
    // Points at each latitude, at radii and longitudes that vary: only the latitude may count.
    const p = new Float32Array(
      latitudes.flatMap((lat, i) => {
        const phi = (lat * Math.PI) / 180,
          lon = i * 2.39996,
          r = 1 + 0.1 * (i % 7);
        return [r * Math.cos(phi) * Math.cos(lon), r * Math.sin(phi), r * Math.cos(phi) * Math.sin(lon)];
      }),
    );
    const got = await gpu(page, 'climate', p);
    let worst = 0,
      at = 0;
    got.forEach((v, i) => {
      const [x, y, z] = [p[3 * i]!, p[3 * i + 1]!, p[3 * i + 2]!];
      // The latitude the GPU sees: its float32 point's.
      const lat = (Math.asin(y / Math.hypot(x, y, z)) * 180) / Math.PI;
      const e = Math.abs(v - bandedCoverage(0.5, 1, lat) / 0.5);
      if (e > worst) (worst = e), (at = lat);
    });
    // float32's asin and degrees at the poles' steep end: a few 10⁻⁶ of a multiplier of about 1.
    expect(worst, `worst at ${at.toFixed(3)}°`).toBeLessThan(1e-4);
  });

  test('bad requests are refused with a clear error', async ({ page }) => {
    const messages = await page.evaluate(async () => {
      const out: string[] = [];
      const calls: [string, Record<string, unknown>][] = [
        ['curl', {}],
        ['worley', { jitter: 2 }],
        ['worley', { distance: 'taxicab' }],
        ['worley', { return: 'f3' }],
        ['simplex', { period: 8 }],
        ['perlin', { period: 300 }],
        ['gabor', { bandwidth: 0.5 }],
      ];
      for (const [fn, options] of calls) {
        try {
          await window.noiseLab!.sample(fn as never, new Float32Array(3), options);
          out.push('no error');
        } catch (e) {
          out.push((e as Error).message);
        }
      }
      return out;
    });
    expect(messages[0]).toMatch(/unknown function "curl"/);
    expect(messages[1]).toMatch(/jitter must be a number from 0 to 1/);
    expect(messages[2]).toMatch(/unknown distance "taxicab"/);
    expect(messages[3]).toMatch(/unknown return "f3"/);
    expect(messages[4]).toMatch(/simplex noise does not tile/);
    expect(messages[5]).toMatch(/period must be a whole number of lattice cells from 0/);
    expect(messages[6]).toMatch(/gabor bandwidth must be a number from 1.5 to 4/);
  });
});
