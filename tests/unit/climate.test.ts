import { describe, expect, it } from 'vitest';
import { CLIMATE_TABLE, bandedCoverage, climateProfile } from '../../src/model/climate';
import { findPreset } from '../../src/panel/presets';
import { defaults, fbmOf, type Params } from '../../src/model/params';
import { fbm } from '../../src/noise/fbm';
import { fbmStats } from '../../src/noise/stats';

/** Weather's cloud controls, another seed where asked. */
function weather(seed: number): Params['cloud'] {
  const p = defaults();
  for (const [path, v] of Object.entries(findPreset('Weather')!.values)) {
    const [g, k] = path.split('.') as [keyof Params, string];
    p[g][k] = v;
  }
  return { ...p.cloud, seed };
}

/**
 * The layer's cloud fraction in 5° bins of latitude, from 90° S to 90° N, measured on the deck's
 * middle with the float64 twin of its noise: a point is cloud where the noise, standardised as
 * density.glsl takes it (0.5 ± 2.2 standard deviations), clears 1 − the banded coverage.
 */
function fractionByLatitude(bands: number, seeds = [0, 1, 2, 3]): number[] {
  const bins = Array.from({ length: 36 }, () => [0, 0]);
  const radius = 1.035;
  for (const seed of seeds) {
    const cloud = weather(seed);
    const s = fbmOf(cloud);
    const { mean, std } = fbmStats(s, 512);
    for (let b = 0; b < 36; b++)
      for (const within of [1.25, 3.75]) {
        const lat = -90 + b * 5 + within,
          phi = (lat * Math.PI) / 180;
        const around = Math.max(8, Math.round(240 * Math.cos(phi)));
        const threshold = 1 - bandedCoverage(cloud.coverage as number, bands, lat);
        for (let k = 0; k < around; k++) {
          const lon = (2 * Math.PI * k) / around;
          const v = fbm(
            radius * Math.cos(phi) * Math.cos(lon),
            radius * Math.sin(phi),
            radius * Math.cos(phi) * Math.sin(lon),
            s,
          );
          bins[b]![0]!++;
          if (0.5 + (0.5 * (v - mean)) / (2.2 * std) > threshold) bins[b]![1]!++;
        }
      }
  }
  return bins.map(([n, c]) => c! / n!);
}

describe("the layer's climate bands", () => {
  it('the profile: most at the equator and in the storm tracks, least in the subtropics, and the table is the profile', () => {
    const at = (lat: number) => climateProfile(lat);
    expect(at(0)).toBeGreaterThan(at(25));
    expect(at(55)).toBeGreaterThan(at(25));
    expect(at(55)).toBeGreaterThan(at(85));
    expect(at(-30)).toBe(at(30));
    expect(CLIMATE_TABLE).toHaveLength(19);
    for (let i = 0; i < 19; i++) expect(CLIMATE_TABLE[i]).toBeCloseTo(at(i * 5), 12);
    // Bands 0 leave the coverage as it is; 1 scale it by the table, between its entries linearly.
    expect(bandedCoverage(0.5, 0, 25)).toBe(0.5);
    expect(bandedCoverage(0.5, 1, 27.5)).toBeCloseTo(0.25 * (CLIMATE_TABLE[5]! + CLIMATE_TABLE[6]!), 12);
    expect(bandedCoverage(0.9, 1, 55)).toBe(Math.min(1, 0.9 * CLIMATE_TABLE[11]!));
  });

  it("Weather's cloud fraction by latitude on the sphere: its minimum in 15–35°, its maxima at the equator and in 45–65°, in both hemispheres", () => {
    const f = fractionByLatitude(1);
    // Bin b covers latitudes -90 + 5b to -85 + 5b.
    const band = (lo: number, hi: number) => f.slice((lo + 90) / 5, (hi + 90) / 5);
    const mean = (xs: number[]) => xs.reduce((a, b) => a + b, 0) / xs.length;
    for (const sign of [-1, 1]) {
      // From the equator out, in either hemisphere.
      const bandOf = (a: number, b: number) => (sign > 0 ? band(a, b) : band(-b, -a).reverse());
      const tropics = bandOf(0, 70);
      const least = tropics.indexOf(Math.min(...tropics)) * 5;
      const equator = mean(bandOf(0, 5)),
        subtropics = mean(bandOf(15, 35)),
        storms = mean(bandOf(45, 65)),
        poles = mean(bandOf(75, 90));
      console.log(
        `${sign > 0 ? 'north' : 'south'}: equator ${equator.toFixed(2)}, subtropics ${subtropics.toFixed(2)}, storm tracks ${storms.toFixed(2)}, poles ${poles.toFixed(2)}; least at ${least}–${least + 5}°`,
      );
      // The least 5° bin between the equator and 70° lies in the subtropics.
      expect(least).toBeGreaterThanOrEqual(15);
      expect(least).toBeLessThan(35);
      expect(subtropics).toBeLessThan(0.5 * equator);
      expect(subtropics).toBeLessThan(0.5 * storms);
      // The storm tracks are the most outside the tropics: more than the subtropics and the poles.
      expect(storms).toBeGreaterThan(poles + 0.1);
      expect(equator).toBeGreaterThan(mean(bandOf(10, 15)));
    }
    // Without the bands no latitude stands out: the subtropics within the noise's own swing of the equator.
    const even = fractionByLatitude(0);
    const evenMean = (lo: number, hi: number) => mean(even.slice((lo + 90) / 5, (hi + 90) / 5));
    console.log(
      `bands 0: subtropics ${((evenMean(15, 35) + evenMean(-35, -15)) / 2).toFixed(2)}, equator ${evenMean(-5, 5).toFixed(2)}`,
    );
    expect(evenMean(15, 35) + evenMean(-35, -15)).toBeGreaterThan(0.8 * 2 * evenMean(-5, 5));
  });
});
