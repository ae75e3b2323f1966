import { describe, expect, it } from 'vitest';
import {
  fractal,
  fractalD,
  gabor,
  gaborD,
  perlin,
  perlinD,
  simplex,
  simplexD,
  value,
  valueD,
  worley,
  worleyD,
  type FractalSettings,
  type ValueAndGradient,
} from '../../src/noise/index';
import { integerHash } from '../../src/noise/hash';

type F = (x: number, y: number, z: number) => number;
type D = (x: number, y: number, z: number) => ValueAndGradient;

/** 1,000 points in a box 20 cells wide, the same each run. */
const POINTS = Array.from({ length: 1000 }, (_, i) =>
  [0, 1, 2].map((a) => 10 * integerHash(3 * i + a + 1) + 0.5 * a),
) as [number, number, number][];

/**
 * The largest gap between each point's analytic gradient and central differences of the value,
 * over the gradient's size (at least 1), at steps h and h/2. A point whose two differences disagree
 * has a crease within h (ridged's fold, a Worley border): it is left out and counted.
 */
function check(f: F, d: D, h: number): { worst: number; creased: number } {
  let worst = 0,
    creased = 0;
  for (const [x, y, z] of POINTS) {
    const jet = d(x, y, z);
    expect(jet).toHaveLength(4);
    expect(jet[0]).toBe(f(x, y, z));
    const diff = (s: number) => [
      (f(x + s, y, z) - f(x - s, y, z)) / (2 * s),
      (f(x, y + s, z) - f(x, y - s, z)) / (2 * s),
      (f(x, y, z + s) - f(x, y, z - s)) / (2 * s),
    ];
    const a = diff(h),
      b = diff(h / 2);
    const size = Math.max(1, Math.hypot(jet[1], jet[2], jet[3]));
    if (a.some((v, i) => Math.abs(v - b[i]!) > 1e-7 * size)) {
      creased++;
      continue;
    }
    for (let i = 0; i < 3; i++) worst = Math.max(worst, Math.abs(jet[i + 1]! - b[i]!) / size);
  }
  return { worst, creased };
}

const basis = (f: F, d: D) => check(f, d, 1e-5);

describe('each basis gives its gradient, and it is the derivative of its value', () => {
  it.each([
    ['perlin', (x, y, z) => perlin(x, y, z), (x, y, z) => perlinD(x, y, z)],
    ['perlin, seed 7, period 4', (x, y, z) => perlin(x, y, z, 7, 4), (x, y, z) => perlinD(x, y, z, 7, 4)],
    ['value, quintic', (x, y, z) => value(x, y, z), (x, y, z) => valueD(x, y, z)],
    ['value, cubic', (x, y, z) => value(x, y, z, 'cubic', 3), (x, y, z) => valueD(x, y, z, 'cubic', 3)],
    ['value, cosine', (x, y, z) => value(x, y, z, 'cosine'), (x, y, z) => valueD(x, y, z, 'cosine')],
    ['value, linear', (x, y, z) => value(x, y, z, 'linear'), (x, y, z) => valueD(x, y, z, 'linear')],
    ['simplex', (x, y, z) => simplex(x, y, z), (x, y, z) => simplexD(x, y, z)],
    ['simplex, seed 2', (x, y, z) => simplex(x, y, z, 2), (x, y, z) => simplexD(x, y, z, 2)],
    ['worley f1', (x, y, z) => worley(x, y, z), (x, y, z) => worleyD(x, y, z)],
    [
      'worley f2-f1, manhattan',
      (x, y, z) => worley(x, y, z, { return: 'f2-f1', distance: 'manhattan' }),
      (x, y, z) => worleyD(x, y, z, { return: 'f2-f1', distance: 'manhattan' }),
    ],
    [
      'worley f2, chebyshev, jitter ½',
      (x, y, z) => worley(x, y, z, { return: 'f2', distance: 'chebyshev', jitter: 0.5 }),
      (x, y, z) => worleyD(x, y, z, { return: 'f2', distance: 'chebyshev', jitter: 0.5 }),
    ],
    ['gabor', (x, y, z) => gabor(x, y, z), (x, y, z) => gaborD(x, y, z)],
    [
      'gabor, anisotropic',
      (x, y, z) => gabor(x, y, z, { isotropic: false, orientation: 0.7, frequency: 3 }),
      (x, y, z) => gaborD(x, y, z, { isotropic: false, orientation: 0.7, frequency: 3 }),
    ],
  ] as [string, F, D][])('%s: within 1e-6 of central differences at 1,000 points', (_, f, d) => {
    const { worst, creased } = basis(f, d);
    expect(worst).toBeLessThan(1e-6);
    expect(creased).toBeLessThan(10);
  });

  it('Worley is creased only at its cell borders, Perlin nowhere', () => {
    expect(
      basis(
        (x, y, z) => perlin(x, y, z),
        (x, y, z) => perlinD(x, y, z),
      ).creased,
    ).toBe(0);
    // Coarse steps cross borders: f2-f1 folds there, and each crossing shows as a crease.
    const wide = check(
      (x, y, z) => worley(x, y, z, { return: 'f2-f1' }),
      (x, y, z) => worleyD(x, y, z, { return: 'f2-f1' }),
      0.05,
    );
    expect(wide.creased).toBeGreaterThan(20);
  });
});

describe("the fractal's gradient", () => {
  const six: FractalSettings = { octaves: 6, persistence: 0.5, lacunarity: 2, frequency: 1.3 };
  it.each([
    ['perlin fbm', six],
    ['perlin ridged', { ...six, fractal: 'ridged' }],
    ['perlin turbulence', { ...six, fractal: 'turbulence' }],
    ['perlin fbm, warp 0.4', { ...six, warp: 0.4 }],
    ['perlin fbm, period 4, seed 9', { ...six, period: 4, seed: 9 }],
    ['value cubic fbm', { ...six, basis: 'value', interpolation: 'cubic' }],
    ['simplex ridged, warp 0.2', { ...six, basis: 'simplex', fractal: 'ridged', warp: 0.2 }],
    ['worley f1 fbm', { ...six, basis: 'worley' }],
    ['gabor fbm, 3 octaves', { ...six, octaves: 3, basis: 'gabor' }],
  ] as [string, FractalSettings][])('%s: within 1e-6 of central differences', (_, s) => {
    // The top octave's frequency sets the step: its features are 1/(f × 2⁵) wide.
    const top = s.frequency * s.lacunarity ** (s.octaves - 1);
    const { worst, creased } = check(
      (x, y, z) => fractal(x, y, z, s),
      (x, y, z) => fractalD(x, y, z, s),
      1e-5 / top,
    );
    expect(worst).toBeLessThan(1e-6);
    expect(creased).toBeLessThan(10);
  });

  it('flipping one partial derivative is caught', () => {
    const flipped: D = (x, y, z) => {
      const j = perlinD(x, y, z);
      return [j[0], j[1], -j[2], j[3]];
    };
    expect(basis((x, y, z) => perlin(x, y, z), flipped).worst).toBeGreaterThan(0.1);
  });
});
