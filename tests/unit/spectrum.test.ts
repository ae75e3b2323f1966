import { describe, expect, it } from 'vitest';
import {
  analyse,
  fitSlope,
  histogram,
  octaveBand,
  powerSpectrum2D,
  radialAverage,
  theorySlope,
} from '../../src/analysis/spectrum';

describe('power spectrum of fBm', () => {
  // Lacunarity 2 and 7 octaves: the band runs from bin 3 to bin 192 of a 512-sample slice.
  const measure = (persistence: number) => analyse({ octaves: 7, persistence, lacunarity: 2, frequency: 1 }, 512, 3);
  const results = new Map([1.0, 0.85, 0.7, 0.55].map((p) => [p, measure(p)]));

  it('falls more steeply as persistence falls', () => {
    const slopes = [...results.values()].map((r) => r.slope);
    for (let i = 1; i < slopes.length; i++) expect(slopes[i]!).toBeLessThan(slopes[i - 1]! - 0.2);
  });

  it('is within 0.4 of f^-(2H+2) for persistence 0.7 and 1.0', () => {
    for (const p of [0.7, 1.0]) {
      const r = results.get(p)!;
      expect(r.theory).toBeCloseTo(theorySlope(p, 2)!, 12);
      expect(
        Math.abs(r.slope - r.theory!),
        `persistence ${p}: measured ${r.slope}, theory ${r.theory}`,
      ).toBeLessThanOrEqual(0.4);
    }
    expect(theorySlope(1, 2)).toBe(-2);
    expect(theorySlope(0.5, 2)).toBeCloseTo(-4, 12);
  });

  it('measures over the band the octaves cover', () => {
    expect(results.get(1.0)!.band).toEqual([3, 192]);
    expect(octaveBand({ octaves: 10, persistence: 0.5, lacunarity: 2, frequency: 1 }, 3, 512)).toEqual([3, 204.8]);
  });
});

describe('spectrum building blocks', () => {
  it('finds a single cosine at its frequency', () => {
    const n = 64;
    const data = Float64Array.from({ length: n * n }, (_, idx) => Math.cos((2 * Math.PI * 8 * (idx % n)) / n));
    const { k, power } = radialAverage(powerSpectrum2D(data, n), n);
    const peak = k[power.indexOf(Math.max(...power))];
    expect(peak).toBe(8);
  });

  it('fits the exponent of an exact power law', () => {
    const k = Float64Array.from({ length: 50 }, (_, i) => i + 1);
    const p = k.map((x) => 7 * x ** -3.3);
    expect(fitSlope(k, p, 2, 40)).toBeCloseTo(-3.3, 10);
  });

  it('has no theory without decay or growth', () => {
    expect(theorySlope(0, 2)).toBeNull();
    expect(theorySlope(0.5, 1)).toBeNull();
  });

  it('counts a histogram with min, max and mean', () => {
    const h = histogram(Float64Array.from([0, 1, 2, 3, 4, 5, 6, 7]), 4);
    expect(Array.from(h.counts)).toEqual([2, 2, 2, 2]);
    expect([h.min, h.max, h.mean]).toEqual([0, 7, 3.5]);
  });
});
