import { describe, expect, it } from 'vitest';
import { powerSpectrum2D } from '../../src/analysis/spectrum';
import { gaborNoise3, gaborNoise3d } from '../../src/noise/gabor';
import { scaledTimeout } from './fixtures/time-scale';

let s = 11;
const rnd = (): number => (s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 4294967296;

/**
 * An n × n slice over `extent` lattice units at z = 0.37, and the power-weighted mean frequency
 * (cycles per unit) of its spectrum, folded onto kx > 0 (a real field's spectrum is symmetric).
 * A single bin of a random field's periodogram is too noisy to locate the peak; the centroid is not.
 */
function centroid(o: Parameters<typeof gaborNoise3>[3], n = 128, extent = 16): { fx: number; fy: number } {
  const data = new Float64Array(n * n);
  for (let j = 0; j < n; j++)
    for (let i = 0; i < n; i++) data[j * n + i] = gaborNoise3((i / n) * extent, (j / n) * extent, 0.37, o);
  const power = powerSpectrum2D(data, n);
  let sx = 0,
    sy = 0,
    sum = 0;
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      let kx = i <= n / 2 ? i : i - n,
        ky = j <= n / 2 ? j : j - n;
      if (kx < 0 || (kx === 0 && ky < 0)) {
        kx = -kx;
        ky = -ky;
      }
      const p = power[j * n + i]!;
      sx += p * kx;
      sy += p * ky;
      sum += p;
    }
  }
  return { fx: sx / sum / extent, fy: sy / sum / extent };
}

describe('Gabor noise', () => {
  it('spans about ±1, centred on 0', () => {
    let sum = 0,
      sq = 0,
      max = 0;
    const n = 20_000;
    for (let i = 0; i < n; i++) {
      const v = gaborNoise3(rnd() * 100, rnd() * 100, rnd() * 100);
      sum += v;
      sq += v * v;
      max = Math.max(max, Math.abs(v));
    }
    const sd = Math.sqrt(sq / n - (sum / n) ** 2);
    // Three standard deviations make 1.
    expect(sd).toBeGreaterThan(0.25);
    expect(sd).toBeLessThan(0.42);
    expect(Math.abs(sum / n)).toBeLessThan(0.03);
    // Sparse impulses make it spikier than a Gaussian: rare peaks reach 2.
    expect(max).toBeLessThan(2.5);
  });

  it(
    "anisotropic, its spectrum peaks at F0 in the orientation's direction",
    () => {
      for (const [frequency, orientation] of [
        [2, 0],
        [2.5, Math.PI / 3],
        [1.5, (3 * Math.PI) / 4],
      ] as const) {
        const { fx, fy } = centroid({ frequency, orientation, isotropic: false, bandwidth: 1.5, impulses: 16 });
        const direction = [Math.cos(orientation), Math.sin(orientation)].map((v) =>
          Math.cos(orientation) < 0 ? -v : v,
        );
        // Within about two bins (1/16 cycle a unit) of F0 ω.
        expect(Math.hypot(fx - frequency * direction[0]!, fy - frequency * direction[1]!)).toBeLessThan(0.15);
      }
    },
    scaledTimeout(20_000),
  ); // three 2D spectra of 16-impulse Gabor: seconds on two busy cores

  it(
    'isotropic, its power lies in a ring at F0, in every direction',
    () => {
      const n = 128,
        extent = 16;
      const data = new Float64Array(n * n);
      for (let j = 0; j < n; j++)
        for (let i = 0; i < n; i++)
          data[j * n + i] = gaborNoise3((i / n) * extent, (j / n) * extent, 0.2, {
            frequency: 2,
            bandwidth: 1.5,
            impulses: 16,
          });
      const power = powerSpectrum2D(data, n);
      // A slice of an isotropic 3D ring is a disc up to F0; its power peaks near F0 and is small well past it.
      let near = 0,
        far = 0;
      for (let j = 0; j < n; j++) {
        for (let i = 0; i < n; i++) {
          const f = Math.hypot(i <= n / 2 ? i : i - n, j <= n / 2 ? j : j - n) / extent;
          if (f > 1.4 && f < 2.3) near += power[j * n + i]!;
          if (f > 3.5) far += power[j * n + i]!;
        }
      }
      expect(near).toBeGreaterThan(10 * far);
    },
    scaledTimeout(20_000),
  );

  it('has the analytic gradient its value has', () => {
    const h = 1e-6;
    for (let n = 0; n < 300; n++) {
      const [x, y, z] = [rnd() * 40 - 20, rnd() * 40 - 20, rnd() * 40 - 20];
      const o = { isotropic: n % 2 === 0, orientation: 0.7, seed: 3 };
      const [, gx, gy, gz] = gaborNoise3d(x, y, z, o);
      const v = (a: number, b: number, c: number) => gaborNoise3(a, b, c, o);
      const fd = [
        (v(x + h, y, z) - v(x - h, y, z)) / (2 * h),
        (v(x, y + h, z) - v(x, y - h, z)) / (2 * h),
        (v(x, y, z + h) - v(x, y, z - h)) / (2 * h),
      ];
      expect(Math.hypot(gx - fd[0]!, gy - fd[1]!, gz - fd[2]!)).toBeLessThan(1e-4 * (1 + Math.hypot(gx, gy, gz)));
    }
  });

  it('repeats with a period', () => {
    for (let n = 0; n < 100; n++) {
      const [x, y, z] = [rnd() * 20, rnd() * 20, rnd() * 20];
      expect(gaborNoise3(x + 6, y, z, { period: 6 })).toBe(gaborNoise3(x, y, z, { period: 6 }));
    }
  });
});
