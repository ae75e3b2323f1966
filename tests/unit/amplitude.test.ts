// Amplitude scales the planet's fractal as it comes: a vertex moves to r = 1 + Amplitude × h. The
// README says so and lists h's range on the sphere for each basis; these are measured here on the
// float64 twin, and the README's table must agree with them.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { defaults, fbmOf, type Params } from '../../src/params';
import { fbm } from '../../src/noise/fbm';
import { fibonacciSphere } from '../../src/noise/stats';

/** The planet's noise at the defaults with these controls. */
const planet = (values: Record<string, string | number>): Params['planet'] => ({ ...defaults().planet, ...values });

/** The README's rows, in its order: the name, then the controls. */
export const CASES: [string, Record<string, string | number>][] = [
  ['Perlin fBm (the default)', {}],
  ['Perlin, ridged', { fractal: 'ridged' }],
  ['Perlin, turbulence', { fractal: 'turbulence' }],
  ['Value noise (quintic)', { basis: 'value' }],
  ['Simplex', { basis: 'simplex' }],
  ['Worley f1', { basis: 'worley' }],
  ['Worley f2', { basis: 'worley', worleyReturn: 'f2' }],
  ['Worley f2, manhattan', { basis: 'worley', worleyReturn: 'f2', distance: 'manhattan' }],
  ['Worley f2 − f1', { basis: 'worley', worleyReturn: 'f2-f1' }],
  ['Gabor', { basis: 'gabor' }],
];

/** h's least and largest over n points of a Fibonacci spiral on the unit sphere. */
function range(values: Params['planet'], n: number): [number, number] {
  const s = fbmOf(values);
  const p = fibonacciSphere(n);
  let lo = Infinity, hi = -Infinity;
  for (let k = 0; k < n; k++) {
    const h = fbm(p[3 * k]!, p[3 * k + 1]!, p[3 * k + 2]!, s);
    lo = Math.min(lo, h);
    hi = Math.max(hi, h);
  }
  return [lo, hi];
}

describe('Amplitude: r = 1 + Amplitude × h, h as the fractal comes', () => {
  const readme = readFileSync('README.md', 'utf8');
  const table = readme.slice(readme.indexOf('<!-- amplitude-ranges -->'), readme.indexOf('<!-- /amplitude-ranges -->'));
  for (const [name, controls] of CASES) {
    it(`${name}: the README's range of h on the sphere is the measured one`, () => {
      const [lo, hi] = range(planet(controls), controls.basis === 'gabor' ? 3000 : 20000);
      if (process.env.AMPLITUDE_TABLE) console.log(`| ${name} | ${lo.toFixed(2).replace('-', '−')} | ${hi.toFixed(2).replace('-', '−')} | ${(1 + 0.24 * lo).toFixed(2)} | ${(1 + 0.24 * hi).toFixed(2)} |`);
      const row = table.split('\n').find((line) => line.startsWith(`| ${name} |`));
      expect(row, `a row for ${name}`).toBeDefined();
      const [low, high, rLow, rHigh] = row!.split('|').slice(2, 6).map((c) => Number(c.trim().replace('−', '-')));
      expect(low).toBeCloseTo(lo, 1);
      expect(high).toBeCloseTo(hi, 1);
      // The radii at the default Amplitude follow from h by the rule, before the sea and the core.
      expect(Math.abs(rLow! - (1 + 0.24 * lo))).toBeLessThanOrEqual(0.006);
      expect(Math.abs(rHigh! - (1 + 0.24 * hi))).toBeLessThanOrEqual(0.006);
    });
  }
});
