import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { BASES, FRACTALS, fbm, fbmD, type Fbm } from '../../src/noise/fbm';
import { integerHash, integerHashBits, latticeValue, sineHash } from '../../src/noise/hash';
import {
  INTERPOLATIONS,
  cosineInterpolate,
  cubicInterpolate,
  linearInterpolate,
  valueNoise2,
  valueNoise3,
  valueNoise3d,
} from '../../src/noise/value';

const glsl = (name: string): string =>
  readFileSync(new URL(`../../src/shaders/noise/${name}.glsl`, import.meta.url), 'utf8');

describe('integer hash', () => {
  it('is the lecture formula with 32-bit wrap-around (checked with BigInt)', () => {
    const wrap = (v: bigint): bigint => v & 0xffffffffn;
    for (const x of [0, 1, -1, 7, 12345, -98765, 2 ** 31 - 1, -(2 ** 31)]) {
      let b = wrap(BigInt(x));
      b = wrap((b << 13n) ^ b);
      const bits = Number(wrap(b * wrap(b * b * 15731n + 789221n) + 1376312589n) & 0x7fffffffn);
      expect(integerHashBits(x), String(x)).toBe(bits);
      expect(integerHash(x)).toBe(1 - bits / 1073741824);
    }
  });

  it('stays in (-1, 1] and looks uniform', () => {
    let sum = 0;
    for (let x = 0; x < 10000; x++) {
      const h = integerHash(x);
      expect(h).toBeGreaterThan(-1);
      expect(h).toBeLessThanOrEqual(1);
      sum += h;
    }
    expect(Math.abs(sum / 10000)).toBeLessThan(0.03);
  });

  it('sine hash is in [0, 1)', () => {
    for (let i = 0; i < 100; i++)
      expect(sineHash(i, -i * 3)).toBeGreaterThanOrEqual(0), expect(sineHash(i, 2 * i)).toBeLessThan(1);
  });
});

describe('interpolation', () => {
  it('linear and cosine meet the end points and the middle', () => {
    expect(linearInterpolate(2, 6, 0.25)).toBe(3);
    expect(cosineInterpolate(2, 6, 0)).toBe(2);
    expect(cosineInterpolate(2, 6, 1)).toBe(6);
    expect(cosineInterpolate(2, 6, 0.5)).toBeCloseTo(4, 12);
    expect(cosineInterpolate(2, 6, 0.25)).toBeLessThan(3); // eases in
  });

  it('cubic (with P = (v0 - v1) - A) passes through v1 and v2, and the outer points bend it', () => {
    expect(cubicInterpolate(5, 1, 3, -2, 0)).toBe(1);
    expect(cubicInterpolate(5, 1, 3, -2, 1)).toBeCloseTo(3, 12);
    for (const t of [0.1, 0.5, 0.9]) expect(cubicInterpolate(4, 4, 4, 4, t)).toBeCloseTo(4, 12);
    // A = 2, B = -3, C = 2, D = 1 for 0, 1, 2, 3: 2t^3 - 3t^2 + 2t + 1.
    expect(cubicInterpolate(0, 1, 2, 3, 0.1)).toBeCloseTo(1.172, 12);
    expect(cubicInterpolate(0, 1, 2, 3, 0.5)).toBeCloseTo(1.5, 12);
    expect(cubicInterpolate(9, 1, 2, 3, 0.5)).not.toBeCloseTo(1.5, 3);
  });
});

describe('value noise', () => {
  it('equals the lattice value on lattice points, for every interpolation', () => {
    for (const interp of INTERPOLATIONS) {
      expect(valueNoise3(3, -4, 7, interp, 9)).toBeCloseTo(latticeValue(3, -4, 7, 9), 12);
      expect(valueNoise2(-2, 5, interp)).toBeCloseTo(latticeValue(-2, 5, 0), 12);
    }
  });

  it('is continuous across cell faces', () => {
    for (const interp of INTERPOLATIONS) {
      expect(Math.abs(valueNoise3(2 - 1e-9, 0.3, 0.6, interp) - valueNoise3(2 + 1e-9, 0.3, 0.6, interp))).toBeLessThan(
        1e-6,
      );
    }
  });

  it('has a gradient that agrees with finite differences', () => {
    const h = 1e-6;
    for (const interp of INTERPOLATIONS) {
      const [x, y, z] = [0.37, 4.71, -2.2];
      const d = valueNoise3d(x, y, z, interp);
      expect(d[1], interp).toBeCloseTo(
        (valueNoise3(x + h, y, z, interp) - valueNoise3(x - h, y, z, interp)) / (2 * h),
        4,
      );
      expect(d[2], interp).toBeCloseTo(
        (valueNoise3(x, y + h, z, interp) - valueNoise3(x, y - h, z, interp)) / (2 * h),
        4,
      );
      expect(d[3], interp).toBeCloseTo(
        (valueNoise3(x, y, z + h, interp) - valueNoise3(x, y, z - h, interp)) / (2 * h),
        4,
      );
    }
  });
});

describe('fractal sums', () => {
  const base: Fbm = { octaves: 5, persistence: 0.55, lacunarity: 2.1, frequency: 1.2 };
  it('ridged and turbulence are shaped octaves, and every form has a matching gradient', () => {
    const h = 1e-6;
    for (const extra of [
      {},
      { fractal: 'ridged' },
      { fractal: 'turbulence' },
      { warp: 0.7 },
      { basis: 'value', interpolation: 'cosine' },
    ] as const) {
      const s: Fbm = { ...base, ...extra };
      const [x, y, z] = [0.41, -0.33, 0.52];
      const d = fbmD(x, y, z, s);
      expect(d[0]).toBeCloseTo(fbm(x, y, z, s), 12);
      expect(d[1], JSON.stringify(extra)).toBeCloseTo((fbm(x + h, y, z, s) - fbm(x - h, y, z, s)) / (2 * h), 3);
      expect(d[2], JSON.stringify(extra)).toBeCloseTo((fbm(x, y + h, z, s) - fbm(x, y - h, z, s)) / (2 * h), 3);
    }
    expect(fbm(0.2, 0.3, 0.4, { ...base, fractal: 'turbulence' })).toBeGreaterThan(0);
  });
});

describe('GLSL and TypeScript agree on the option order', () => {
  it('uses the enum indices the shaders define', () => {
    const value = glsl('value'),
      fbmSrc = glsl('fbm');
    INTERPOLATIONS.forEach((name, i) => expect(value).toContain(`#define INTERP_${name.toUpperCase()} ${i}\n`));
    BASES.forEach((name, i) => expect(fbmSrc).toContain(`#define BASIS_${name.toUpperCase()} ${i}\n`));
    FRACTALS.forEach((name, i) => expect(fbmSrc).toContain(`#define FRACTAL_${name.toUpperCase()} ${i}\n`));
  });
});
