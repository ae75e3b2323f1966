import { describe, expect, it } from 'vitest';
import {
  WORLEY_DISTANCES,
  featurePoint,
  metric,
  worleyDistance3,
  worleyDistances,
  worleyNoise3d,
} from '../../src/noise/worley';

let s = 7;
const rnd = (): number => (s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 4294967296;
const point = (r: number): [number, number, number] => [rnd() * 2 * r - r, rnd() * 2 * r - r, rnd() * 2 * r - r];

/** Every feature point of the 27 cells around p, each at its cell's centre moved by jitter × (h − ½),
 * sorted by the metric's distance, written out by hand. */
function byHand(p: readonly number[], distance: string, jitter: number, seed: number): number[] {
  const c = p.map(Math.floor);
  const all: number[] = [];
  for (let k = -1; k <= 1; k++)
    for (let j = -1; j <= 1; j++)
      for (let i = -1; i <= 1; i++) {
        const h = featurePoint(c[0]! + i, c[1]! + j, c[2]! + k, seed);
        const q = [i, j, k].map((o, a) => c[a]! + o + 0.5 + jitter * (h[a]! - 0.5));
        const d = p.map((v, a) => Math.abs(v - q[a]!));
        all.push(
          distance === 'manhattan'
            ? d[0]! + d[1]! + d[2]!
            : distance === 'chebyshev'
              ? Math.max(...d)
              : Math.hypot(...d),
        );
      }
  return all.sort((a, b) => a - b);
}

describe('Worley noise', () => {
  it("is the nearest and second-nearest of the 27 cells' feature points, in each metric, jitter and seed", () => {
    for (const distance of WORLEY_DISTANCES)
      for (const [jitter, seed] of [
        [1, 0],
        [0.4, 9],
      ] as const)
        for (let n = 0; n < 300; n++) {
          const p = point(40);
          const [f1, f2] = byHand(p, distance, jitter, seed);
          const o = { distance, jitter, seed };
          expect(worleyDistance3(p[0], p[1], p[2], o), distance).toBeCloseTo(f1!, 12);
          expect(worleyDistance3(p[0], p[1], p[2], { ...o, return: 'f2' })).toBeCloseTo(f2!, 12);
          expect(worleyDistance3(p[0], p[1], p[2], { ...o, return: 'f2-f1' })).toBeCloseTo(f2! - f1!, 12);
        }
  });

  it('f1 is a distance: never negative, at most f2, and it changes by no more than the distance moved', () => {
    for (const distance of WORLEY_DISTANCES) {
      for (let n = 0; n < 3000; n++) {
        const p = point(60);
        const step = [rnd() - 0.5, rnd() - 0.5, rnd() - 0.5].map((v) => v * 0.2) as [number, number, number];
        const q: [number, number, number] = [p[0] + step[0], p[1] + step[1], p[2] + step[2]];
        const a = worleyDistances(...p, { distance, jitter: rnd(), seed: 3 });
        const b = worleyDistances(...q, { distance, jitter: 0.6, seed: 3 });
        const c = worleyDistances(...p, { distance, jitter: 0.6, seed: 3 });
        expect(a.f1[0]).toBeGreaterThanOrEqual(0);
        expect(a.f1[0]).toBeLessThanOrEqual(a.f2[0]);
        // 1-Lipschitz in its own metric.
        expect(Math.abs(b.f1[0] - c.f1[0])).toBeLessThanOrEqual(metric(...step, distance)[0] + 1e-12);
        expect(Math.abs(b.f2[0] - c.f2[0])).toBeLessThanOrEqual(metric(...step, distance)[0] + 1e-12);
      }
    }
  });

  it('with no jitter the feature points are the cell centres', () => {
    for (let n = 0; n < 500; n++) {
      const p = point(30);
      const nearest = p.map((v) => Math.floor(v) + 0.5);
      const expected = Math.hypot(p[0] - nearest[0]!, p[1] - nearest[1]!, p[2] - nearest[2]!);
      expect(worleyDistances(...p, { jitter: 0 }).f1[0]).toBeCloseTo(expected, 12);
    }
  });

  it('has the analytic gradient its value has, away from ties between feature points', () => {
    const h = 1e-6;
    let checked = 0;
    for (const ret of ['f1', 'f2', 'f2-f1'] as const) {
      for (let n = 0; n < 1000; n++) {
        const p = point(20);
        const o = { return: ret, seed: 1 };
        const { f1, f2 } = worleyDistances(...p, o);
        if (f2[0] - f1[0] < 1e-3) continue;
        const [, gx, gy, gz] = worleyNoise3d(...p, o);
        const v = (x: number, y: number, z: number) => worleyNoise3d(x, y, z, o)[0];
        const fd = [
          (v(p[0] + h, p[1], p[2]) - v(p[0] - h, p[1], p[2])) / (2 * h),
          (v(p[0], p[1] + h, p[2]) - v(p[0], p[1] - h, p[2])) / (2 * h),
          (v(p[0], p[1], p[2] + h) - v(p[0], p[1], p[2] - h)) / (2 * h),
        ];
        expect(Math.hypot(gx - fd[0]!, gy - fd[1]!, gz - fd[2]!)).toBeLessThan(1e-4);
        checked++;
      }
    }
    expect(checked).toBeGreaterThan(2500);
  });

  it('worleyDistance3 is the chosen distance itself, and the basis is 2r - 1 of it, for the fractals', () => {
    const p = point(10);
    const { f1, f2 } = worleyDistances(...p, { seed: 2 });
    expect(worleyDistance3(...p, { seed: 2 })).toBe(f1[0]);
    expect(worleyDistance3(...p, { seed: 2, return: 'f2' })).toBe(f2[0]);
    expect(worleyDistance3(...p, { seed: 2, return: 'f2-f1' })).toBe(f2[0] - f1[0]);
    expect(worleyNoise3d(...p, { seed: 2 })[0]).toBeCloseTo(2 * f1[0] - 1, 12);
    expect(worleyNoise3d(...p, { seed: 2, return: 'f2' })[0]).toBeCloseTo(2 * f2[0] - 1, 12);
    expect(worleyNoise3d(...p, { seed: 2, return: 'f2-f1' })[0]).toBeCloseTo(2 * (f2[0] - f1[0]) - 1, 12);
  });
});
