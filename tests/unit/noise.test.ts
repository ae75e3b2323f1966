import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { BASES, FRACTALS, basisNoise3, basisNoise3d, documentedRange, fbm, fbmD, type Fbm } from '../../src/noise/fbm';
import { permutationTable } from '../../src/noise/perlin';
import { integerHash, integerHashBits, latticeBits, latticeValue, sineHash } from '../../src/noise/hash';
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

describe('the hashes, as the lecture writes them', () => {
  it('sine hash is fract(sin(x · 12.9898 + y · 78.233) · 43758.5453)', () => {
    for (const [x, y] of [
      [0.5, 0.25],
      [3, -7],
      [12.5, 40.75],
      [-0.125, 2],
    ] as const) {
      const s = Math.sin(x * 12.9898 + y * 78.233) * 43758.5453;
      expect(sineHash(x, y), `${x}, ${y}`).toBe(s - Math.floor(s));
    }
  });

  it('a lattice point hashes z with the seed, then y, then x, each into the next; its value is 1 − bits / 2³⁰', () => {
    for (const [x, y, z, seed] of [
      [1, 2, 3, 0],
      [-4, 9, 17, 5],
      [200, -3, -1, 12],
    ] as const) {
      const bits = integerHashBits((x + integerHashBits((y + integerHashBits((z + seed) | 0)) | 0)) | 0);
      expect(latticeBits(x, y, z, seed)).toBe(bits);
      expect(latticeValue(x, y, z, seed)).toBe(1 - bits / 2 ** 30);
      expect(latticeValue(x, y, z, seed)).toBeLessThanOrEqual(1);
      expect(latticeValue(x, y, z, seed)).toBeGreaterThan(-1);
    }
    // Swapping axes, or the seed's sign, gives another point.
    expect(latticeBits(1, 2, 3, 4)).not.toBe(latticeBits(3, 2, 1, 4));
    expect(latticeBits(1, 2, 3, 4)).not.toBe(latticeBits(1, 2, 3, -4));
  });
});

describe('value noise, from its lattice values by hand', () => {
  /** The lattice value at a corner, and a weight's blend of two, per axis. */
  const at = (x: number, y: number, z: number) => latticeValue(x, y, z, 3);
  const blend = (w: (t: number) => number) => (a: number, b: number, t: number) => a + w(t) * (b - a);
  const weights: Record<string, (t: number) => number> = {
    linear: (t) => t,
    cosine: (t) => (1 - Math.cos(Math.PI * t)) / 2,
    quintic: (t) => t * t * t * (t * (t * 6 - 15) + 10),
  };
  const points = [
    [0.3, 0.6, 0.1],
    [-2.7, 5.2, 1.9],
    [10.45, -3.3, -7.8],
  ] as const;

  it('blends its 8 corners by the interpolation weight along each axis', () => {
    for (const [name, w] of Object.entries(weights))
      for (const [x, y, z] of points) {
        const [cx, cy, cz] = [x, y, z].map(Math.floor) as [number, number, number];
        const [fx, fy, fz] = [x - cx, y - cy, z - cz];
        const l = blend(w);
        const face = (k: number) =>
          l(
            l(at(cx, cy, cz + k), at(cx + 1, cy, cz + k), fx),
            l(at(cx, cy + 1, cz + k), at(cx + 1, cy + 1, cz + k), fx),
            fy,
          );
        const expected = l(face(0), face(1), fz);
        expect(valueNoise3(x, y, z, name as 'linear', 3), `${name} at ${x}, ${y}, ${z}`).toBeCloseTo(expected, 12);
      }
  });

  it("cubic: the lecture's cubic through 4 lattice values along each axis, 64 in all; and in 2D through 16", () => {
    for (const [x, y, z] of points) {
      const [cx, cy, cz] = [x, y, z].map(Math.floor) as [number, number, number];
      const [fx, fy, fz] = [x - cx, y - cy, z - cz];
      const row = (j: number, k: number) =>
        cubicInterpolate(
          at(cx - 1, cy + j, cz + k),
          at(cx, cy + j, cz + k),
          at(cx + 1, cy + j, cz + k),
          at(cx + 2, cy + j, cz + k),
          fx,
        );
      const plane = (k: number) => cubicInterpolate(row(-1, k), row(0, k), row(1, k), row(2, k), fy);
      const expected = cubicInterpolate(plane(-1), plane(0), plane(1), plane(2), fz);
      expect(valueNoise3(x, y, z, 'cubic', 3)).toBeCloseTo(expected, 12);
      const row2 = (j: number) =>
        cubicInterpolate(at(cx - 1, cy + j, 0), at(cx, cy + j, 0), at(cx + 1, cy + j, 0), at(cx + 2, cy + j, 0), fx);
      expect(valueNoise2(x, y, 'cubic', 3)).toBeCloseTo(cubicInterpolate(row2(-1), row2(0), row2(1), row2(2), fy), 12);
    }
  });

  it('in 2D, blends its 4 corners on z = 0 by the weight', () => {
    for (const [name, w] of Object.entries(weights))
      for (const [x, y] of points) {
        const [cx, cy] = [Math.floor(x), Math.floor(y)];
        const l = blend(w);
        const expected = l(
          l(at(cx, cy, 0), at(cx + 1, cy, 0), x - cx),
          l(at(cx, cy + 1, 0), at(cx + 1, cy + 1, 0), x - cx),
          y - cy,
        );
        expect(valueNoise2(x, y, name as 'linear', 3), name).toBeCloseTo(expected, 12);
      }
  });
});

describe('the fractal over its basis', () => {
  const one: Fbm = { octaves: 1, persistence: 0.5, lacunarity: 2, frequency: 1, perm: permutationTable(0) };
  it('documents [0, 1] for ridged and turbulence, ±1 for fBm', () => {
    expect(documentedRange({ fractal: 'ridged' })).toEqual([0, 1]);
    expect(documentedRange({ fractal: 'turbulence' })).toEqual([0, 1]);
    expect(documentedRange({ fractal: 'fbm' })).toEqual([-1, 1]);
    expect(documentedRange({})).toEqual([-1, 1]);
  });

  it("refuses the user's basis, which has no twin, by name", () => {
    const custom = { ...one, basis: 'custom' as const };
    expect(() => basisNoise3(0.5, 0.5, 0.5, custom)).toThrow(/the custom basis has no float64 twin/);
    expect(() => basisNoise3d(0.5, 0.5, 0.5, custom)).toThrow(
      /the custom basis has no float64 twin: it runs on the GPU/,
    );
  });

  it('gives value noise its seed, and moves each octave by its offset before it samples', () => {
    const value = { ...one, basis: 'value' as const, seed: 9 };
    expect(basisNoise3(1.3, 2.7, 0.4, value)).toBe(valueNoise3(1.3, 2.7, 0.4, 'quintic', 9));
    expect(basisNoise3d(1.3, 2.7, 0.4, value)[0]).toBe(valueNoise3(1.3, 2.7, 0.4, 'quintic', 9));
    const two = { ...one, octaves: 2 };
    const offsets = [
      [0.25, -1.5, 3],
      [2, 0.5, -0.75],
    ] as const;
    const [x, y, z] = [0.3, 1.1, -0.6];
    const expected =
      (basisNoise3(x + 0.25, y - 1.5, z + 3, two) + 0.5 * basisNoise3(2 * x + 2, 2 * y + 0.5, 2 * z - 0.75, two)) / 1.5;
    expect(fbm(x, y, z, two, offsets)).toBeCloseTo(expected, 12);
  });
});
